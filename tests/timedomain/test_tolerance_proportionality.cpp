// Tolerance proportionality of the marcher (issue 13 item 1) on the issue's
// stiff rub case, data/models/paper_rotor/centreline_snub.toml (the 100-DOF
// rotor, Rayleigh damping, an unbalance at the disk, a centreline snub
// disk-to-ground of stiffness 1e7 N/m with friction), at the default dt_max.
// Kept to seconds: the ramp 40 -> 68 Hz is run in 0.3 s instead of 2 s, and the
// clearance is 5e-5 m instead of 1.5e-4 m so that the disk still rubs the snubber
// in the faster sweep. The error of disk.x (its whole history, sampled every
// 1e-4 s, relative to the peak) against a run at tolerance 1e-7 must fall by at
// least 5 for each decade of tolerance (1e-3 -> 1e-4 -> 1e-5), and stay within
// a factor 10 of the tolerance.
//
// The default control on long, lightly damped runs (data/examples: the Duffing
// oscillator over 300 s, the gap oscillator's impacts over 200 s; error_time
// "duration", the cases' dt_max): against a run at 1e-8 with dt_max / 4, the
// history error of q1 stays within the tolerance at 1e-3, 1e-4 and 1e-5 and
// falls by at least 5 per decade. With the former default (error_time 0.1 s) the
// step stayed at dt_max and the error at 2e-4 .. 2e-3 whatever the tolerance.
//
// The liner suites' rubs under the default control (validation/liner_segment: three
// rigid blades cutting an advancing segment, 2 revolutions; validation/liner_lobes: a
// modal blade striking a high spot at resonance, 0.4 s): against a run at 1e-7 with
// dt_max / 4, the history error stays within 3x the tolerance at 1e-3 .. 1e-5 and
// falls by at least 5 per decade. Before the crossing steps' depths were solved
// against each portion's own cell, the contact events judged per unit step and the
// weights' floor |a0| / omega^2 kept to the first radian, the segment's error was
// 10-80x the tolerance and the lobes' 22x at 1e-4 (the step at dt_max).

#include <doctest/doctest.h>

#include "work_precision.hpp"

using namespace rub;

TEST_CASE("the error of a rub run falls in proportion to the tolerance") {
  LoadOptions lo;
  lo.overrides = {"speed.duration=0.3", "timedomain.duration=0.3", "element.2.clearance=5e-5"};
  const Case c = load_case(std::string(RUB_PAPER_ROTOR_DIR) + "/centreline_snub.toml", lo);
  REQUIRE(c.timedomain.dt_max == 1e-4);  // the default
  auto run = [&](double tolerance) {
    MarcherOptions o = c.timedomain;
    o.tolerance = tolerance;
    bench::SampledRun r = bench::sampled_run(c, o, 0.3, "disk.x", 1e-4);
    INFO(r.summary.brief());
    REQUIRE(r.summary.ok());
    return r;
  };
  const bench::SampledRun ref = run(1e-7);
  CHECK(ref.summary.contact_events > 0);  // the disk rubs
  CHECK(ref.peak() > 5e-5);
  double last = 0.0;
  for (double tolerance : {1e-3, 1e-4, 1e-5}) {
    const bench::RunError e = bench::run_error(run(tolerance), ref);
    INFO("tolerance " << tolerance << ": history error " << e.history << ", peak error " << e.peak);
    CHECK(e.history < 10.0 * tolerance);
    if (last > 0.0) CHECK(last / e.history >= 5.0);
    last = e.history;
  }
}

TEST_CASE("on long lightly damped runs the default control keeps the error within the tolerance") {
  for (const char* name : {"duffing.toml", "gap_oscillator.toml"}) {
    CAPTURE(name);
    const Case c = load_case(std::string(RUB_EXAMPLES_DIR) + "/" + name, LoadOptions{});
    REQUIRE(c.timedomain.error_time == c.duration);  // the default, "duration"
    auto run = [&](double tolerance, double dt_max) {
      MarcherOptions o = c.timedomain;
      o.tolerance = tolerance;
      o.dt_max = dt_max;
      bench::SampledRun r = bench::sampled_run(c, o, c.duration, "q1", c.timedomain.dt_max);
      INFO(r.summary.brief());
      REQUIRE(r.summary.ok());
      return r;
    };
    const bench::SampledRun ref = run(1e-8, c.timedomain.dt_max / 4);
    double last = 0.0;
    for (double tolerance : {1e-3, 1e-4, 1e-5}) {
      const bench::SampledRun r = run(tolerance, c.timedomain.dt_max);
      const bench::RunError e = bench::run_error(r, ref);
      MESSAGE(std::string(name) << " tolerance " << tolerance << ": " << r.summary.steps << " steps, history error "
                   << e.history << ", peak error " << e.peak);
      CHECK(e.history <= tolerance);
      if (last > 0.0) CHECK(last / e.history >= 5.0);
      last = e.history;
    }
  }
}

TEST_CASE("the liner suites' rubs under the default control: the error follows the tolerance") {
  struct Suite {
    const char* file;
    const char* channel;
    double duration, interval;
  };
  // liner_segment over 2 of its 10 revolutions, liner_lobes over 0.4 of its 1.6 s.
  for (const Suite& s : {Suite{"liner_segment/segment.toml", "disk.x", 0.06283185307179587, 2e-5},
                         Suite{"liner_lobes/lobes.toml", "tip.x", 0.4, 5e-5}}) {
    CAPTURE(s.file);
    LoadOptions lo;
    lo.overrides = {"timedomain.error_time=\"duration\"",
                    "timedomain.duration=" + std::to_string(s.duration)};
    const Case c = load_case(std::string(RUB_VALIDATION_DIR) + "/" + s.file, lo);
    REQUIRE(c.timedomain.error_time == doctest::Approx(s.duration));
    auto run = [&](double tolerance, double dt_max) {
      MarcherOptions o = c.timedomain;
      o.tolerance = tolerance;
      o.dt_max = dt_max;
      bench::SampledRun r = bench::sampled_run(c, o, s.duration, s.channel, s.interval);
      INFO(r.summary.brief());
      REQUIRE(r.summary.ok());
      return r;
    };
    const bench::SampledRun ref = run(1e-7, c.timedomain.dt_max / 4);
    CHECK(ref.summary.contact_events > 0);
    double last = 0.0;
    for (double tolerance : {1e-3, 1e-4, 1e-5}) {
      const bench::SampledRun r = run(tolerance, c.timedomain.dt_max);
      const bench::RunError e = bench::run_error(r, ref);
      MESSAGE(std::string(s.file) << " tolerance " << tolerance << ": " << r.summary.steps << " steps, history error "
                     << e.history << ", peak error " << e.peak);
      CHECK(e.history <= 3.0 * tolerance);
      if (last > 0.0) CHECK(last / e.history >= 5.0);
      last = e.history;
    }
  }
}
