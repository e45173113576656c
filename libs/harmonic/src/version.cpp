#include <ceres/version.h>
#include <fftw3.h>

#include <string>

#include "rub/harmonic/version.hpp"

namespace rub {
const char* harmonic_backend() {
  static const std::string text = std::string(fftw_version) + " + Ceres " + CERES_VERSION_STRING;
  return text.c_str();
}
}  // namespace rub
