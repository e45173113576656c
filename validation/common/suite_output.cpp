// output_root() of one suite target: compiled into each suite with its own
// RUB_SUITE_OUT (validation/common/CMakeLists.txt, rub_add_suite), so that two
// variants of a suite (validation_x and validation_x_long) never write the same
// folder when ctest runs them at once.
#include "suite.hpp"

namespace rub::validation {

std::filesystem::path output_root() { return RUB_SUITE_OUT; }

}  // namespace rub::validation
