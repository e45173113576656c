#pragma once
// The one-DOF-or-pair convention of cubic_spring, gap_spring and dashpot: an
// element acts on DOF a against ground (dof_b = kGround), or between DOFs a and
// b, through the relative coordinate u = q_a - q_b (velocity w = v_a - v_b);
// its force on a is a scalar law of (u, w) and its force on b is the reaction,
// f_b = -f_a (action = reaction). In a case file: `dof = "a"` or
// `dofs = ["a", "b"]` ("ground" allowed as b).

#include "rub/elements/element.hpp"

namespace rub {

inline constexpr Index kGround = -1;

}  // namespace rub
