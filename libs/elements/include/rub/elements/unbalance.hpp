#pragma once
// Unbalance, an external load p(t) (DESIGN.md element 3; traits().state_independent):
// a mass m at radius e on the rotor, at angle theta + phase. Its position is
// e (cos a, sin a), a = theta + phase, so its acceleration is
// e (-W^2 cos a - W' sin a, -W^2 sin a + W' cos a); the force it exerts on the
// rotor node is minus mass times that:
//   F_x = me (W^2 cos a + W' sin a),   F_y = me (W^2 sin a - W' cos a)
// with me = m e (kg m), W = Omega and W' = dOmega/dt of the Instant.

#include <memory>
#include <string>

#include "rub/elements/element.hpp"

namespace rub {

struct UnbalanceParams {
  Index dof_x = 0;
  Index dof_y = 1;
  double me = 0.0;     // kg m
  double phase = 0.0;  // rad, angle of the mass relative to theta
  std::string where{};
};

std::unique_ptr<Element> make_unbalance(const UnbalanceParams& p);

}  // namespace rub
