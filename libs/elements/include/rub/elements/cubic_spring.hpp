#pragma once
// Cubic spring (the Duffing oscillator's non-linearity, held against closed
// forms in validation): on one DOF against ground or between two (dof_pair.hpp),
//   f_a = -k3 u^3,   f_b = -f_a,   u = q_a - q_b.
// Smooth; probe "force" (N, on dof_a).

#include <memory>
#include <string>

#include "rub/elements/dof_pair.hpp"
#include "rub/elements/element.hpp"

namespace rub {

struct CubicSpringParams {
  Index dof_a = 0;
  Index dof_b = kGround;
  double k3 = 0.0;  // N/m^3 (any sign: negative softens)
  std::string where{};  // "[element 3]" for messages and describe(); may be empty
};

class CubicSpring;  // defined in cubic_spring.cpp; built through:

// Throws InputError (naming the parameter) on invalid values.
std::unique_ptr<Element> make_cubic_spring(const CubicSpringParams& p);

}  // namespace rub
