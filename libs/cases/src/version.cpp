#include "rub/cases/version.hpp"

#include <Eigen/Core>
#include <toml++/toml.h>

#include "rub/harmonic/version.hpp"

namespace rub {
std::string version_string() {
  return std::string("rub ") + RUB_VERSION + " (Eigen " + std::to_string(EIGEN_WORLD_VERSION) +
         "." + std::to_string(EIGEN_MAJOR_VERSION) + "." + std::to_string(EIGEN_MINOR_VERSION) +
         ", " + harmonic_backend() + ", toml++ " + std::to_string(TOML_LIB_MAJOR) + "." +
         std::to_string(TOML_LIB_MINOR) + "." + std::to_string(TOML_LIB_PATCH) + ")";
}
}  // namespace rub
