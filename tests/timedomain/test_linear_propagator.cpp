// The linear propagator (MarcherOptions::linear_propagator, Factorization::
// propagator): a step's linear part by one product with S^-1 [K C E_F] gives the
// steps of the residual-and-solve path to round-off, on every scheme, with contact
// and non-proportional damping; a checkpoint taken after propagated steps (the committed
// linear force not kept between them) restarts to the uninterrupted run.

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "marcher_fixtures.hpp"
#include "rub/elements/damping.hpp"

using namespace rub;
using namespace rub::test;
using std::numbers::pi;

namespace {

// A chain of 16 masses on springs to ground; damping either by two dashpots (mass 5
// and the tip: not proportional, folded into C) or Rayleigh (proportional: the
// propagator's one-block form); a gap spring (a stop) at the tip, a cubic spring
// between masses 3 and 4 and a harmonic force at the tip: three forced DOFs of 16,
// so the propagator applies.
struct Chain16 {
  LinearModel model;
  std::vector<std::unique_ptr<Element>> elements;
  static constexpr Index n = 16;
  explicit Chain16(bool rayleigh = false) : model(chain()) {
    elements.push_back(make_gap_spring({.dof_a = n - 1, .gap = 1.0e-4, .stiffness = 2.0e6}));
    elements.push_back(make_cubic_spring({.dof_a = 3, .dof_b = 4, .k3 = 1.0e10}));
    if (rayleigh) {
      elements.push_back(make_rayleigh_damping({.alpha = 3.0, .beta = 2.0e-5}, model));
    } else {
      elements.push_back(make_dashpot({.dof_a = 5, .c = 3.0}));
      elements.push_back(make_dashpot({.dof_a = n - 1, .c = 1.0}));
    }
    elements.push_back(make_harmonic_force({.dof = n - 1, .amplitude = 60.0, .order = 1.0}));
  }
  static LinearModel chain() {
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n), k = Eigen::MatrixXd::Zero(n, n);
    for (Index i = 0; i < n; ++i) {
      m(i, i) = 0.2 + 0.01 * double(i);
      k(i, i) += 1.0e5;  // to ground
      if (i + 1 < n) {
        k(i, i) += 2.0e5, k(i + 1, i + 1) += 2.0e5;
        k(i, i + 1) -= 2.0e5, k(i + 1, i) -= 2.0e5;
      }
    }
    return make_model(m, k);
  }
};

}  // namespace

TEST_CASE("the linear propagator gives the residual-and-solve steps to round-off") {
  const auto schedule = constant_speed(2.0 * pi * 60.0);
  for (const bool rayleigh : {false, true})
  for (Scheme s : kSchemes) {
    Chain16 cc(rayleigh);
    MarcherOptions o;
    o.scheme = s;
    o.rho_inf = s == Scheme::hht ? 0.7 : 0.8;
    o.tolerance = 1e-4;
    o.dt_max = 2e-4;
    o.dt_event = 2e-5;
    Marcher with(cc.model, raw(cc.elements), *schedule, o);
    o.linear_propagator = false;
    Marcher without(cc.model, raw(cc.elements), *schedule, o);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(Chain16::n);
    with.set_state(0.0, zero, zero);
    without.set_state(0.0, zero, zero);
    double peak = 0.0;
    int closings = 0;
    bool was = false;
    // Step by step in 0.1 ms chunks so that the runs are compared along the way.
    double worst = 0.0;
    MarcherSummary ra, rb;
    for (int k = 1; k <= 2000; ++k) {
      ra = with.advance_to(k * 1e-4);
      rb = without.advance_to(k * 1e-4);
      REQUIRE(ra.ok());
      REQUIRE(rb.ok());
      peak = std::max(peak, with.q().lpNorm<Eigen::Infinity>());
      worst = std::max(worst, (with.q() - without.q()).lpNorm<Eigen::Infinity>());
      const bool now = with.q()[Chain16::n - 1] > 1.0e-4;
      closings += now && !was;
      was = now;
    }
    INFO("rayleigh " << rayleigh << ", scheme " << int(s) << " propagator: " << ra.brief() << "; solve: " << rb.brief()
                   << "; worst difference " << worst / peak << " of the peak");
    CHECK(closings >= 5);  // the stop closes and opens many times
    // All but the steps cut to land on a chunk end (off the ladder: no propagator).
    CHECK(ra.propagated_steps >= ra.steps * 9 / 10);
    CHECK(rb.propagated_steps == 0);
    CHECK(ra.steps == rb.steps);
    CHECK(ra.rejected_steps == rb.rejected_steps);
    CHECK(ra.contact_events == rb.contact_events);
    CHECK(worst <= 1e-9 * peak);
  }
}

TEST_CASE("a checkpoint after propagated steps restarts to the uninterrupted run") {
  Chain16 cc;
  const auto schedule = constant_speed(2.0 * pi * 60.0);
  MarcherOptions o;
  o.tolerance = 1e-4;
  o.dt_max = 2e-4;
  o.dt_event = 2e-5;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(Chain16::n);
  Marcher whole(cc.model, raw(cc.elements), *schedule, o);
  whole.set_state(0.0, zero, zero);
  const auto r_whole = whole.advance_to(0.2);
  REQUIRE(r_whole.ok());
  Marcher first(cc.model, raw(cc.elements), *schedule, o);
  first.set_state(0.0, zero, zero);
  std::atomic<bool> stop{false};
  const auto r1 = first.advance_to(
      0.2, [&](const MarchPoint&, const MarchPoint& to) { stop = to.instant.t > 0.0731; }, &stop);
  REQUIRE(r1.status == "interrupted");
  Marcher second(cc.model, raw(cc.elements), *schedule, o);
  second.restore(first.save());
  const auto r2 = second.advance_to(0.2);
  REQUIRE(r2.ok());
  INFO(r_whole.brief() << " / " << r2.brief());
  CHECK(r2.steps == r_whole.steps);
  CHECK(r2.rejected_steps == r_whole.rejected_steps);
  // Bit for bit (issue 15): the restored run takes the same steps and the same values.
  CHECK((second.q() - whole.q()).lpNorm<Eigen::Infinity>() == 0.0);
  CHECK((second.v() - whole.v()).lpNorm<Eigen::Infinity>() == 0.0);
}
