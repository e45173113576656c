#pragma once
// Linear dashpot: on one DOF against ground or between two (dof_pair.hpp),
//   f_a = -c (v_a - v_b),   f_b = -f_a.
// Linear (traits().linear): solvers take its damping matrix through
// linear_matrices().

#include <memory>
#include <string>

#include "rub/elements/dof_pair.hpp"
#include "rub/elements/element.hpp"

namespace rub {

struct DashpotParams {
  Index dof_a = 0;
  Index dof_b = kGround;
  double c = 0.0;  // N s/m, >= 0
  std::string where{};
};

class Dashpot;  // defined in dashpot.cpp; built through:

// Throws InputError (naming the parameter) on invalid values.
std::unique_ptr<Element> make_dashpot(const DashpotParams& p);

}  // namespace rub
