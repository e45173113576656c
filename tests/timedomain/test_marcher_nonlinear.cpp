// The marcher with non-linear and speed-dependent elements: condensed Newton
// against full Newton, checkpoints, step collapse, retry halving, contact
// event limits, speed-dependent matrices.

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "marcher_fixtures.hpp"
#include "rub/elements/gyroscopic.hpp"

using namespace rub;
using namespace rub::test;
using std::numbers::pi;

namespace {

// Three masses in a chain with a cubic spring, a gap spring (a stop), a dashpot
// and a harmonic force: contact opens and closes many times per second.
struct ChainCase {
  LinearModel model;
  std::vector<std::unique_ptr<Element>> elements;
  ChainCase() : model(chain()) {
    elements.push_back(make_cubic_spring({.dof_a = 0, .dof_b = 1, .k3 = 4.0e9}));
    elements.push_back(make_gap_spring({.dof_a = 2, .gap = 1.0e-3, .stiffness = 5.0e6}));
    elements.push_back(make_dashpot({.dof_a = 1, .c = 4.0}));
    elements.push_back(make_harmonic_force({.dof = 0, .amplitude = 40.0, .order = 1.0}));
  }
  static LinearModel chain() {
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(3, 3), k = Eigen::MatrixXd::Zero(3, 3);
    m.diagonal() << 1.0, 0.5, 0.8;
    k << 2.0e4, -1.0e4, 0.0, -1.0e4, 2.0e4, -1.0e4, 0.0, -1.0e4, 1.5e4;
    return make_model(m, k);
  }
};

Eigen::VectorXd start(double a, double b, double c) {
  Eigen::VectorXd x(3);
  x << a, b, c;
  return x;
}

}  // namespace

TEST_CASE("condensed Newton gives the same steps as full Newton") {
  ChainCase cc;
  const auto schedule = constant_speed(2.0 * pi * 14.0);
  for (Scheme s : kSchemes) {
    MarcherOptions o = fixed(s, 2e-4);
    Marcher a(cc.model, raw(cc.elements), *schedule, o);
    o.condensed_newton = false;
    Marcher b(cc.model, raw(cc.elements), *schedule, o);
    for (Marcher* m : {&a, &b}) m->set_state(0.0, start(0.0, 1e-3, 1.2e-3), start(0.1, 0.0, 0.0));
    // One step from a state in contact, then a stretch with many contact changes.
    a.advance_to(2e-4);
    b.advance_to(2e-4);
    CHECK((a.q() - b.q()).lpNorm<Eigen::Infinity>() <= 1e-10 * a.q().lpNorm<Eigen::Infinity>());
    // Then step by step from the same state (b restored from a's checkpoint)
    // through many contact changes.
    int contacts = 0;
    double worst = 0.0;
    bool was = a.q()[2] > 1e-3;
    MarcherSummary ra, rb;
    for (int k = 2; k <= 1500; ++k) {
      b.restore(a.save());
      ra = a.advance_to(k * 2e-4);
      rb = b.advance_to(k * 2e-4);
      REQUIRE(ra.ok());
      REQUIRE(rb.ok());
      worst = std::max(worst, (a.q() - b.q()).lpNorm<Eigen::Infinity>() / a.q().lpNorm<Eigen::Infinity>());
      const bool now = a.q()[2] > 1e-3;
      contacts += now != was;
      was = now;
    }
    INFO("scheme " << int(s) << " condensed: " << ra.brief() << "; full: " << rb.brief()
                   << "; worst relative step difference " << worst);
    CHECK(contacts >= 4);
    CHECK(worst <= 1e-10);
    // The condensed Newton factorised once (one step size); the full one every iteration.
    CHECK(ra.factorizations == 1);
    CHECK(ra.steps == 1500);
    // Over the whole run (not resynchronised) the two stay together too.
    Marcher c(cc.model, raw(cc.elements), *schedule, fixed(s, 2e-4));
    c.set_state(0.0, start(0.0, 1e-3, 1.2e-3), start(0.1, 0.0, 0.0));
    REQUIRE(c.advance_to(0.3).ok());
    o.condensed_newton = false;
    Marcher d(cc.model, raw(cc.elements), *schedule, o);
    d.set_state(0.0, start(0.0, 1e-3, 1.2e-3), start(0.1, 0.0, 0.0));
    const auto rd = d.advance_to(0.3);
    REQUIRE(rd.ok());
    CHECK((c.q() - d.q()).lpNorm<Eigen::Infinity>() <= 1e-7 * c.q().lpNorm<Eigen::Infinity>());
    CHECK(rd.factorizations >= rd.steps);
  }
}

TEST_CASE("save and restore continue to the same result as an uninterrupted run") {
  ChainCase cc;
  const auto schedule = constant_speed(2.0 * pi * 14.0);
  MarcherOptions o;
  o.tolerance = 1e-6;
  o.dt_max = 1e-3;
  Marcher whole(cc.model, raw(cc.elements), *schedule, o);
  whole.set_state(0.0, start(0.0, 0.0, 0.0), start(0.0, 0.0, 0.0));
  const auto r_whole = whole.advance_to(0.4);
  REQUIRE(r_whole.ok());

  Marcher first(cc.model, raw(cc.elements), *schedule, o);
  first.set_state(0.0, start(0.0, 0.0, 0.0), start(0.0, 0.0, 0.0));
  std::atomic<bool> stop{false};
  const auto r1 = first.advance_to(
      0.4, [&](const MarchPoint&, const MarchPoint& to) { stop = to.instant.t > 0.17; }, &stop);
  REQUIRE(r1.status == "interrupted");
  const std::vector<double> checkpoint = first.save();

  Marcher second(cc.model, raw(cc.elements), *schedule, o);
  second.restore(checkpoint);
  CHECK(second.time() == first.time());
  const auto r2 = second.advance_to(0.4);
  REQUIRE(r2.ok());
  INFO(r_whole.brief() << " / " << r2.brief());
  CHECK(r2.steps == r_whole.steps);
  CHECK(r2.rejected_steps == r_whole.rejected_steps);
  const double scale = whole.q().lpNorm<Eigen::Infinity>();
  CHECK((second.q() - whole.q()).lpNorm<Eigen::Infinity>() <= 1e-9 * scale);
  CHECK((second.v() - whole.v()).lpNorm<Eigen::Infinity>() <= 1e-9 * whole.v().lpNorm<Eigen::Infinity>());

  // A checkpoint of another element set, or a cut one, is refused.
  Marcher other(cc.model, {cc.elements[0].get()}, *schedule, o);
  CHECK_THROWS_WITH_AS(other.restore(checkpoint), doctest::Contains("checkpoint"), InputError);
  std::vector<double> cut(checkpoint.begin(), checkpoint.end() - 3);
  CHECK_THROWS_WITH_AS(second.restore(cut), doctest::Contains("checkpoint"), InputError);
}

TEST_CASE("a stiff contact with too large a dt_min is a step collapse, the state kept") {
  // A mass thrown at a very stiff stop: resolving the impact needs tiny steps.
  const LinearModel model = oscillator(1.0, 1.0);
  std::vector<std::unique_ptr<Element>> e;
  e.push_back(make_gap_spring({.dof_a = 0, .gap = 1e-3, .stiffness = 1e13}));
  const auto schedule = constant_speed(0.0);
  MarcherOptions o;
  o.tolerance = 1e-7;
  o.dt_max = 1e-3;
  o.dt_min = 1e-4;
  // Error per step: the 1 us contact phase (3e6 rad/s) resolved to 1e-7 per unit
  // step (error_time) would need steps below the 1e-10 s dt_min of the second run.
  o.error_time = 0.0;
  Marcher m(model, raw(e), *schedule, o);
  m.set_state(0.0, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 1.0));
  double last_t = 0.0;
  const auto r = m.advance_to(0.1, [&](const MarchPoint&, const MarchPoint& to) { last_t = to.instant.t; });
  INFO(r.brief());
  CHECK(r.status == "step collapse");
  CHECK(!r.ok());
  CHECK(r.message.find("dt_min") != std::string::npos);
  CHECK(m.time() == last_t);
  CHECK(m.time() < 2e-3);
  CHECK(m.q().allFinite());
  CHECK(m.q()[0] <= 1e-3 + 1e-9);  // the last accepted state is before the impact
  // With a small enough dt_min the same run completes and rebounds.
  o.dt_min = 1e-10;
  Marcher ok(model, raw(e), *schedule, o);
  ok.set_state(0.0, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 1.0));
  const auto r_ok = ok.advance_to(0.01);
  INFO(r_ok.brief());
  CHECK(r_ok.ok());
  CHECK(ok.v()[0] < -0.9);
}

TEST_CASE("a retry Status halves the step") {
  const LinearModel model = oscillator(1.0, 100.0);
  StepLimiter limiter(0, 2.5e-4);
  const auto schedule = constant_speed(0.0);
  for (bool adaptive : {true, false}) {
    MarcherOptions o;
    o.adaptive = adaptive;
    o.dt_max = 1e-3;
    o.dt_initial = 1e-3;
    o.tolerance = 1.0;  // the error estimate never limits here
    Marcher m(model, {&limiter}, *schedule, o);
    m.set_state(0.0, Eigen::VectorXd::Ones(1), Eigen::VectorXd::Zero(1));
    double longest = 0.0;
    std::vector<double> ends;
    const auto r = m.advance_to(0.01, [&](const MarchPoint& from, const MarchPoint& to) {
      longest = std::max(longest, to.instant.t - from.instant.t);
      ends.push_back(to.instant.t);
    });
    INFO("adaptive " << adaptive << ": " << r.brief());
    REQUIRE(r.ok());
    CHECK(longest == doctest::Approx(2.5e-4).epsilon(1e-12));  // 1e-3 halved twice
    CHECK(r.rejected_steps >= 2);
    if (!adaptive) {
      // The fixed grid is kept: every 4th step ends on a multiple of dt_max.
      CHECK(ends.size() == 40);
      for (size_t i = 3; i < ends.size(); i += 4)
        CHECK(ends[i] == doctest::Approx((i + 1) / 4 * 1e-3).epsilon(1e-12));
    }
  }
}

TEST_CASE("steps in which a contact opens or closes are at most dt_event") {
  ChainCase cc;
  const auto schedule = constant_speed(2.0 * pi * 14.0);
  MarcherOptions o;
  o.tolerance = 1e-4;
  o.dt_max = 2e-3;
  o.dt_event = 1e-4;
  o.error_time = 0.0;  // error per step: the steps away from contact grow to dt_max
  Marcher m(cc.model, raw(cc.elements), *schedule, o);
  m.set_state(0.0, start(0.0, 0.0, 0.0), start(0.0, 0.0, 0.0));
  int changes = 0;
  double longest_change = 0.0, longest = 0.0;
  const auto r = m.advance_to(0.5, [&](const MarchPoint& from, const MarchPoint& to) {
    const double h = to.instant.t - from.instant.t;
    longest = std::max(longest, h);
    if (((*from.q)[2] > 1e-3) != ((*to.q)[2] > 1e-3)) {
      ++changes;
      longest_change = std::max(longest_change, h);
    }
  });
  INFO(r.brief());
  REQUIRE(r.ok());
  CHECK(changes >= 4);
  CHECK(r.contact_events == changes);
  CHECK(longest_change <= 1e-4 * (1 + 1e-12));
  CHECK(longest > 4e-4);  // away from contact events the steps grow
}

TEST_CASE("speed-dependent matrices: exact residual with a stale factorisation") {
  // A rotor's two tilt DOFs with a gyroscopic couple, a speed-dependent (square
  // law) stiffness and a stop, under a speed ramp: the condensed marcher keeps S
  // at a reference speed; it must match the full Newton whose tangent is exact.
  Eigen::MatrixXd mm = Eigen::MatrixXd::Identity(3, 3), k0(3, 3), k1(3, 3);
  mm(2, 2) = 2.0;
  k0 << 4.0e4, 0.0, -1.0e4, 0.0, 4.0e4, 0.0, -1.0e4, 0.0, 2.0e4;
  k1 = k0;
  k1.topLeftCorner(2, 2) *= 1.3;
  SpeedStiffness sk;
  sk.k1 = k1.sparseView();
  sk.omega0 = 0.0;
  sk.omega1 = 400.0;
  const LinearModel model = make_model(mm, k0, sk);
  Gyroscopic gyro({.dof_rx = 0, .dof_ry = 1, .polar_inertia = 0.8});
  auto stop = make_gap_spring({.dof_a = 2, .gap = 2e-4, .stiffness = 1e6});
  auto force = make_harmonic_force({.dof = 0, .amplitude = 30.0, .order = 1.0});
  const std::vector<const Element*> elements{&gyro, stop.get(), force.get()};
  struct Ramp final : SpeedSchedule {
    Instant at(double t) const override { return {t, 100.0 * t + 500.0 * t * t, 100.0 + 1000.0 * t, 1000.0}; }
    std::string describe() const override { return "ramp"; }
  } ramp;
  for (Scheme s : kSchemes) {
    MarcherOptions o = fixed(s, 1e-4);
    o.omega_refresh = 0.05;
    Marcher a(model, elements, ramp, o);
    o.condensed_newton = false;
    Marcher b(model, elements, ramp, o);
    for (Marcher* m : {&a, &b}) m->set_state(0.0, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3));
    const auto ra = a.advance_to(0.3);
    const auto rb = b.advance_to(0.3);
    REQUIRE(ra.ok());
    REQUIRE(rb.ok());
    INFO("scheme " << int(s) << " condensed: " << ra.brief() << "; full: " << rb.brief());
    CHECK(a.q().lpNorm<Eigen::Infinity>() > 2e-4);  // the stop was reached
    CHECK((a.q() - b.q()).lpNorm<Eigen::Infinity>() <= 1e-9 * a.q().lpNorm<Eigen::Infinity>());
    // The speed went from 100 to 400 rad/s: a handful of refreshes, not one per step.
    CHECK(ra.factorizations < 40);
  }
}

TEST_CASE("options are checked and name the key") {
  MarcherOptions o;
  o.dt_min = 1.0;
  CHECK_THROWS_WITH_AS(o.validate(), doctest::Contains("[timedomain] dt_min"), InputError);
  o = MarcherOptions{};
  o.scheme = Scheme::hht;
  o.rho_inf = 0.3;
  CHECK_THROWS_WITH_AS(o.validate(), doctest::Contains("rho_inf"), InputError);
  o = MarcherOptions{};
  o.tolerance = 0.0;
  CHECK_THROWS_WITH_AS(o.validate(), doctest::Contains("tolerance"), InputError);
}

TEST_CASE("sparse factorisations give the dense results") {
  // dense_limit = 0 sends S to SimplicialLDLT (symmetric) or SparseLU (gyroscopic).
  ChainCase cc;
  const auto schedule = constant_speed(2.0 * pi * 14.0);
  MarcherOptions o;
  o.tolerance = 1e-6;
  o.dt_max = 1e-3;
  Marcher dense(cc.model, raw(cc.elements), *schedule, o);
  o.dense_limit = 0;
  Marcher sparse(cc.model, raw(cc.elements), *schedule, o);
  for (Marcher* m : {&dense, &sparse}) m->set_state(0.0, start(0.0, 0.0, 0.0), start(0.0, 0.0, 0.0));
  const auto rd = dense.advance_to(0.2);
  const auto rs = sparse.advance_to(0.2);
  REQUIRE(rd.ok());
  REQUIRE(rs.ok());
  CHECK(rs.steps == rd.steps);
  CHECK((dense.q() - sparse.q()).lpNorm<Eigen::Infinity>() <= 1e-9 * dense.q().lpNorm<Eigen::Infinity>());

  Eigen::MatrixXd mm = Eigen::MatrixXd::Identity(2, 2), kk = 4.0e4 * Eigen::MatrixXd::Identity(2, 2);
  const LinearModel rotor = make_model(mm, kk);
  Gyroscopic gyro({.dof_rx = 0, .dof_ry = 1, .polar_inertia = 0.5});
  const auto spin = constant_speed(300.0);
  MarcherOptions f = fixed(Scheme::generalized_alpha, 1e-4);
  Marcher a(rotor, {&gyro}, *spin, f);
  f.dense_limit = 0;
  Marcher b(rotor, {&gyro}, *spin, f);
  for (Marcher* m : {&a, &b}) m->set_state(0.0, Eigen::Vector2d(1e-3, 0.0), Eigen::Vector2d::Zero());
  REQUIRE(a.advance_to(0.05).ok());
  REQUIRE(b.advance_to(0.05).ok());
  CHECK((a.q() - b.q()).lpNorm<Eigen::Infinity>() <= 1e-12);
}

TEST_CASE("fixed steps restart exactly and keep their factorisation (shooting)") {
  ChainCase cc;
  const auto schedule = constant_speed(2.0 * pi * 14.0);
  const double period = 1.0 / 14.0;
  Marcher m(cc.model, raw(cc.elements), *schedule, fixed(Scheme::generalized_alpha, period / 256));
  const Eigen::VectorXd q0 = start(1e-4, 1e-3, 1.1e-3), v0 = start(0.0, 0.05, 0.0);
  m.set_state(0.0, q0, v0);
  const auto r1 = m.advance_to(period);
  REQUIRE(r1.ok());
  CHECK(r1.steps == 256);
  CHECK(m.time() == period);
  const Eigen::VectorXd q1 = m.q();
  m.set_state(0.0, q0, v0);
  const auto r2 = m.advance_to(period);
  REQUIRE(r2.ok());
  CHECK(r2.steps == 256);
  CHECK(r2.factorizations == 0);  // the cached S(h) is reused
  CHECK((m.q() - q1).lpNorm<Eigen::Infinity>() == 0.0);
}

TEST_CASE("element histories are committed on accepted steps only") {
  ChainCase cc;
  PeakTracker tracker(2);
  std::vector<const Element*> elements = raw(cc.elements);
  elements.push_back(&tracker);
  const auto schedule = constant_speed(2.0 * pi * 14.0);
  MarcherOptions o;
  o.tolerance = 1e-6;
  o.dt_max = 2e-3;
  Marcher m(cc.model, elements, *schedule, o);
  m.set_state(0.0, start(0.0, 0.0, 0.0), start(0.0, 0.0, 0.0));
  double peak = 0.0;
  const auto r = m.advance_to(0.3, [&](const MarchPoint&, const MarchPoint& to) {
    peak = std::max(peak, std::abs((*to.q)[2]));
  });
  REQUIRE(r.ok());
  CHECK(r.rejected_steps > 0);
  const auto* h = dynamic_cast<const PeakTracker::Peak*>(m.history(elements.size() - 1));
  REQUIRE(h != nullptr);
  CHECK(h->count == r.steps);
  CHECK(h->peak == peak);
  CHECK(m.history(0) == nullptr);
  // The history travels with the checkpoint.
  Marcher copy(cc.model, elements, *schedule, o);
  copy.restore(m.save());
  const auto* hc = dynamic_cast<const PeakTracker::Peak*>(copy.history(elements.size() - 1));
  REQUIRE(hc != nullptr);
  CHECK(hc->count == h->count);
  CHECK(hc->peak == h->peak);
}
