// Distributed annular snub: rigid casing with profiles, flexible ring of nodes.
#include "rub/elements/annular_snub.hpp"

#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <random>

#include "element_test_support.hpp"
#include "gradient_check.hpp"
#include "map_params.hpp"
#include "ring_model.hpp"
#include "rub/elements/factory.hpp"

using namespace rub;
using namespace rub::testing;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kC = 1e-4, kK = 2e6, kMu = 0.15;

Eigen::Vector2d er(double a) { return {std::cos(a), std::sin(a)}; }
Eigen::Vector2d et(double a) { return {-std::sin(a), std::cos(a)}; }

Eigen::VectorXd probes(const Element& e, const Step& s, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& v) {
  Eigen::VectorXd p(static_cast<Index>(e.probe_names().size()));
  e.probe(s, q, v, nullptr, p);
  return p;
}

// Smallest |incursion| over the blades, relative to the clearance.
double closest_to_kink(const AnnularSnub& e, const Step& s, const Eigen::VectorXd& q) {
  const Eigen::VectorXd p = probes(e, s, q, q);
  double m = 1e300;
  for (int j = 0; j < e.blades(); ++j) m = std::min(m, std::abs(p[4 * j + 1]));
  return m / kC;
}

AnnularSnubParams ring_params(int blades, const std::vector<double>& angles) {
  AnnularSnubParams p{.rotor_x = 0, .rotor_y = 1, .blades = blades, .stiffness = kK,
                      .clearance = kC, .friction = kMu};
  for (size_t i = 0; i < angles.size(); ++i) {
    p.ring_x.push_back(2 + 2 * static_cast<Index>(i));
    p.ring_y.push_back(3 + 2 * static_cast<Index>(i));
  }
  p.ring_angles = angles;
  return p;
}

}  // namespace

TEST_CASE("annular snub, rigid casing: per-blade law against the closed form") {
  const int n = 12;
  AnnularSnub e({.blades = n, .stiffness = kK, .clearance = kC, .friction = kMu,
                 .blade_angle = 0.1});
  CHECK(e.dofs().size() == 2);
  CHECK(e.initial_history() == nullptr);
  const double theta = 0.37, delta = 1.8 * kC;
  const Step s = step_at(0.0, theta, 300.0);
  Eigen::VectorXd q = Eigen::Vector2d(delta, 0.0), v = Eigen::Vector2d::Zero();
  Eigen::Vector2d expected = Eigen::Vector2d::Zero();
  int contacts = 0;
  for (int j = 0; j < n; ++j) {
    const double phi = theta + 0.1 + 2 * kPi * j / n;
    const double d = delta * std::cos(phi) - kC;
    if (d <= 0) continue;
    ++contacts;
    expected += -kK * d * (er(phi) + kMu * et(phi));  // friction against the rotation
  }
  CHECK(contacts >= 2);
  const Eigen::VectorXd f = force_of(e, s, q, v);
  CHECK((f - expected).norm() < 1e-12 * expected.norm());
  // The net force pushes the rotor back and drags it against the rotation.
  CHECK(f[0] < 0.0);
  CHECK(f[1] < 0.0);
  // Probes: blade forces, incursions, contact flags.
  const Eigen::VectorXd p = probes(e, s, q, v);
  REQUIRE(p.size() == 4 * n);
  CHECK(e.probe_names()[4] == "blade2.force");
  CHECK(e.probe_names()[3] == "blade1.friction");
  int flagged = 0;
  for (int j = 0; j < n; ++j) {
    const double phi = theta + 0.1 + 2 * kPi * j / n;
    CHECK(p[4 * j + 1] == doctest::Approx(delta * std::cos(phi) - kC).epsilon(1e-12));
    CHECK(p[4 * j] == doctest::Approx(std::max(0.0, kK * p[4 * j + 1])));
    CHECK(p[4 * j + 3] == doctest::Approx(kMu * p[4 * j]));
    flagged += p[4 * j + 2] == 1.0;
  }
  CHECK(flagged == contacts);
  // Open inside the clearance in every direction.
  for (double a = 0.0; a < 2 * kPi; a += 0.1) {
    Eigen::VectorXd qo = 0.99 * kC * er(a);
    CHECK(force_of(e, s, qo, v).cwiseAbs().maxCoeff() == 0.0);
  }
}

TEST_CASE("annular snub: profiles change the clearance a blade sees") {
  CasingProfileParams spot{.kind = ProfileKind::high_spot, .angle = 1.0, .width = 0.4,
                           .height = 3 * kC};
  AnnularSnub e({.blades = 1, .stiffness = kK, .clearance = kC, .profiles = {spot}});
  Eigen::VectorXd q = Eigen::Vector2d::Zero(), v = q;
  // Blade exactly on the high spot: incursion 2c, force 2 k c along -e_r.
  Eigen::VectorXd f = force_of(e, step_at(0, 1.0, 10.0), q, v);
  CHECK((f + 2 * kK * kC * er(1.0)).norm() < 1e-9 * kK * kC);
  // Off the spot: open.
  CHECK(force_of(e, step_at(0, 1.3, 10.0), q, v).norm() == 0.0);
  // A rotating spot follows its angular speed.
  spot.angular_speed = 2.0;
  AnnularSnub moving({.blades = 1, .stiffness = kK, .clearance = kC, .profiles = {spot}});
  CHECK(probes(moving, step_at(0.5, 2.0, 10.0), q, v)[1] == doctest::Approx(2 * kC));
  // An advancing segment: height = rate (t - start).
  CasingProfileParams seg{.kind = ProfileKind::segment, .angle = 0.0, .width = 1.0,
                          .rate = 1e-3, .has_rate = true, .start = 0.1};
  AnnularSnub adv({.blades = 1, .stiffness = kK, .clearance = kC, .profiles = {seg}});
  CHECK(probes(adv, step_at(0.05, 0.2, 10.0), q, v)[1] == doctest::Approx(-kC));
  CHECK(probes(adv, step_at(0.3, 0.2, 10.0), q, v)[1] == doctest::Approx(2e-4 - kC));
  CHECK(probes(adv, step_at(0.3, 0.6, 10.0), q, v)[1] == doctest::Approx(-kC));
  // Ovality and an offset casing centre.
  CasingProfileParams oval{.kind = ProfileKind::ovality, .angle = 0.5, .height = 5e-5, .lobes = 2};
  CasingProfileParams off{.kind = ProfileKind::offset, .dx = 2e-5, .dy = -1e-5};
  AnnularSnub both({.blades = 1, .stiffness = kK, .clearance = kC, .profiles = {oval, off}});
  for (double phi : {0.0, 0.5, 2.0, 4.0}) {
    const double c = kC - 5e-5 * std::cos(2 * (phi - 0.5)) + 2e-5 * std::cos(phi) - 1e-5 * std::sin(phi);
    CHECK(probes(both, step_at(1.0, phi, 10.0), q, v)[1] == doctest::Approx(-c).epsilon(1e-12));
  }
  // A ramp rises over its width in the direction of rotation, then steps down.
  CasingProfileParams ramp{.kind = ProfileKind::ramp, .angle = 1.0, .width = 0.5, .height = 4e-5};
  AnnularSnub r({.blades = 1, .stiffness = kK, .clearance = kC, .profiles = {ramp}});
  CHECK(probes(r, step_at(0, 1.25, 1.0), q, v)[1] == doctest::Approx(2e-5 - kC));
  CHECK(probes(r, step_at(0, 1.49, 1.0), q, v)[1] == doctest::Approx(0.98 * 4e-5 - kC));
  CHECK(probes(r, step_at(0, 1.51, 1.0), q, v)[1] == doctest::Approx(-kC));
}

TEST_CASE("annular snub, flexible ring: the pair lookup matches a search, weights interpolate") {
  // Uneven angles, given out of order and beyond 2 pi.
  const std::vector<double> angles = {0.3, 1.0, 2.9, 7.0, 4.0, 5.5};
  AnnularSnub e(ring_params(3, angles));
  REQUIRE(e.ring_size() == 6);
  std::vector<double> sorted;
  for (double a : angles) sorted.push_back(std::fmod(a, 2 * kPi));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> any(-20.0, 20.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const double phi = any(rng);
    const RingWeights rw = e.ring().weights(phi);
    const Index a = rw.a, b = rw.b;
    const double wa = rw.wa, wb = rw.wb;
    CHECK(rw.dw == doctest::Approx(1.0 / std::fmod(sorted[size_t(b)] - sorted[size_t(a)] + 4 * kPi, 2 * kPi)));
    // Brute force: the node at or before phi (cyclically) and the next one.
    const double p = std::fmod(std::fmod(phi, 2 * kPi) + 2 * kPi, 2 * kPi);
    double best = 1e9;
    Index before = -1;
    for (size_t i = 0; i < sorted.size(); ++i) {
      const double gap = std::fmod(p - sorted[i] + 4 * kPi, 2 * kPi);
      if (gap < best) best = gap, before = static_cast<Index>(i);
    }
    CHECK(a == before);
    CHECK(wa + wb == doctest::Approx(1.0));
    CHECK(wb >= 0.0);
    CHECK(wb <= 1.0);
    const double span = std::fmod(sorted[size_t(b)] - sorted[size_t(a)] + 4 * kPi, 2 * kPi);
    CHECK(wb == doctest::Approx(best / span));
  }
}

TEST_CASE("annular snub, flexible ring: casing forces are the transpose of the interpolation") {
  const std::vector<double> angles = {0.0, 0.9, 2.0, 3.3, 4.1, 5.2};
  AnnularSnubParams prm = ring_params(1, angles);
  prm.radius = 0.3;
  prm.slip_velocity = 0.01;
  AnnularSnub e(prm);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const double theta = 3 * kPi * unit(rng);
    const Step s = step_at(0.0, theta, 5.0 * unit(rng));
    Eigen::VectorXd q(14), v(14);
    for (Index i = 0; i < 14; ++i) q[i] = 2e-5 * unit(rng), v[i] = 0.01 * unit(rng);
    q.head(2) += 1.5 * kC * er(theta);  // the single blade in contact
    const Eigen::VectorXd f = force_of(e, s, q, v);
    // The exact geometry: the casing is interpolated at the contact angle phi_c.
    const RingWeights rw = e.ring().weights(e.report(s, q, v, nullptr, 0).kinematics.angle);
    const Index a = rw.a, b = rw.b;
    const double wa = rw.wa, wb = rw.wb;
    // Interpolation P: u_casing = P u_ring; casing forces must be -P^T F_rotor.
    Eigen::MatrixXd pmat = Eigen::MatrixXd::Zero(2, 12);
    pmat.block<2, 2>(0, 2 * a) += wa * Eigen::Matrix2d::Identity();
    pmat.block<2, 2>(0, 2 * b) += wb * Eigen::Matrix2d::Identity();
    const Eigen::VectorXd expected = -pmat.transpose() * f.head(2);
    CHECK((f.tail(12) - expected).norm() <= 1e-12 * f.head(2).norm());
    // Action = reaction: the forces sum to zero.
    CHECK((f.head(2) + f.segment(2, 12).reshaped(2, 6).rowwise().sum()).norm() <=
          1e-12 * f.head(2).norm());
    // Virtual work of the normal force: f . dq = -F_N d(incursion) for any dq
    // (friction-free copy of the element, in the projection: with the exact
    // geometry the ring's slope along the casing adds a part of order u / R).
    AnnularSnubParams frictionless = prm;
    frictionless.friction = 0.0;
    frictionless.radius.reset();
    AnnularSnub e0(frictionless);
    Eigen::VectorXd dq(14);
    for (Index i = 0; i < 14; ++i) dq[i] = unit(rng);
    const double h = 1e-9;
    const Eigen::VectorXd qp = q + h * dq, qm = q - h * dq;
    const double dd = (probes(e0, s, qp, v)[1] - probes(e0, s, qm, v)[1]) / (2 * h);
    const double fn = probes(e0, s, q, v)[0];
    CHECK(force_of(e0, s, q, v).dot(dq) == doctest::Approx(-fn * dd).epsilon(1e-7));
    ++checked;
  }
  CHECK(checked == 200);
}

TEST_CASE("annular snub: Jacobians against finite differences, rigid and flexible") {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  CasingProfileParams spot{.kind = ProfileKind::high_spot, .angle = 2.0, .width = 0.8,
                           .height = 4e-5};
  CasingProfileParams oval{.kind = ProfileKind::ovality, .angle = 0.3, .height = 2e-5, .lobes = 3};
  AnnularSnub rigid({.blades = 12, .stiffness = kK, .clearance = kC, .friction = kMu,
                     .profiles = {spot, oval}});
  AnnularSnubParams flex = ring_params(12, {0.1, 0.8, 1.9, 2.5, 3.3, 4.4, 5.0, 5.9});
  flex.profiles = {spot};
  AnnularSnub flexible(flex);
  flex.radius = 0.25;
  flex.slip_velocity = 0.05;
  AnnularSnub regularised(flex);
  GradientCheckOptions opt;
  opt.q_scale = 1e-6;
  opt.v_scale = 1e-2;
  int checked = 0, with_contact = 0;
  for (int trial = 0; trial < 600 && checked < 300; ++trial) {
    const double theta = 2 * kPi * unit(rng);
    const double omega = 0.2 * unit(rng);  // Omega rho ~ whirl: the tanh is curved
    const Step s = step_at(0.3, theta, omega);
    Eigen::VectorXd q(18), v(18);
    for (Index i = 0; i < 18; ++i) q[i] = 3e-5 * unit(rng), v[i] = 0.01 * unit(rng);
    q.head(2) += 1.3 * kC * er(theta + kPi * unit(rng));
    // Keep every blade away from its contact kink (FD steps are ~6e-10 m).
    if (closest_to_kink(flexible, s, q) < 0.01 || closest_to_kink(regularised, s, q) < 0.01 ||
        closest_to_kink(rigid, s, q.head(2)) < 0.01)
      continue;
    ++checked;
    for (const AnnularSnub* e : {&flexible, &regularised}) {
      const auto r = check_gradients(*e, s, q, v, nullptr, opt);
      INFO(r.message, " worst ", r.worst());
      CHECK(r.ok(1e-6));
      with_contact += r.force.cwiseAbs().maxCoeff() > 0.0;
    }
    const Eigen::VectorXd qr = q.head(2), vr = v.head(2);
    const auto r = check_gradients(rigid, s, qr, vr, nullptr, opt);
    INFO(r.message, " worst ", r.worst());
    CHECK(r.ok(1e-6));
  }
  CHECK(checked == 300);
  CHECK(with_contact > 300);
}

TEST_CASE("annular snub: a static load deflects a ring model by what its stiffness predicts") {
  RingSpec spec;
  spec.nodes = 8;
  spec.start = 0.2;
  const LinearModel model = ring_model(spec);
  MapParams p("[element 1]");
  std::vector<std::string> nodes;
  for (int i = 1; i <= spec.nodes; ++i) nodes.push_back(ring_node_name(i));
  p.set("type", "annular_snub").set("rotor", "disk").set("blades", 1).set("stiffness", kK)
      .set("clearance", kC).set("friction", 0.0).set("ring_nodes", nodes).set("ring_start", 0.2);
  auto element = make_element(p, model);
  CHECK(p.unasked().empty());
  const Index m = 2 * spec.nodes;
  REQUIRE(static_cast<Index>(element->dofs().size()) == 2 + m);
  const Eigen::MatrixXd kcc = Eigen::MatrixXd(model.stiffness()).bottomRightCorner(m, m);
  const auto& snub = dynamic_cast<const AnnularSnub&>(*element);

  for (double phi : {0.2 + 2 * kPi / 8, 1.3, 4.0}) {  // on a node and between nodes
    CAPTURE(phi);
    const Step s = step_at(0.0, phi, 100.0);
    const double delta = 3 * kC;  // rotor held at 3 c along the blade
    // Newton on the ring: K_cc u = f_ring(u) with the rotor prescribed.
    Eigen::VectorXd q = Eigen::VectorXd::Zero(2 + m), v = q;
    q.head(2) = delta * er(phi);
    Eigen::VectorXd f(2 + m);
    Eigen::MatrixXd jq(2 + m, 2 + m), jv(2 + m, 2 + m);
    Eigen::Ref<Eigen::MatrixXd> rq(jq), rv(jv);
    for (int it = 0; it < 10; ++it) {
      REQUIRE(element->evaluate(s, q, v, nullptr, f, &rq, &rv, nullptr) == Status::ok);
      const Eigen::VectorXd residual = f.tail(m) - kcc * q.tail(m);
      if (residual.norm() < 1e-12 * kK * kC) break;
      q.tail(m) -= (jq.bottomRightCorner(m, m) - kcc).lu().solve(residual);
    }
    // Prediction: series springs, blade k and casing compliance g = b^T K_cc^-1 b,
    // b = P^T e_r the radial interpolation vector.
    const RingWeights rw = snub.ring().weights(phi);
    const Index a = rw.a, b = rw.b;
    const double wa = rw.wa, wb = rw.wb;
    Eigen::VectorXd bv = Eigen::VectorXd::Zero(m);
    bv.segment<2>(2 * a) += wa * er(phi);
    bv.segment<2>(2 * b) += wb * er(phi);
    const Eigen::VectorXd kinv_b = kcc.lu().solve(bv);
    const double g = bv.dot(kinv_b);
    const double fn = (delta - kC) / (1.0 / kK + g);
    const Eigen::VectorXd pr = probes(*element, s, q, v);
    CHECK(pr[0] == doctest::Approx(fn).epsilon(1e-9));
    CHECK((q.tail(m) - fn * kinv_b).norm() < 1e-9 * (fn * kinv_b).norm());
    // The casing deflects outwards at the blade by F_N g (a stiffer ring: less).
    CHECK(bv.dot(q.tail(m)) == doctest::Approx(fn * g).epsilon(1e-9));
    CHECK(fn < kK * (delta - kC));
  }
}

TEST_CASE("annular snub from a table: profiles, ring and parameter errors") {
  RingSpec spec;
  spec.nodes = 6;
  const LinearModel model = ring_model(spec);
  MapParams p("[element 3]");
  p.set("type", "annular_snub").set("rotor", "disk").set("blades", 12).set("stiffness", kK)
      .set("clearance", kC).set("friction", 0.1).set("blade_angle", 0.05);
  p.add("profiles", MapParams().set("kind", "high_spot").set("angle", 1.0).set("width", 0.3)
                        .set("height", 5e-5));
  p.add("profiles", MapParams().set("kind", "ovality").set("lobes", 3).set("amplitude", 1e-5));
  p.add("profiles", MapParams().set("kind", "offset").set("dx", 1e-5));
  p.add("profiles", MapParams().set("kind", "segment").set("angle", 3.0).set("width", 0.5)
                        .set("rate", 1e-4).set("start", 0.5));
  auto e = make_element(p, model);
  CHECK(e->dofs().size() == 2);
  CHECK(e->probe_names().size() == 48);
  CHECK(p.unasked().empty());

  auto expect_error = [&](MapParams q, const std::string& what) {
    CAPTURE(what);
    CHECK_THROWS_WITH_AS(make_element(q, model), doctest::Contains(what.c_str()), InputError);
  };
  expect_error(MapParams(p).set("blades", 0), "[element 3] blades = 0: must be >= 1");
  expect_error(MapParams(p).set("clearance", -1e-4), "[element 3] clearance = -0.0001: must be >= 0");
  expect_error(MapParams(p).set("stiffness", -2.0), "[element 3] stiffness = -2: must be > 0");
  expect_error(MapParams(p).set("friction", -0.5), "[element 3] friction = -0.5: must be >= 0");
  expect_error(MapParams(p).set("rotor", "shaft"), "rotor = \"shaft\": node 'shaft' is not in the model");
  expect_error(MapParams(p).set("ring_nodes", std::vector<std::string>{"c1", "c2", "c9"}),
               "ring_nodes");
  expect_error(MapParams(p).set("ring_nodes", std::vector<std::string>{"c1", "c2", "c3"})
                   .set("ring_angles", std::vector<double>{0.0, 1.0, 1.0}),
               "two ring nodes share an angle");
  MapParams bad_profile(p);
  bad_profile.erase("profiles");
  bad_profile.set("profile", MapParams().set("kind", "bump").set("height", 1.0));
  expect_error(bad_profile, "kind = \"bump\"");
  bad_profile.set("profile", MapParams().set("kind", "high_spot").set("height", 1e-5).set("width", -1.0));
  expect_error(bad_profile, "width = -1");
  // A flexible ring from the model, evenly spaced.
  std::vector<std::string> nodes;
  for (int i = 1; i <= 6; ++i) nodes.push_back(ring_node_name(i));
  MapParams ring(p);
  ring.set("ring_nodes", nodes).set("ring_start", 0.0);
  auto flex = make_element(ring, model);
  CHECK(flex->dofs().size() == 14);
  CHECK(flex->dofs()[2] == 2);
  CHECK(flex->dofs()[13] == 13);
}

TEST_CASE("annular snub: evaluate_sparse gives the same force and the dense Jacobians' entries") {
  AnnularSnubParams prm = ring_params(24, {0.0, 0.7, 1.6, 2.2, 3.0, 3.9, 4.6, 5.5});
  prm.radius = 0.2;
  prm.slip_velocity = 0.05;
  const AnnularSnub e(prm);
  const SparseJacobian* sparse_capability = dynamic_cast<const SparseJacobian*>(
      static_cast<const Element*>(&e));
  REQUIRE(sparse_capability != nullptr);
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Step s = step_at(0.0, 2 * kPi * unit(rng), 0.3 * unit(rng));
    Eigen::VectorXd q(18), v(18);
    for (Index i = 0; i < 18; ++i) q[i] = 3e-5 * unit(rng), v[i] = 0.01 * unit(rng);
    q.head(2) += 1.5 * kC * er(kPi * unit(rng));
    Eigen::VectorXd fd(18), fs(18);
    Eigen::MatrixXd jq(18, 18), jv(18, 18);
    Eigen::Ref<Eigen::MatrixXd> rq(jq), rv(jv);
    REQUIRE(e.evaluate(s, q, v, nullptr, fd, &rq, &rv, nullptr) == Status::ok);
    std::vector<Triplet> tq, tv;
    REQUIRE(e.evaluate_sparse(s, q, v, nullptr, fs, &tq, &tv, nullptr) == Status::ok);
    CHECK((fd.array() == fs.array()).all());
    CHECK(static_cast<Index>(tq.size()) <= e.max_jacobian_entries());
    SparseMatrix sq(18, 18), sv(18, 18);
    sq.setFromTriplets(tq.begin(), tq.end());
    sv.setFromTriplets(tv.begin(), tv.end());
    CHECK((Eigen::MatrixXd(sq) - jq).cwiseAbs().maxCoeff() <= 1e-12 * jq.cwiseAbs().maxCoeff());
    CHECK((Eigen::MatrixXd(sv) - jv).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + jv.cwiseAbs().maxCoeff()));
  }
}
