// The liner units do not allocate per step: begin_trial() and evaluate_point()
// of a track in the marcher's pattern (swap on acceptance, Newton re-evaluations),
// the Fig 3 law, the load balance and the wipeout force.
#include <doctest/doctest.h>

#include <cmath>

#include "allocation_counter.hpp"
#include "rub/elements/liner_track.hpp"
#include "rub/elements/wipeout.hpp"

using namespace rub;
using namespace rub::testing;

TEST_CASE("a liner track step allocates nothing (36,000 cells, 12 blades, Fig 3 blades, wipeout)") {
  LinerTrackParams p;
  p.cells = 36000;
  p.blades = 12;
  p.depth = 1e-3;
  p.radius = 0.3;
  p.width = 0.01;
  p.density = 1500.0;
  p.friction_wear = 0.1;
  p.friction_casing = 0.3;
  p.smoothing_linear = 0.5;
  p.cut = CutLaw(inline_curve_table({100.0, 400.0, 1600.0}, {0.0, 30e-6, 100e-6}, "cut"));
  const LinerTrack track(p);
  PlasticRadialLawParams lp;
  lp.loading = inline_curve_table({0.0, 1e-4, 2e-4, 3e-4}, {0.0, 1000.0, 1800.0, 2200.0}, "L");
  lp.unloading = inline_curve_table({0.0, 1e-4, 2e-4}, {0.0, 2000.0, 4000.0}, "U");
  const PlasticRadialLaw law(lp);
  WipeoutParams wp;
  wp.density = 1500.0;
  wp.width = 0.01;
  wp.stagger = -0.7;
  const Wipeout wipeout(wp);

  LinerTrackState committed = track.initial_state(), trial = track.initial_state();
  std::vector<BladeLawState> lc(12), lt(12);
  LinerPointResult r;
  WipeoutForce f;
  const double omega = 300.0, dt = 0.8 * track.cell_width() / omega;
  const auto step = [&](double t) {
    track.begin_trial(committed, &trial);
    for (int k = 0; k < 12; ++k) {
      const double phi = omega * t + 2.0 * 3.141592653589793 * k / 12;
      const double e = -5e-6 + 2e-4 * std::max(0.0, std::cos(phi - 1.0)) + 0.05 * t;
      REQUIRE(track.evaluate_point(k, e, phi, omega, law, lc[static_cast<std::size_t>(k)],
                                   committed, &r, &trial,
                                   &lt[static_cast<std::size_t>(k)]) == Status::ok);
      REQUIRE(wipeout.force(r.cut, omega * 0.3, &f) == Status::ok);
    }
  };
  // Warm up: the first steps place the cursors and give the trial its capacity.
  for (int n = 0; n < 3; ++n) {
    step(n * dt);
    std::swap(committed, trial);
    std::swap(lc, lt);
  }
  const long before = allocations();
  for (int n = 3; n < 3000; ++n) {
    step(n * dt);
    step(n * dt);  // a Newton re-evaluation
    std::swap(committed, trial);
    std::swap(lc, lt);
  }
  CHECK(allocations() - before == 0);
  CHECK(track.removed_volume(committed) > 0.0);
}
