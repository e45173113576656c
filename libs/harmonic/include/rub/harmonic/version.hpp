#pragma once
// Versions of the numerical back ends of libs/harmonic (for --version).
namespace rub {
const char* harmonic_backend();  // "fftw-<version> + Ceres <version>"
}
