// The structured HB Jacobian (jacobian.hpp) on a rotor with a flexible casing
// ring and an annular snub over a casing ramp, so that contact touches only some
// of the ring's DOFs over the period (active set a < m):
//  - the Jacobian built from the active pairs agrees with central differences of
//    the residual, with the element's sparse triplets and with its dense outputs;
//  - products with J and J^T and the plain and bordered Woodbury solves agree
//    with the dense matrix and a dense LU;
//  - the dogleg Newton corrector and Ceres find the same root.

#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "hb_models.hpp"
#include "rub/elements/annular_snub.hpp"
#include "rub/elements/loads.hpp"
#include "rub/harmonic/corrector.hpp"
#include "rub/harmonic/jacobian.hpp"
#include "rub/harmonic/solution.hpp"
#include "rub/harmonic/system.hpp"

using namespace rub;

namespace {

constexpr int kRing = 8;

// Rotor (x, y) = DOFs 0, 1 on 1e6 N/m; ring nodes 1..8 (x, y) on 4e6 N/m to
// ground, neighbours coupled by 1e6 N/m; masses 5 kg (rotor) and 0.5 kg.
LinearModel rotor_ring() {
  const int n = 2 + 2 * kRing;
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n), k = Eigen::MatrixXd::Zero(n, n);
  m(0, 0) = m(1, 1) = 5.0;
  k(0, 0) = k(1, 1) = 1e6;
  for (int i = 0; i < kRing; ++i)
    for (int c = 0; c < 2; ++c) {
      const int a = 2 + 2 * i + c, b = 2 + 2 * ((i + 1) % kRing) + c;
      m(a, a) = 0.5;
      k(a, a) += 4e6 + 1e6;
      k(b, b) += 1e6;
      k(a, b) -= 1e6;
      k(b, a) -= 1e6;
    }
  return test::dense_model(m, k);
}

std::unique_ptr<Element> snub() {
  AnnularSnubParams p;
  p.blades = 3;
  p.stiffness = 2e6;
  p.clearance = 4e-4;
  p.friction = 0.2;
  p.radius = 0.3;
  p.slip_velocity = 0.5;
  CasingProfileParams ramp;
  ramp.kind = ProfileKind::ramp;
  ramp.angle = 0.2;
  ramp.width = 0.4;
  ramp.height = 6e-4;
  ramp.fall = 0.1;
  p.profiles.push_back(ramp);
  for (int i = 0; i < kRing; ++i) {
    p.ring_x.push_back(2 + 2 * i);
    p.ring_y.push_back(3 + 2 * i);
    p.ring_angles.push_back(2.0 * std::numbers::pi * i / kRing);
  }
  return make_annular_snub(p);
}

struct Fixture {
  LinearModel model = rotor_ring();
  std::unique_ptr<Element> contact = snub();
  std::unique_ptr<Element> damping = make_dashpot({0, kGround, 50.0, ""});
  std::unique_ptr<Element> damping_y = make_dashpot({1, kGround, 50.0, ""});
  std::unique_ptr<Element> unbalance = make_unbalance({0, 1, 2e-4, 0.0, ""});
  std::vector<const Element*> elements() const {
    return {contact.get(), damping.get(), damping_y.get(), unbalance.get()};
  }
};

HarmonicOptions options(int h, bool sparse = true) {
  HarmonicOptions o;
  o.harmonics = h;
  o.sparse_jacobians = sparse;
  o.stability = StabilityMethod::none;
  return o;
}

double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const double scale = std::max(a.norm(), b.norm());
  return scale == 0.0 ? 0.0 : (a - b).norm() / scale;
}

}  // namespace

TEST_CASE("structured AFT Jacobian on a ring: active set, central differences, sparse = dense") {
  const Fixture f;
  const double omega = 300.0;
  HarmonicSystem sys(f.model, f.elements(), options(5));
  HarmonicSystem dense(f.model, f.elements(), options(5, false));
  REQUIRE(sys.nonlinear_size() == 2 + 2 * kRing);
  const Index dim = sys.unknowns();
  // The linear response plus a rotor offset towards the ramp: contact near angle 0.2.
  Eigen::VectorXd x = sys.linear_start(omega);
  x[0] += 1e-4;
  Eigen::VectorXd r(dim), rd(dim), dw(dim), dwd(dim);
  Eigen::MatrixXd j(dim, dim), jd(dim, dim);
  Eigen::Ref<Eigen::MatrixXd> jr(j), jdr(jd);
  Eigen::Ref<Eigen::VectorXd> dwr(dw), dwdr(dwd);
  HbJacobian structured;
  REQUIRE(sys.evaluate_structured(x, omega, r, &structured, &dwr));
  // Contact reaches the rotor and some ring nodes, not all of them.
  CHECK(structured.active().size() > 2);
  CHECK(structured.active().size() < static_cast<size_t>(sys.nonlinear_size()));
  CHECK(structured.active()[0] == 0);
  REQUIRE(sys.evaluate(x, omega, r, &jr, &dwr));
  REQUIRE(dense.evaluate(x, omega, rd, &jdr, &dwdr));
  CHECK(relative(r, rd) < 1e-14);
  CHECK(relative(j, jd) < 1e-13);
  CHECK(relative(dw, dwd) < 1e-13);

  Eigen::VectorXd rp(dim), rm(dim);
  double worst = 0.0;
  for (Index c = 0; c < dim; ++c) {
    const double step = 1e-10;
    Eigen::VectorXd xp = x, xm = x;
    xp[c] += step;
    xm[c] -= step;
    REQUIRE(sys.evaluate(xp, omega, rp, nullptr, nullptr));
    REQUIRE(sys.evaluate(xm, omega, rm, nullptr, nullptr));
    const Eigen::VectorXd fd = (rp - rm) / (2 * step);
    const double scale = std::max(j.col(c).norm(), fd.norm());
    if (scale > 0.0) worst = std::max(worst, (j.col(c) - fd).norm() / scale);
  }
  // A sample within a step of a contact kink costs O(step) accuracy.
  CHECK(worst < 1e-5);
}

TEST_CASE("HbJacobian: products and plain and bordered solves equal the dense ones") {
  const Fixture f;
  const double omega = 300.0;
  HarmonicSystem sys(f.model, f.elements(), options(4));
  const Index dim = sys.unknowns();
  Eigen::VectorXd x = sys.linear_start(omega);
  x[0] += 1e-4;
  Eigen::VectorXd r(dim);
  HbJacobian jac;
  REQUIRE(sys.evaluate_structured(x, omega, r, &jac, nullptr));
  REQUIRE(jac.active().size() < static_cast<size_t>(sys.nonlinear_size()));
  Eigen::MatrixXd j(dim, dim);
  jac.to_dense(j);
  const Eigen::VectorXd v = Eigen::VectorXd::Random(dim), b = 1e3 * Eigen::VectorXd::Random(dim);
  Eigen::VectorXd y(dim);
  jac.apply(v, y);
  CHECK(relative(y, j * v) < 1e-14);
  jac.apply_transpose(v, y);
  CHECK(relative(y, j.transpose() * v) < 1e-14);

  REQUIRE(jac.factorize());
  Eigen::VectorXd sol(dim);
  jac.solve(b, sol);
  CHECK(relative(j * sol, b) < 1e-10);
  CHECK(relative(sol, Eigen::PartialPivLU<Eigen::MatrixXd>(j).solve(b)) < 1e-9);

  // Bordered [[J, d], [c^T, e]].
  const Eigen::VectorXd d = 1e5 * Eigen::VectorXd::Random(dim), c = Eigen::VectorXd::Random(dim);
  const double e = 0.7, beta = 2.5;
  REQUIRE(jac.factorize(&d, &c, e));
  double w = 0.0;
  jac.solve(b, sol, beta, &w);
  Eigen::MatrixXd big(dim + 1, dim + 1);
  big << j, d, c.transpose(), e;
  Eigen::VectorXd rhs(dim + 1), ref(dim + 1), got(dim + 1);
  rhs << b, beta;
  ref = Eigen::PartialPivLU<Eigen::MatrixXd>(big).solve(rhs);
  got << sol, w;
  CHECK(relative(got, ref) < 1e-9);
  CHECK(relative(big * got, rhs) < 1e-10);
}

TEST_CASE("the dogleg Newton corrector and Ceres find the same root on a ring") {
  const Fixture f;
  const double omega = 300.0;
  Eigen::VectorXd found[2];
  int iterations[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    HarmonicOptions o = options(7);
    o.corrector = i == 0 ? CorrectorMethod::newton : CorrectorMethod::ceres;
    HarmonicSystem sys(f.model, f.elements(), o);
    Eigen::VectorXd x = sys.linear_start(omega);
    const CorrectorResult c = correct_point(sys, omega, &x, o);
    REQUIRE_MESSAGE(c.converged, c.message);
    found[i] = x;
    iterations[i] = c.iterations;
    // In contact: the root differs from the linear response.
    CHECK((x - sys.linear_start(omega)).norm() > 1e-3 * x.norm());
  }
  CHECK(relative(found[0], found[1]) < 1e-7);
  CHECK(iterations[0] <= iterations[1]);
}
