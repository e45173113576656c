#pragma once
// Discontinuities: an optional capability of elements whose force jumps (or
// kinks) at instants known before the run (issue 16 item 6), so that the
// marcher lands a step on each and restarts there instead of smearing the jump
// over whatever step happens to straddle it (which makes the result depend on
// dt_max, through dt_event and the error control's luck):
//  - at times: a table_force's corners, the start and end of an advancing
//    segment's growth;
//  - at rotor angles: a casing profile's sharp edges (a segment without taper, a
//    ramp with a vertical fall) passing a blade's contact point. A mark at
//    `angle` moving at `speed` (rad/s, a profile's angular_speed) is met when
//    theta(t) - speed t = angle + 2 pi k for an integer k, theta the rotor angle
//    of the schedule (phi_kp = theta + the point's offset, casing_profile.hpp).
//    For a point whose contact angle phi_c differs from phi_kp (tip_contact's
//    exact geometry: by the tip's lateral motion over the radius), the mark is
//    met within that difference; the marcher then lands next to the jump, not on
//    it, and the event rules (dt_event) bound the rest.
// The speed schedule's own corners (a ramp's start and end, where dOmega/dt
// jumps) come from SpeedSchedule::corner_times().
// Solvers find the capability with dynamic_cast<const Discontinuities*>; marks
// are read once, when the solver is built.

#include <vector>

namespace rub {

struct AngleMark {
  double angle = 0.0;  // rad
  double speed = 0.0;  // rad/s: met when theta(t) - speed t = angle (mod 2 pi)
};

class Discontinuities {
 public:
  virtual ~Discontinuities() = default;
  // Appends the times (s, any order) at which the element's force or its slope in
  // time jumps, and the rotor-angle marks at which it does.
  virtual void discontinuities(std::vector<double>* times,
                               std::vector<AngleMark>* angles) const = 0;
};

}  // namespace rub
