#pragma once
// Unilateral gap spring (contact, held against the exact piecewise-linear
// period in validation): on one DOF against ground or between two (dof_pair.hpp),
//   f_a = -k (u - gap) when u > gap, else 0;   f_b = -f_a,   u = q_a - q_b.
// Not smooth (traits().smooth = false). Probes: "force" (N, on dof_a) and
// "contact" (0/1).

#include <memory>
#include <string>

#include "rub/elements/dof_pair.hpp"
#include "rub/elements/element.hpp"

namespace rub {

struct GapSpringParams {
  Index dof_a = 0;
  Index dof_b = kGround;
  double gap = 0.0;        // m; contact when u > gap
  double stiffness = 0.0;  // N/m, > 0
  std::string where{};
};

class GapSpring;  // defined in gap_spring.cpp; built through:

// Throws InputError (naming the parameter) on invalid values.
std::unique_ptr<Element> make_gap_spring(const GapSpringParams& p);

}  // namespace rub
