#pragma once
// Version of the toolkit, for --version and summary.json.
#include <string>
namespace rub {
std::string version_string();  // "rub 0.1.0 (Eigen x.y.z, FFTW ..., Ceres ..., toml++ ...)"
}
