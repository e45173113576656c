#pragma once
// External loads p(t) (DESIGN.md element 3); all are traits().state_independent.
//
// unbalance: a mass m at radius e on the rotor, at angle theta + phase. Its
//   position is e (cos a, sin a), a = theta + phase, so its acceleration is
//   e (-W^2 cos a - W' sin a, -W^2 sin a + W' cos a); the force it exerts on the
//   rotor node is minus mass times that:
//     F_x = me (W^2 cos a + W' sin a),   F_y = me (W^2 sin a - W' cos a)
//   with me = m e (kg m), W = Omega and W' = dOmega/dt of the Instant.
// table_force: force(t) on one DOF, linear interpolation in a (t, force) table,
//   held at the end values outside it; times `scale`.
// (harmonic_force is in textbook.hpp.)

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "rub/elements/element.hpp"

namespace rub {

struct UnbalanceParams {
  Index dof_x = 0;
  Index dof_y = 1;
  double me = 0.0;     // kg m
  double phase = 0.0;  // rad, angle of the mass relative to theta
  std::string where{};
};

struct TableForceParams {
  Index dof = 0;
  std::vector<double> t{};      // s, strictly increasing, >= 1 entry
  std::vector<double> force{};  // N
  double scale = 1.0;
  std::string where{};
};

std::unique_ptr<Element> make_unbalance(const UnbalanceParams& p);
std::unique_ptr<Element> make_table_force(const TableForceParams& p);
// Reads a CSV of (t, force) rows (optional header), errors naming file and line.
TableForceParams read_force_table(const std::filesystem::path& file);

}  // namespace rub
