// Centreline snub (paper eqs 2-7 with DESIGN.md's fixes).
#include "rub/elements/centreline_snub.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "element_test_support.hpp"
#include "gradient_check.hpp"
#include "map_params.hpp"
#include "rub/elements/factory.hpp"

using namespace rub;
using namespace rub::testing;

namespace {

constexpr double kC = 1e-4, kK = 1e7, kMu = 0.2;

// A relative displacement of length c (1 + eps) at angle a, rotor or split between both nodes.
Eigen::Vector2d at_radius(double r, double a) { return {r * std::cos(a), r * std::sin(a)}; }

}  // namespace

TEST_CASE("centreline snub: normal force k (R - c) along -n, friction against the rotation") {
  auto e = make_centreline_snub({.clearance = kC, .stiffness = kK, .friction = kMu});
  CHECK_FALSE(e->traits().smooth);
  CHECK_FALSE(e->traits().uses_velocity);
  CHECK(e->initial_history() == nullptr);
  const double a = 0.6;
  const Eigen::Vector2d n(std::cos(a), std::sin(a)), t(-std::sin(a), std::cos(a));
  Eigen::VectorXd q = at_radius(1.5 * kC, a), v = Eigen::Vector2d(0.3, -0.2);
  const Eigen::VectorXd f = force_of(*e, step_at(0, 0, 500.0), q, v);
  const double fn = kK * 0.5 * kC;
  // Normal part: -F_N n (eq 6-7 with the unit vector over R, not R_i).
  CHECK(f.dot(n) == doctest::Approx(-fn).epsilon(1e-12));
  // Friction: mu F_N against +theta (the rotor surface slides in +t for Omega > 0).
  CHECK(f.dot(t) == doctest::Approx(-kMu * fn).epsilon(1e-12));
  // Reversed rotation reverses the friction; no rotation, no friction.
  CHECK(force_of(*e, step_at(0, 0, -500.0), q, v).dot(t) == doctest::Approx(kMu * fn));
  CHECK(std::abs(force_of(*e, step_at(0, 0, 0.0), q, v).dot(t)) < 1e-12 * fn);
  // Open: zero force, including exactly at R = c.
  for (double r : {0.0, 0.5 * kC, 0.999 * kC, kC}) {
    Eigen::VectorXd qo = at_radius(r, a);
    CHECK(force_of(*e, step_at(0, 0, 500.0), qo, v).cwiseAbs().maxCoeff() == 0.0);
  }
  // Probes.
  REQUIRE(e->probe_names().size() == 4);
  Eigen::VectorXd p(4);
  e->probe(step_at(0, 0, 500.0), q, v, nullptr, p);
  CHECK(p[0] == doctest::Approx(fn));
  CHECK(p[1] == doctest::Approx(kMu * fn));
  CHECK(p[2] == doctest::Approx(0.5 * kC));
  CHECK(p[3] == 1.0);
}

TEST_CASE("centreline snub against a stator node: action = reaction, relative motion only") {
  auto e = make_centreline_snub(
      {.rotor_x = 0, .rotor_y = 1, .stator_x = 2, .stator_y = 3, .clearance = kC,
       .stiffness = kK, .friction = kMu});
  REQUIRE(e->dofs().size() == 4);
  Eigen::VectorXd q(4), v = Eigen::VectorXd::Zero(4);
  const Eigen::Vector2d s(3e-5, -7e-5), d = at_radius(1.3 * kC, 2.0);
  q << s + d, s;
  const Eigen::VectorXd f = force_of(*e, step_at(0, 0, 100.0), q, v);
  CHECK((f.head<2>() + f.tail<2>()).norm() == 0.0);
  auto grounded = make_centreline_snub({.clearance = kC, .stiffness = kK, .friction = kMu});
  Eigen::VectorXd qg = d;
  const Eigen::VectorXd fg = force_of(*grounded, step_at(0, 0, 100.0), qg, v.head(2));
  CHECK((f.head<2>() - fg).norm() < 1e-12 * fg.norm());
}

TEST_CASE("centreline snub with radius: regularised Coulomb on Omega rho + whirl") {
  const double rho = 0.3, vreg = 1e-3;
  auto e = make_centreline_snub({.clearance = kC, .stiffness = kK, .friction = kMu,
                                 .radius = rho, .slip_velocity = vreg});
  CHECK(e->traits().uses_velocity);
  const double a = -1.1;
  const Eigen::Vector2d t(-std::sin(a), std::cos(a));
  Eigen::VectorXd q = at_radius(2 * kC, a);
  const double fn = kK * kC;
  // Surface speed 0.3 m/s >> v_reg: full Coulomb against +t.
  Eigen::VectorXd v = Eigen::Vector2d::Zero();
  CHECK(force_of(*e, step_at(0, 0, 1.0), q, v).dot(t) == doctest::Approx(-kMu * fn).epsilon(1e-9));
  // A backward whirl faster than the surface speed reverses the sliding: friction along +t.
  v = -0.5 * t;
  CHECK(force_of(*e, step_at(0, 0, 1.0), q, v).dot(t) == doctest::Approx(kMu * fn).epsilon(1e-9));
  // Sliding exactly cancelled: no friction.
  v = -0.3 * t;
  CHECK(std::abs(force_of(*e, step_at(0, 0, 1.0), q, v).dot(t)) < 1e-9 * fn);
  // Small slip: the tanh law, mu F_N tanh(v_slip / v_reg).
  v = -(0.3 - 0.5e-3) * t;
  CHECK(force_of(*e, step_at(0, 0, 1.0), q, v).dot(t) ==
        doctest::Approx(-kMu * fn * std::tanh(0.5)).epsilon(1e-6));
}

TEST_CASE("centreline snub: Jacobians against finite differences inside and outside contact") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> side(0.02, 0.5);  // relative distance from R = c
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto plain = make_centreline_snub({.rotor_x = 0, .rotor_y = 1, .stator_x = 2, .stator_y = 3,
                                     .clearance = kC, .stiffness = kK, .friction = kMu});
  auto regularised = make_centreline_snub(
      {.rotor_x = 0, .rotor_y = 1, .stator_x = 2, .stator_y = 3, .clearance = kC, .stiffness = kK,
       .friction = kMu, .radius = 0.2, .slip_velocity = 0.05});
  GradientCheckOptions opt;
  opt.q_scale = 1e-6;  // h ~ 6e-12 m: far below the distance to the kink (>= 2e-6 m)
  opt.v_scale = 1e-2;
  int inside = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const bool in = trial % 2 == 0;
    const double r = kC * (in ? 1.0 + side(rng) : 1.0 - side(rng));
    const Eigen::Vector2d s(2e-5 * unit(rng), 2e-5 * unit(rng));
    Eigen::VectorXd q(4), v(4);
    q << s + at_radius(r, angle(rng)), s;
    v << 0.01 * unit(rng), 0.01 * unit(rng), 0.01 * unit(rng), 0.01 * unit(rng);
    // Omega rho near the whirl speeds so that the tanh is in its curved range.
    const Step st = step_at(0.0, 0.0, 0.1 * unit(rng));
    for (const Element* e : {plain.get(), regularised.get()}) {
      const auto res = check_gradients(*e, st, q, v, nullptr, opt);
      INFO(res.message, " worst ", res.worst(), " in ", in);
      CHECK(res.ok(1e-6));
      if (in) CHECK(res.dfdq.cwiseAbs().maxCoeff() > 0.1 * kK);
      else CHECK(res.force.cwiseAbs().maxCoeff() == 0.0);
      inside += in;
    }
  }
  CHECK(inside == 400);
}

TEST_CASE("centreline snub: the same (empty) history gives the same force every call") {
  auto e = make_centreline_snub({.clearance = kC, .stiffness = kK, .friction = kMu, .radius = 0.1});
  Eigen::VectorXd q = at_radius(1.2 * kC, 0.3), v = Eigen::Vector2d(0.02, 0.01);
  const Eigen::VectorXd f1 = force_of(*e, step_at(0, 0, 50.0), q, v);
  const Eigen::VectorXd f2 = force_of(*e, step_at(0, 0, 50.0), q, v);
  CHECK((f1.array() == f2.array()).all());
}

TEST_CASE("centreline snub from a table: keys and errors") {
  const Eigen::MatrixXd m = Eigen::MatrixXd::Identity(4, 4);
  const LinearModel model = model_of({"disk.x", "disk.y", "ring.x", "ring.y"}, m, m);
  MapParams p("[element 1]");
  p.set("type", "centreline_snub").set("rotor", "disk").set("clearance", 1e-4)
      .set("stiffness", 1e7).set("friction", 0.02);
  auto g = make_element(p, model);
  CHECK(g->dofs().size() == 2);
  CHECK(p.unasked().empty());
  p.set("stator", "ring");
  auto s = make_element(p, model);
  REQUIRE(s->dofs().size() == 4);
  CHECK(s->dofs()[2] == 2);
  p.set("clearance", -1e-4);
  CHECK_THROWS_WITH_AS(make_element(p, model),
                       doctest::Contains("[element 1] clearance = -0.0001: must be >= 0"),
                       InputError);
  p.set("clearance", 1e-4).set("stiffness", 0.0);
  CHECK_THROWS_WITH_AS(make_element(p, model), doctest::Contains("stiffness = 0: must be > 0"),
                       InputError);
  p.set("stiffness", 1e7).set("friction", -0.1);
  CHECK_THROWS_WITH_AS(make_element(p, model), doctest::Contains("friction = -0.1: must be >= 0"),
                       InputError);
  p.set("friction", 0.1).set("stator", "casing");
  CHECK_THROWS_WITH_AS(make_element(p, model), doctest::Contains("stator = \"casing\""),
                       InputError);
}

TEST_CASE("centreline snub: one contact point; the step hint is the time to close the gap") {
  auto e = make_centreline_snub({.clearance = kC, .stiffness = kK, .friction = kMu});
  const auto* points = dynamic_cast<const ContactPoints*>(e.get());
  REQUIRE(points != nullptr);
  REQUIRE(points->contact_points() == 1);
  CHECK(points->contact_point_name(0) == "contact");
  std::vector<unsigned char> state(1, 9);
  const Eigen::VectorXd v = Eigen::Vector2d(0.1, 0.0);
  for (double r : {0.5 * kC, kC, 1.01 * kC}) {
    const Eigen::VectorXd q = at_radius(r, 0.3);
    points->contact_states(step_at(0, 0, 100.0), q, v, nullptr, state);
    CHECK(state[0] == (r > kC ? 1 : 0));
  }
  // Open at R = c/2 along x, closing at 0.1 m/s radially: the gap c/2 closes in
  // c/2 / 0.1 s.
  Step s = step_at(0.0, 0.0, 100.0);
  s.to.t = 1e-4;  // last step 1e-4 s
  const Eigen::VectorXd q = at_radius(0.5 * kC, 0.0);
  CHECK(points->step_hint(s, q, v, nullptr) == doctest::Approx(0.5 * kC / 0.1));
  // Moving away, or in contact, or the onset within a quarter of the last step: no wish.
  CHECK(std::isinf(points->step_hint(s, q, -v, nullptr)));
  CHECK(std::isinf(points->step_hint(s, at_radius(1.1 * kC, 0.0), v, nullptr)));
  CHECK(std::isinf(points->step_hint(s, at_radius(kC - 2e-6, 0.0), v, nullptr)));  // 2e-5 s
}
