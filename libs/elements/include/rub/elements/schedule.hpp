#pragma once
// Speed schedules and rotor kinematics.
//
// A schedule gives Omega(t), dOmega/dt and the rotor angle theta(t) as the exact
// integral of Omega (analytic for constant, ramp and sweep, exact per segment
// for tables), never an accumulated sum. theta(0) = phase (0 unless given).
//
// Schedules ([speed] table, DESIGN.md case file v1):
//   constant  omega | rpm | hz (exactly one)                 theta = phase + omega t
//   ramp      from_hz | from_omega | from_rpm, to_hz | to_omega | to_rpm,
//             duration (s, > 0), start (s, default 0): Omega = from until start, then
//             linear to `to` over `duration`, then held at `to`.
//   sweep     rate (fraction of the reference per second, e.g. 0.035 for the paper's
//             3.5 %/s), reference_hz | reference_omega | reference_rpm (default: from),
//             from_hz | from_omega | from_rpm, duration or to_hz | to_omega | to_rpm,
//             start (default 0), law = "linear" (default) | "exponential".
//             linear:      dOmega/dt = rate * Omega_ref (constant: the paper's sweep
//                          "normalised to the resonance frequency");
//             exponential: dOmega/dt = rate * Omega (a constant fraction of the current
//                          speed per second; the reference is not used).
//             A negative rate, or `to` below `from`, sweeps down. Held after the end.
//   table     file: CSV of (t, omega) rows, an optional header row whose second
//             name may be omega, rpm or hz to set the unit (default rad/s).
//             Monotone piecewise-cubic Hermite interpolation (Fritsch-Carlson),
//             so Omega is C1 and never overshoots the data; held constant outside
//             the table; theta integrates the cubic exactly per segment.
// Every schedule also takes `phase` (rad, default 0): theta(0).

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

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
// Throws the table's InputError naming the key.
std::unique_ptr<SpeedSchedule> make_schedule(const Params& speed);
// Constant speed omega (rad/s), theta = phase + omega t.
std::unique_ptr<SpeedSchedule> constant_speed(double omega);
std::unique_ptr<SpeedSchedule> constant_speed(double omega, double phase);

// Linear ramp from from_omega to to_omega (rad/s) over [start, start + duration].
std::unique_ptr<SpeedSchedule> ramp_speed(double from_omega, double to_omega, double duration,
                                          double start = 0.0, double phase = 0.0);

enum class SweepLaw { linear, exponential };
// Sweep from from_omega over `duration` s at `rate` (1/s): linear dOmega/dt =
// rate * reference_omega, exponential dOmega/dt = rate * Omega.
std::unique_ptr<SpeedSchedule> sweep_speed(double from_omega, double rate, double reference_omega,
                                           double duration, SweepLaw law = SweepLaw::linear,
                                           double start = 0.0, double phase = 0.0);

// Monotone cubic (Fritsch-Carlson) through (t[i], omega[i]); t strictly
// increasing, at least two points. `source` names the data in messages.
std::unique_ptr<SpeedSchedule> table_speed(std::vector<double> t, std::vector<double> omega,
                                           double phase = 0.0,
                                           const std::string& source = "speed table");
// Reads the CSV described above (errors name file and line).
std::unique_ptr<SpeedSchedule> read_speed_table(const std::filesystem::path& file,
                                                double phase = 0.0);

}  // namespace rub
