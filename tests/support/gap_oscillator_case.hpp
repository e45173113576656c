#pragma once
// The forced gap oscillator as a case file: one DOF (mass 1, stiffness 1), a
// unilateral spring of stiffness 4 past a gap of 1, a dashpot of 0.05 and a
// harmonic force of 0.5 at omega = 1.1 -- non-linear, non-smooth, without
// element history. The case of the transient-job, fault and checkpoint tests
// (tests/cases, fuzz/fuzz_checkpoint.cpp); each gives its own [timedomain] and
// [output] lines.
#include <string>

namespace rub::test {

inline std::string gap_oscillator_case(const std::string& timedomain, const std::string& output) {
  return R"(title = "gap oscillator"
[model]
mass = [[1.0]]
stiffness = [[1.0]]
dofs = ["q1"]
[speed]
omega = 1.1
[[element]]
type = "gap_spring"
dof = "q1"
gap = 1.0
stiffness = 4.0
[[element]]
type = "dashpot"
dof = "q1"
c = 0.05
[[element]]
type = "harmonic_force"
dof = "q1"
amplitude = 0.5
[timedomain]
)" + timedomain + "[output]\n" + output;
}

}  // namespace rub::test
