#pragma once
// Harmonic force, a load on one DOF locked to the rotor angle:
//   f = amplitude * cos(order * theta(t) + phase)
// (traits().state_independent).

#include <memory>
#include <string>

#include "rub/elements/element.hpp"

namespace rub {

struct HarmonicForceParams {
  Index dof = 0;
  double amplitude = 0.0;  // N
  double order = 1.0;      // multiple of the rotor angle
  double phase = 0.0;      // rad
  std::string where{};
};

class HarmonicForce;  // defined in harmonic_force.cpp; built through:

// Throws InputError (naming the parameter) on invalid values.
std::unique_ptr<Element> make_harmonic_force(const HarmonicForceParams& p);

}  // namespace rub
