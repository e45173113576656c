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
//             3.5 %/s), from_hz | from_omega | from_rpm, duration or to_hz | to_omega |
//             to_rpm, start (default 0), law = "linear" (default) | "exponential".
//             linear:      dOmega/dt = rate * Omega_ref (constant: the paper's sweep
//                          "normalised to the resonance frequency"). The reference is
//                          required, as a speed (reference_hz | reference_omega |
//                          reference_rpm) or as a mode of the model: reference_mode = k
//                          with reference_order = EO (default 1) gives the speed where
//                          engine order EO meets mode k (mode_crossing_speed, modal.hpp).
//                          The reference used is recorded: reference_omega in the
//                          resolved case (with a mode, reloading checks it still agrees)
//                          and sweep_reference() for the run's summary.
//             exponential: dOmega/dt = rate * Omega (a constant fraction of the current
//                          speed per second; no reference: giving one is an error).
//             A negative rate, or `to` below `from`, sweeps down. Held after the end.
//   table     file: CSV of (t, omega) rows, an optional header row whose second
//             name may be omega, rpm or hz to set the unit (default rad/s).
//             Monotone piecewise-cubic Hermite interpolation (Fritsch-Carlson),
//             so Omega is C1 and never overshoots the data; held constant outside
//             the table; theta integrates the cubic exactly per segment.
// Every schedule also takes `phase` (rad, default 0): theta(0).

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rub/elements/element.hpp"
#include "rub/elements/params.hpp"
#include "rub/model/linear_model.hpp"

namespace rub {

// The speed a linear sweep's rate is normalised to, and where it came from.
struct SweepReference {
  double omega = 0.0;   // rad/s
  double rate = 0.0;    // 1/s: dOmega/dt = rate * omega
  std::string source;   // "reference_hz = 50", "mode 1 (402.7 Hz) at engine order 6"
};

class SpeedSchedule {
 public:
  virtual ~SpeedSchedule() = default;
  virtual Instant at(double t) const = 0;
  virtual std::string describe() const = 0;
  // A linear sweep's reference; nullopt for every other schedule.
  virtual std::optional<SweepReference> sweep_reference() const { return std::nullopt; }
  // The speed is the same at every t (harmonic balance needs it without a speed range).
  virtual bool constant() const { return false; }
  // Times where dOmega/dt jumps (a ramp's or sweep's start and end, a table's
  // knots; discontinuities.hpp): the marcher lands a step on each. Empty: none.
  virtual std::vector<double> corner_times() const { return {}; }
};

// Builds the schedule of a [speed] table (schedule = constant | ramp | sweep | table).
// `model` resolves a sweep's reference_mode (null: reference_mode is an error).
// Throws the table's InputError naming the key.
std::unique_ptr<SpeedSchedule> make_schedule(const Params& speed,
                                             const LinearModel* model = nullptr);
// Constant speed omega (rad/s), theta = phase + omega t.
std::unique_ptr<SpeedSchedule> constant_speed(double omega);
std::unique_ptr<SpeedSchedule> constant_speed(double omega, double phase);

// Linear ramp from from_omega to to_omega (rad/s) over [start, start + duration].
std::unique_ptr<SpeedSchedule> ramp_speed(double from_omega, double to_omega, double duration,
                                          double start = 0.0, double phase = 0.0);

enum class SweepLaw { linear, exponential };
// Sweep from from_omega over `duration` s at `rate` (1/s): linear dOmega/dt =
// rate * reference_omega, exponential dOmega/dt = rate * Omega.
// `reference_source` describes the reference for sweep_reference() (default
// "reference_omega = <value>").
std::unique_ptr<SpeedSchedule> sweep_speed(double from_omega, double rate, double reference_omega,
                                           double duration, SweepLaw law = SweepLaw::linear,
                                           double start = 0.0, double phase = 0.0,
                                           std::string reference_source = "");

// Monotone cubic (Fritsch-Carlson) through (t[i], omega[i]); t strictly
// increasing, at least two points. `source` names the data in messages.
std::unique_ptr<SpeedSchedule> table_speed(std::vector<double> t, std::vector<double> omega,
                                           double phase = 0.0,
                                           const std::string& source = "speed table");
// Reads the CSV described above (errors name file and line).
std::unique_ptr<SpeedSchedule> read_speed_table(const std::filesystem::path& file,
                                                double phase = 0.0);

}  // namespace rub
