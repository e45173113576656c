// Gyroscopic moments: sign (forward whirl stiffens), Jacobians, matrices.
#include "rub/elements/gyroscopic.hpp"

#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "element_test_support.hpp"
#include "gradient_check.hpp"
#include "map_params.hpp"
#include "rub/elements/factory.hpp"

using namespace rub;
using namespace rub::testing;

namespace {

struct Whirl {
  double forward = 0.0, backward = 0.0;  // rad/s
};

// Free disk on a tilt spring: Id rx'' + kr rx = f_rx, Id ry'' + kr ry = f_ry, with
// the gyroscopic C(Omega) from linear_matrices. The forward mode has
// (rx, ry) ~ (cos wt, sin wt): eigenvector ratio ry / rx = -i for s = +i w.
Whirl whirl(const Element& g, double omega, double id, double kr) {
  std::vector<Triplet> t;
  REQUIRE(g.linear_matrices(omega, &t, nullptr));
  Eigen::Matrix2d c = Eigen::Matrix2d::Zero();
  for (const auto& x : t) c(x.row(), x.col()) += x.value();
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  a.topRightCorner<2, 2>().setIdentity();
  a.bottomLeftCorner<2, 2>() = -(kr / id) * Eigen::Matrix2d::Identity();
  a.bottomRightCorner<2, 2>() = -c / id;
  Eigen::EigenSolver<Eigen::Matrix4d> eig(a);
  const Eigen::Matrix4cd vectors = eig.eigenvectors();  // returned by value
  Whirl w;
  for (int i = 0; i < 4; ++i) {
    const auto s = eig.eigenvalues()[i];
    if (s.imag() <= 0) continue;
    const Eigen::Vector4cd phi = vectors.col(i);
    const auto ratio = phi[1] / phi[0];
    if (std::abs(ratio - std::complex<double>(0, -1)) < 1e-6) w.forward = s.imag();
    else if (std::abs(ratio - std::complex<double>(0, 1)) < 1e-6) w.backward = s.imag();
  }
  return w;
}

}  // namespace

TEST_CASE("gyroscopic: the forward whirl frequency rises with speed, the backward falls") {
  const double ip = 0.2, id = 0.1, kr = 1e4;
  auto g = make_gyroscopic({.dof_rx = 0, .dof_ry = 1, .polar_inertia = ip});
  CHECK(g->traits().linear);
  double previous = std::sqrt(kr / id);
  for (double omega : {100.0, 300.0, 1000.0}) {
    const Whirl w = whirl(*g, omega, id, kr);
    const double root = std::sqrt(ip * ip * omega * omega + 4 * id * kr);
    CAPTURE(omega);
    CHECK(w.forward == doctest::Approx((ip * omega + root) / (2 * id)).epsilon(1e-10));
    CHECK(w.backward == doctest::Approx((-ip * omega + root) / (2 * id)).epsilon(1e-10));
    CHECK(w.forward > previous);
    CHECK(w.backward < std::sqrt(kr / id));
    previous = w.forward;
  }
}

TEST_CASE("gyroscopic: f = -Omega G v, Jacobians, and the matrices agree with evaluate") {
  auto g = make_gyroscopic({.dof_rx = 4, .dof_ry = 5, .polar_inertia = 0.3});
  const Step s = step_at(0.0, 1.0, 250.0);
  Eigen::VectorXd q = Eigen::Vector2d(1e-3, 2e-3), v = Eigen::Vector2d(0.4, -0.9);
  const Eigen::VectorXd f = force_of(*g, s, q, v);
  CHECK(f[0] == doctest::Approx(-0.3 * 250.0 * -0.9));
  CHECK(f[1] == doctest::Approx(0.3 * 250.0 * 0.4));
  // No power: gyroscopic forces do no work.
  CHECK(std::abs(f.dot(v)) < 1e-12);
  std::vector<Triplet> t;
  REQUIRE(g->linear_matrices(250.0, &t, nullptr));
  Eigen::VectorXd fm = Eigen::VectorXd::Zero(2);
  for (const auto& x : t) fm[x.row() - 4] -= x.value() * v[x.col() - 4];
  CHECK((fm - f).norm() < 1e-12 * f.norm());
  const auto r = check_gradients(*g, s, q, v);
  INFO(r.message);
  CHECK(r.ok(1e-8));
}

TEST_CASE("gyroscopic from a table: node with rx, ry") {
  Eigen::MatrixXd m = Eigen::MatrixXd::Identity(4, 4), k = 1e3 * Eigen::MatrixXd::Identity(4, 4);
  const LinearModel model = model_of({"disk.x", "disk.y", "disk.rx", "disk.ry"}, m, k);
  MapParams p("[element 2]");
  p.set("type", "gyroscopic").set("node", "disk").set("polar_inertia", 0.05);
  auto g = make_element(p, model);
  REQUIRE(g->dofs().size() == 2);
  CHECK(g->dofs()[0] == 2);
  CHECK(g->dofs()[1] == 3);
  MapParams missing("[element 2]");
  missing.set("type", "gyroscopic").set("node", "shaft").set("ip", 0.05);
  CHECK_THROWS_WITH_AS(make_element(missing, model),
                       doctest::Contains("[element 2] node = \"shaft\": node 'shaft' is not in"),
                       InputError);
  const LinearModel flat = model_of({"disk.x", "disk.y"}, Eigen::MatrixXd::Identity(2, 2),
                                    Eigen::MatrixXd::Identity(2, 2));
  p.set("polar_inertia", 0.05);
  CHECK_THROWS_WITH_AS(make_element(p, flat), doctest::Contains("has no rx DOF"), InputError);
}

TEST_CASE("gyroscopic under acceleration: the moment is minus the rate of the spin momentum") {
  // The disk's spin angular momentum in the plane is Hs = Ip Omega (ry, -rx); the
  // element's moment must be -dHs/dt = -Ip (Omega' ry + Omega ry', -Omega' rx - Omega rx')
  // along any motion: a central difference of Hs along a prescribed path
  // rx = 1e-3 sin(3 t), ry = 2e-3 cos(5 t) during a spin-up Omega = 100 + 400 t.
  const double ip = 0.3;
  auto g = make_gyroscopic({.dof_rx = 0, .dof_ry = 1, .polar_inertia = ip});
  auto path = [](double t) { return Eigen::Vector2d(1e-3 * std::sin(3 * t), 2e-3 * std::cos(5 * t)); };
  auto rate = [](double t) { return Eigen::Vector2d(3e-3 * std::cos(3 * t), -1e-2 * std::sin(5 * t)); };
  auto omega = [](double t) { return 100.0 + 400.0 * t; };
  auto spin_momentum = [&](double t) {
    const Eigen::Vector2d r = path(t);
    return Eigen::Vector2d(ip * omega(t) * r[1], -ip * omega(t) * r[0]);
  };
  for (double t : {0.05, 0.2, 0.7}) {
    CAPTURE(t);
    const Step s = step_at(t, 0.0, omega(t), 400.0);
    const Eigen::VectorXd f = force_of(*g, s, path(t), rate(t));
    const double h = 1e-5;
    const Eigen::Vector2d expected = -(spin_momentum(t + h) - spin_momentum(t - h)) / (2 * h);
    CHECK((f - expected).norm() < 1e-7 * expected.norm());
    // Without the Omega' terms the moment is off by Ip Omega' |r|: far outside the tolerance.
    const Eigen::Vector2d steady(-ip * omega(t) * rate(t)[1], ip * omega(t) * rate(t)[0]);
    CHECK((steady - expected).norm() > 1e-3 * expected.norm());
  }
  // Exact Jacobians with Omega' != 0 (dfdq = -Omega' G).
  const Step s = step_at(0.1, 0.3, 140.0, 400.0);
  const auto r = check_gradients(*g, s, Eigen::Vector2d(1e-3, -2e-3), Eigen::Vector2d(0.5, 0.2));
  INFO(r.message);
  CHECK(r.ok(1e-8));
}
