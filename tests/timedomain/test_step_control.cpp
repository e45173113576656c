// Step control of the marcher across the ends of advance_to(): a run marched in
// chunks (as rubtm does between checkpoints) takes the steps of an uninterrupted
// run, never a round-off long sliver whose acceleration (x - qa) / (beta h^2)
// would be mostly round-off.

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "marcher_fixtures.hpp"

using namespace rub;
using namespace rub::test;
using std::numbers::pi;

namespace {

// A forced oscillator with a stop: smooth stretches and contact changes.
struct StopCase {
  LinearModel model = oscillator(1.0, 4.0e4);
  std::vector<std::unique_ptr<Element>> elements;
  StopCase() {
    elements.push_back(make_gap_spring({.dof_a = 0, .gap = 1.0e-3, .stiffness = 4.0e5}));
    elements.push_back(make_harmonic_force({.dof = 0, .amplitude = 60.0, .order = 1.0}));
  }
};

Eigen::VectorXd one(double x) { return Eigen::VectorXd::Constant(1, x); }

// Marches to t_end in chunks ending at k * chunk (k * chunk is not a multiple of
// the step in floating point: 3 * 0.2 = 0.6000000000000001).
MarcherSummary chunked(Marcher& m, double chunk, double t_end) {
  MarcherSummary s;
  for (int k = 1; k * chunk <= t_end * (1 + 1e-12); ++k) {
    s = m.advance_to(k * chunk);
    if (!s.ok()) break;
  }
  return s;
}

}  // namespace

TEST_CASE("fixed steps: chunk ends a round-off away from the grid take no sliver steps") {
  StopCase c;
  const auto schedule = constant_speed(2.0 * pi * 30.0);
  const double h = 1.25e-5;  // 0.6 / h = 48000 exactly, 3 * 0.2 is not 0.6
  Marcher a(c.model, raw(c.elements), *schedule, fixed(Scheme::generalized_alpha, h));
  Marcher b(c.model, raw(c.elements), *schedule, fixed(Scheme::generalized_alpha, h));
  for (Marcher* m : {&a, &b}) m->set_state(0.0, one(0.0), one(0.0));
  const MarcherSummary ra = a.advance_to(1.0);
  const MarcherSummary rb = chunked(b, 0.2, 1.0);
  REQUIRE(ra.ok());
  REQUIRE(rb.ok());
  INFO("whole: " << ra.brief() << "; chunked: " << rb.brief());
  CHECK(ra.contact_events > 10);
  MESSAGE(ra.brief() << " / " << rb.brief() << " " << a.q()[0] << " " << b.q()[0]);
  CHECK(rb.steps == ra.steps);
  CHECK(std::abs(b.q()[0] - a.q()[0]) <= 1e-9 * std::abs(a.q()[0]));
  CHECK(std::abs(b.a()[0] - a.a()[0]) <= 1e-9 * std::abs(a.a()[0]));
}

TEST_CASE("adaptive steps: a chunk end just past a step end leaves no sliver") {
  StopCase c;
  const auto schedule = constant_speed(2.0 * pi * 30.0);
  MarcherOptions o;
  o.dt_max = 1e-4;
  o.tolerance = 1.0;  // the steps stay at dt_max: the chunk ends decide
  o.dt_event = o.dt_max;
  o.force_change = 0.0;
  o.dt_initial = o.dt_max;
  Marcher a(c.model, raw(c.elements), *schedule, o);
  Marcher b(c.model, raw(c.elements), *schedule, o);
  for (Marcher* m : {&a, &b}) m->set_state(0.0, one(0.0), one(0.0));
  // Chunk ends a tiny distance past step ends: without care the next step is
  // 1e-13 s long and its acceleration is noise.
  const double chunk = 0.1 + 2e-13;
  double shortest = 1.0;
  const Marcher::StepObserver shortest_step = [&](const MarchPoint& from, const MarchPoint& to) {
    shortest = std::min(shortest, to.instant.t - from.instant.t);
  };
  REQUIRE(a.advance_to(10 * chunk).ok());
  MarcherSummary rb;
  for (int k = 1; k <= 10; ++k) REQUIRE((rb = b.advance_to(k * chunk, shortest_step)).ok());
  INFO(rb.brief() << ", shortest step " << shortest);
  CHECK(shortest >= 0.25 * o.dt_max);
  // Both runs are accurate to far better than 1e-3 at this step; a noise
  // acceleration would put them apart by O(1).
  CHECK(std::abs(b.q()[0] - a.q()[0]) <= 1e-3 * a.q().cwiseAbs().maxCoeff() + 1e-6);
  CHECK(std::abs(b.a()[0] - a.a()[0]) <= 1e-2 * std::abs(a.a()[0]) + 1.0);
}
