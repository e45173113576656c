#pragma once
// Speed schedules and rotor kinematics.
//
// A schedule gives Omega(t), dOmega/dt and the rotor angle theta(t) as the exact
// integral of Omega (analytic for constant and ramp, exact per segment for
// tables), never an accumulated sum. theta(0) = 0 unless a phase is given.

#include <memory>
#include <string>

#include "rub/elements/element.hpp"
#include "rub/elements/params.hpp"

namespace rub {

class SpeedSchedule {
 public:
  virtual ~SpeedSchedule() = default;
  virtual Instant at(double t) const = 0;
  virtual std::string describe() const = 0;
};

// Builds the schedule of a [speed] table (schedule = constant | ramp | sweep | table).
std::unique_ptr<SpeedSchedule> make_schedule(const Params& speed);
// Constant speed omega (rad/s), theta = omega t.
std::unique_ptr<SpeedSchedule> constant_speed(double omega);

}  // namespace rub
