#pragma once
// The textbook elements that validation holds against closed forms, and the
// simplest loads and damping: a cubic spring, a unilateral gap spring, a
// dashpot, a harmonic force. Each acts on one DOF against ground, or between
// two DOFs (dof_b >= 0): with the relative coordinate u = q_a - q_b,
//   cubic_spring:   f_a = -k3 u^3
//   gap_spring:     f_a = -k (u - gap) when u > gap, else 0   (unilateral contact)
//   dashpot:        f_a = -c (v_a - v_b)                       (linear: traits().linear)
// and f_b = -f_a (action = reaction). The harmonic force
//   f = amplitude * cos(order * theta(t) + phase)
// is a load on one DOF (traits().state_independent).
// Probes: gap_spring reports "force" (N, on dof_a) and "contact" (0/1);
// cubic_spring reports "force".

#include <array>
#include <memory>
#include <string>

#include "rub/elements/element.hpp"

namespace rub {

inline constexpr Index kGround = -1;

struct CubicSpringParams {
  Index dof_a = 0;
  Index dof_b = kGround;
  double k3 = 0.0;  // N/m^3 (any sign: negative softens)
  std::string where{};  // "[element 3]" for messages and describe(); may be empty
};

struct GapSpringParams {
  Index dof_a = 0;
  Index dof_b = kGround;
  double gap = 0.0;        // m; contact when u > gap
  double stiffness = 0.0;  // N/m, > 0
  std::string where{};
};

struct DashpotParams {
  Index dof_a = 0;
  Index dof_b = kGround;
  double c = 0.0;  // N s/m, >= 0
  std::string where{};
};

struct HarmonicForceParams {
  Index dof = 0;
  double amplitude = 0.0;  // N
  double order = 1.0;      // multiple of the rotor angle
  double phase = 0.0;      // rad
  std::string where{};
};

class CubicSpring;    // defined in the implementation files; built through these:
class GapSpring;
class Dashpot;
class HarmonicForce;

// Throw InputError (naming the parameter) on invalid values.
std::unique_ptr<Element> make_cubic_spring(const CubicSpringParams& p);
std::unique_ptr<Element> make_gap_spring(const GapSpringParams& p);
std::unique_ptr<Element> make_dashpot(const DashpotParams& p);
std::unique_ptr<Element> make_harmonic_force(const HarmonicForceParams& p);

}  // namespace rub
