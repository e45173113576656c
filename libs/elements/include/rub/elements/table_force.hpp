#pragma once
// Table force, an external load p(t) (DESIGN.md element 3; traits().state_independent):
// force(t) on one DOF, linear interpolation in a (t, force) table, held at the
// end values outside it; times `scale`. Its corners are Discontinuities (times).

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "rub/elements/element.hpp"

namespace rub {

struct TableForceParams {
  Index dof = 0;
  std::vector<double> t{};      // s, strictly increasing, >= 1 entry
  std::vector<double> force{};  // N
  double scale = 1.0;
  std::string where{};
};

std::unique_ptr<Element> make_table_force(const TableForceParams& p);
// Reads a CSV of (t, force) rows (optional header), errors naming file and line.
TableForceParams read_force_table(const std::filesystem::path& file);

}  // namespace rub
