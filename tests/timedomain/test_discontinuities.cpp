// Discontinuities in time are located (issue 16 item 6): the marcher lands a step
// on each jump that elements (rub/elements/discontinuities.hpp) and the schedule
// (SpeedSchedule::corner_times) report, and restarts the forces on its far side,
// so that the result across a jump does not depend on dt_max.
//
// Cases: (1) a rotor whirling against a casing whose ramp falls vertically (a
// blade in contact on the ramp drops to the casing's nominal radius at once: the
// normal force jumps at a rotor angle); (2) an unbalanced rotor whose
// speed ramp starts at t = 12.345 ms (the unbalance force's omega_dot term jumps
// there, a time mark). Each runs at several dt_max with the same tolerance; the
// end states must agree to a stated fraction of the peak, and the same check is
// run without the location (locate_discontinuities = false) and must fail there.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "marcher_fixtures.hpp"
#include "rub/elements/annular_snub.hpp"
#include "rub/elements/unbalance.hpp"

using namespace rub;
using namespace rub::test;
using std::numbers::pi;

namespace {

struct Run {
  Eigen::VectorXd q;
  double peak = 0.0;
  MarcherSummary summary;
};

Run march(const LinearModel& model, const std::vector<const Element*>& elements,
          const SpeedSchedule& schedule, double dt_max, bool locate, double t_end,
          const Eigen::VectorXd& q0, const Eigen::VectorXd& v0, double tolerance = 1e-6,
          double error_time = 0.1) {
  MarcherOptions o;
  o.tolerance = tolerance;
  o.error_time = error_time;
  o.dt_max = dt_max;
  o.locate_discontinuities = locate;
  Marcher m(model, elements, schedule, o);
  m.set_state(0.0, q0, v0);
  Run r;
  r.summary = m.advance_to(t_end, [&](const MarchPoint&, const MarchPoint& to) {
    r.peak = std::max(r.peak, to.q->head(2).norm());
  });
  r.q = m.q();
  return r;
}

double difference(const Run& a, const Run& b) { return (a.q - b.q).head(2).norm() / b.peak; }

// A rotor (10 kg, 4e6 N/m: 100 Hz) with one blade of an annular snub (2e6 N/m,
// clearance 1e-4 m) against a casing ramp of `height` over -0.5 .. 0.5 rad that
// falls back vertically, whirling at radius r0 at 632 rad/s (its natural
// frequency) with the rotor speed.
struct RampRotor {
  explicit RampRotor(double height, double r0)
      : snub(AnnularSnubParams{.blades = 1, .stiffness = 2e6, .clearance = 1e-4, .friction = 0.0,
                               .profiles = {CasingProfileParams{.kind = ProfileKind::ramp,
                                                                .angle = -0.5, .width = 1.0,
                                                                .height = height, .fall = 0.0}}}),
        q0(Eigen::Vector2d(r0, 0.0)),
        v0(Eigen::Vector2d(0.0, r0 * 632.0)) {}
  LinearModel model =
      make_model(Eigen::Matrix2d::Identity() * 10.0, Eigen::Matrix2d::Identity() * 4.0e6);
  AnnularSnub snub;
  std::unique_ptr<SpeedSchedule> schedule = constant_speed(632.0);
  Eigen::VectorXd q0, v0;
};

}  // namespace

TEST_CASE("a casing ramp's vertical fall: the result does not depend on dt_max") {
  // A rotor (10 kg, 4e6 N/m: 100 Hz) whirling at its natural frequency with the
  // rotor speed, so that its one blade stays in contact (penetration 3e-5 m at
  // 2e6 N/m) and rides up a ramp of 2e-5 m that falls back at once at 0.5 rad,
  // met at t = 0.79 ms: the normal force drops from 100 N to 60 N within no time.
  // The jump is one the step control cannot see: no contact point opens or closes
  // (dt_event), the force changes by 40 % of its peak (force_change 0.5), and the
  // error per step (error_time = 0) at tolerance 1e-3 keeps the step at dt_max
  // (no rejection). Without location the step straddling the fall integrates a
  // force that is neither side's, by an amount that depends on where the fall
  // lands in it, i.e. on dt_max; with location the only dependence is the
  // integration error, O(dt_max^2) (2.4e-5 here).
  const RampRotor rig(2e-5, 1.3e-4);
  const double t_end = 2.5e-3;  // the fall and 1.7 ms past it
  auto run = [&](double dt_max, bool locate) {
    Run r = march(rig.model, {&rig.snub}, *rig.schedule, dt_max, locate, t_end, rig.q0, rig.v0, 1e-3,
                  0.0);
    INFO(r.summary.brief());
    REQUIRE(r.summary.ok());
    CHECK(r.summary.contact_events == 0);
    CHECK(r.summary.rejected_steps == 0);
    CHECK(r.summary.discontinuities == (locate ? 1 : 0));
    return r;
  };
  // The end state at four dt_max (the fall at four places in its step) against
  // dt_max = 5e-6; the check: every difference below 1e-4 of the peak.
  constexpr double kTolerance = 1e-4;
  const Run fine = run(5e-6, true), fine_off = run(5e-6, false);
  double located = 0.0, smeared = 0.0;
  for (double dt_max : {2e-5, 1.6e-5, 1.26e-5, 1e-5}) {
    located = std::max(located, difference(run(dt_max, true), fine));
    smeared = std::max(smeared, difference(run(dt_max, false), fine_off));
  }
  MESSAGE("ramp fall: end states at dt_max 2e-5 .. 1e-5 against 5e-6 differ by at most "
          << located << " of the peak located, " << smeared << " not located");
  CHECK(located < kTolerance);
  CHECK_FALSE(smeared < kTolerance);  // the same check fails without the location
}

TEST_CASE("a speed ramp's start: the unbalance force's jump is located in time") {
  const LinearModel model =
      make_model(Eigen::Matrix2d::Identity() * 10.0, Eigen::Matrix2d::Identity() * 4.0e6);
  const auto unbalance = make_unbalance({.dof_x = 0, .dof_y = 1, .me = 1e-3});
  // 100 -> 400 rad/s in 20 ms from t = 12.345 ms: dOmega/dt jumps to 1.5e4 rad/s^2.
  const auto schedule = ramp_speed(100.0, 400.0, 0.02, 0.012345);
  const Eigen::VectorXd zero = Eigen::Vector2d::Zero();
  auto run = [&](double dt_max, bool locate) {
    Run r = march(model, {unbalance.get()}, *schedule, dt_max, locate, 0.04, zero, zero, 1e-5);
    INFO(r.summary.brief());
    REQUIRE(r.summary.ok());
    return r;
  };
  const Run coarse = run(2e-4, true), fine = run(5e-5, true);
  const Run coarse_off = run(2e-4, false), fine_off = run(5e-5, false);
  const double located = difference(coarse, fine), smeared = difference(coarse_off, fine_off);
  MESSAGE("speed ramp: end states at dt_max 2e-4 and 5e-5 differ by "
          << located << " of the peak located (" << coarse.summary.discontinuities
          << " restarts), " << smeared << " not located");
  CHECK(coarse.summary.discontinuities == 2);  // the ramp's start and end
  // The check: the end states at dt_max 2e-4 and 5e-5 (tolerance 1e-5 per unit
  // step, so that dt_max, not the error, sets the steps: at 1e-6 both runs take the
  // same steps since the start floor is the response to the initial force, 2.4e-6 m,
  // not |a0| / omega^2 = 1e-4 m) agree to 5e-9 of the peak (measured 2.0e-9); it
  // fails without the location (2.3e-8).
  constexpr double kTolerance = 5e-9;
  CHECK(located < kTolerance);
  CHECK_FALSE(smeared < kTolerance);
}

TEST_CASE("a contact that opens inside a step: the acceleration restarts after the event") {
  // The rotor of the first case whirling at 9e-5 m, 1e-5 m inside the clearance,
  // against a ramp of 4e-5 m: its blade starts on the ramp, in contact, and leaves
  // the casing at the fall (a contact event, an opening), the fall here not located
  // (locate_discontinuities = false), as with tip_contact's exact geometry. Under
  // the error per unit step the acceleration restarts from the forces at the end
  // of each event step (M a = F - L): the scheme's acceleration otherwise keeps a
  // memory of the force jump (the alpha weighting) that the next steps' estimate
  // h^2 (a1 - a), scaled by error_time / h, reads as an error falling only as h
  // (paper_rotor12_ramp at 1e-3 over its 1 s run collapsed to dt_min at 0.8017 s;
  // here, without the restart, 20,562 steps instead of 16,000). Checked: the run
  // completes in fewer than 18,000 steps (what fails without the restart), nothing
  // is counted as a located discontinuity, and the end state agrees with a run at
  // 1e-8 to 1e-5 of the peak.
  const RampRotor rig(4e-5, 9e-5);
  auto run = [&](double tolerance) {
    Run r = march(rig.model, {&rig.snub}, *rig.schedule, 2e-5, false, 2.5e-3, rig.q0, rig.v0,
                  tolerance, 1.0);
    INFO(r.summary.brief());
    REQUIRE(r.summary.ok());
    CHECK(r.summary.contact_events == 1);
    CHECK(r.summary.discontinuities == 0);
    return r;
  };
  const Run r = run(1e-6), ref = run(1e-8);
  CHECK(r.summary.steps < 18000);
  MESSAGE(r.summary.brief() << "; end state against 1e-8: " << difference(r, ref));
  CHECK(difference(r, ref) < 1e-5);
}
