// The marcher sees every contact point (issue 9 item 5): per-point contact events
// from the ContactPoints capability (one point for other non-smooth elements), the
// per-point counts in MarcherSummary and checkpoints, and the elements' step hints.

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "marcher_fixtures.hpp"
#include "rub/elements/annular_snub.hpp"
#include "rub/elements/contact_points.hpp"

using namespace rub;
using namespace rub::test;
using std::numbers::pi;

namespace {

// A rotor (x, y on springs) whirling inside six blades' worth of casing with a
// high spot: blades touch the spot and the casing in turn.
struct WhirlCase {
  LinearModel model = make_model(Eigen::Matrix2d::Identity() * 10.0,
                                 Eigen::Matrix2d::Identity() * 4.0e6);
  std::unique_ptr<AnnularSnub> snub;
  std::unique_ptr<Element> gap;
  WhirlCase() {
    CasingProfileParams spot{.kind = ProfileKind::high_spot, .angle = 0.5, .width = 0.3,
                             .height = 6e-5};
    snub = std::make_unique<AnnularSnub>(AnnularSnubParams{
        .blades = 6, .stiffness = 2e6, .clearance = 1e-4, .friction = 0.1, .profiles = {spot}});
    gap = make_gap_spring({.dof_a = 1, .gap = 1.15e-4, .stiffness = 1e6});
  }
  std::vector<const Element*> elements() const { return {snub.get(), gap.get()}; }
  static Eigen::VectorXd q0() { return Eigen::Vector2d(1.2e-4, 0.0); }
  static Eigen::VectorXd v0() { return Eigen::Vector2d(0.0, 1.2e-4 * 632.0); }
};

// Counts, per blade and for the gap spring, the state changes between step ends
// as the marcher's observer sees them.
struct Observed {
  std::vector<long> blades = std::vector<long>(6, 0);
  long gap = 0;
  long event_steps = 0;
  double longest_event_step = 0.0;
};

Marcher::StepObserver observe(const WhirlCase& c, Observed* o) {
  return [&c, o](const MarchPoint& from, const MarchPoint& to) {
    const ContactPoints& points = *c.snub;
    std::vector<unsigned char> a(6), b(6);
    points.contact_states(Step{from.instant, from.instant}, from.q->head(2), from.v->head(2),
                          nullptr, a);
    points.contact_states(Step{from.instant, to.instant}, to.q->head(2), to.v->head(2), nullptr,
                          b);
    bool event = false;
    for (size_t j = 0; j < 6; ++j)
      if (a[j] != b[j]) ++o->blades[j], event = true;
    if (((*from.q)[1] > 1.15e-4) != ((*to.q)[1] > 1.15e-4)) ++o->gap, event = true;
    if (event) {
      ++o->event_steps;
      o->longest_event_step = std::max(o->longest_event_step, to.instant.t - from.instant.t);
    }
  };
}

}  // namespace

TEST_CASE("contact events are counted per blade and per element, each step with one short") {
  WhirlCase c;
  const auto schedule = constant_speed(2.0 * pi * 40.0);
  MarcherOptions o;
  o.tolerance = 1e-4;
  o.dt_max = 2e-4;
  o.dt_event = 2e-5;
  Marcher m(c.model, c.elements(), *schedule, o);
  m.set_state(0.0, WhirlCase::q0(), WhirlCase::v0());
  Observed seen;
  const MarcherSummary r = m.advance_to(0.2, observe(c, &seen));
  INFO(r.brief());
  REQUIRE(r.ok());
  REQUIRE(r.contact_points.size() == 7);
  long sum = 0;
  for (size_t j = 0; j < 6; ++j) {
    const ContactCount& p = r.contact_points[j];
    CHECK(p.element == 0);
    CHECK(p.point == "blade" + std::to_string(j + 1));
    CHECK(p.events == seen.blades[j]);
    CHECK(p.events >= 4);  // every blade meets the spot and leaves it
    sum += p.events;
  }
  const ContactCount& g = r.contact_points[6];
  CHECK(g.element == 1);
  CHECK(g.point == "contact");
  CHECK(g.events == seen.gap);
  CHECK(g.events >= 2);
  CHECK(r.contact_events == sum + g.events);
  // Several points may change in one step; every such step is at most dt_event.
  CHECK(seen.event_steps >= 10);
  CHECK(seen.longest_event_step <= o.dt_event * (1 + 1e-12));
}

TEST_CASE("smooth elements have no contact points") {
  const LinearModel model = oscillator(1.0, 1.0e4);
  auto cubic = make_cubic_spring({.dof_a = 0, .k3 = 1e9});
  auto force = make_harmonic_force({.dof = 0, .amplitude = 1.0, .order = 1.0});
  const auto schedule = constant_speed(100.0);
  Marcher m(model, {cubic.get(), force.get()}, *schedule, MarcherOptions{});
  m.set_state(0.0, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1));
  const MarcherSummary r = m.advance_to(0.01);
  REQUIRE(r.ok());
  CHECK(r.contact_points.empty());
  CHECK(r.contact_events == 0);
}

TEST_CASE("per-point counts and states continue across save and restore") {
  WhirlCase c;
  const auto schedule = constant_speed(2.0 * pi * 40.0);
  MarcherOptions o;
  o.tolerance = 1e-4;
  o.dt_max = 2e-4;
  Marcher a(c.model, c.elements(), *schedule, o), b(c.model, c.elements(), *schedule, o);
  a.set_state(0.0, WhirlCase::q0(), WhirlCase::v0());
  REQUIRE(a.advance_to(0.1).ok());
  b.restore(a.save());
  const MarcherSummary ra = a.advance_to(0.2), rb = b.advance_to(0.2);
  REQUIRE(ra.ok());
  REQUIRE(rb.ok());
  CHECK(ra.steps == rb.steps);
  REQUIRE(ra.contact_points.size() == rb.contact_points.size());
  for (size_t i = 0; i < ra.contact_points.size(); ++i)
    CHECK(ra.contact_points[i].events == rb.contact_points[i].events);
  CHECK(ra.contact_events == rb.contact_events);
  CHECK((a.q() - b.q()).norm() == 0.0);
}

// A force-free element with one contact point (never in contact) that asks for
// steps of at most `hint` from t = `from` on.
class Hinter final : public Element, public ContactPoints {
 public:
  Hinter(Index dof, double from, double hint) : dof_{dof}, from_(from), hint_(hint) {}
  std::span<const Index> dofs() const override { return dof_; }
  Traits traits() const override {
    Traits t;
    t.smooth = false;
    return t;
  }
  Status evaluate(const Step&, ConstVec, ConstVec, const History*, Vec force, Mat* dfdq,
                  Mat* dfdv, History*) const override {
    force.setZero();
    if (dfdq) dfdq->setZero();
    if (dfdv) dfdv->setZero();
    return Status::ok;
  }
  int contact_points() const override { return 1; }
  std::string contact_point_name(int) const override { return "p"; }
  void contact_states(const Step&, ConstVec, ConstVec, const History*,
                      std::span<unsigned char> in_contact) const override {
    in_contact[0] = 0;
  }
  double step_hint(const Step& step, ConstVec, ConstVec, const History*) const override {
    return step.to.t >= from_ ? hint_ : std::numeric_limits<double>::infinity();
  }

 private:
  std::array<Index, 1> dof_;
  double from_, hint_;
};

TEST_CASE("the steps follow the elements' step hints") {
  // From t = 0.05 the element asks for 3e-4 s: the marcher takes the deepest
  // ladder step at or below it (dt_max / 8 = 2.5e-4 s), where the error control
  // alone keeps dt_max (the error per step: per unit step at tolerance 1 the
  // control takes 7e-4 s on this orbit, with the weights' floor at the motion).
  WhirlCase c;
  Hinter hinter(0, 0.05, 3e-4);
  const auto schedule = constant_speed(2.0 * pi * 40.0);
  MarcherOptions o;
  o.tolerance = 1.0;
  o.error_time = 0.0;
  o.dt_max = 2e-3;
  o.dt_initial = o.dt_max;
  Marcher m(c.model, {&hinter}, *schedule, o);
  m.set_state(0.0, WhirlCase::q0(), WhirlCase::v0());
  double longest_before = 0.0, longest_after = 0.0, shortest_after = 1.0;
  const MarcherSummary r = m.advance_to(0.1, [&](const MarchPoint& from, const MarchPoint& to) {
    const double h = to.instant.t - from.instant.t;
    if (from.instant.t < 0.05 * (1 - 1e-12)) {
      longest_before = std::max(longest_before, h);
    } else if (to.instant.t < 0.1 - 1e-9) {  // the last step may land short on t_end
      longest_after = std::max(longest_after, h);
      shortest_after = std::min(shortest_after, h);
    }
  });
  INFO(r.brief());
  REQUIRE(r.ok());
  CHECK(longest_before == doctest::Approx(o.dt_max));
  CHECK(longest_after == doctest::Approx(o.dt_max / 8));
  CHECK(shortest_after == doctest::Approx(o.dt_max / 8));
  CHECK(r.contact_points.size() == 1);
  CHECK(r.contact_events == 0);
}
