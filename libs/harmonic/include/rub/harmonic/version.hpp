#pragma once
// Harmonic balance (rubhb): placeholder until the solver lands.
namespace rub {
const char* harmonic_backend();  // "FFTW <version> + Ceres <version>"
}
