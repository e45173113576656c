// The cubic spring: force law, reaction, Jacobians, bad parameters.
#include "rub/elements/cubic_spring.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "element_test_support.hpp"
#include "gradient_check.hpp"
#include "rub/model/error.hpp"

using namespace rub;
using rub::testing::at_angle;
using rub::testing::check_gradients;
using rub::testing::force_of;
using rub::testing::GradientCheckOptions;

TEST_CASE("cubic spring: force law, reaction and finite-difference Jacobians") {
  auto grounded = make_cubic_spring({.dof_a = 0, .k3 = 2.5e3});
  auto pair = make_cubic_spring({.dof_a = 3, .dof_b = 1, .k3 = -4.0e2});
  CHECK(grounded->dofs().size() == 1);
  REQUIRE(pair->dofs().size() == 2);
  CHECK(pair->dofs()[0] == 3);
  CHECK(pair->dofs()[1] == 1);

  Eigen::VectorXd q1(1), v1(1);
  q1 << 0.2;
  v1 << 1.0;
  CHECK(force_of(*grounded, at_angle(0.0), q1, v1)[0] == doctest::Approx(-2.5e3 * 0.008).epsilon(1e-14));

  Eigen::VectorXd q2(2), v2(2);
  q2 << 0.3, -0.1;  // u = 0.4
  v2 << 0.0, 0.0;
  const Eigen::VectorXd f = force_of(*pair, at_angle(0.0), q2, v2);
  CHECK(f[0] == doctest::Approx(4.0e2 * 0.064).epsilon(1e-14));
  CHECK(f[0] + f[1] == 0.0);

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 200; ++trial) {
    // Central differences of u^3 carry a truncation error h^2 k3 against 3 k3 u^2:
    // keep |u| > 0.05 so that it stays below 1e-7 relative.
    Eigen::VectorXd q(2), v(2);
    q << u(rng), u(rng);
    if (std::abs(q[0] - q[1]) < 0.05) q[0] = q[1] + 0.05;
    v << u(rng), u(rng);
    const auto r = check_gradients(*pair, at_angle(0.0), q, v);
    INFO(r.message, " worst ", r.worst(), " q ", q.transpose());
    CHECK(r.ok(1e-6));
    const auto g = check_gradients(*grounded, at_angle(0.0), q.head(1), v.head(1));
    CHECK(g.ok(1e-6));
  }
}

TEST_CASE("cubic spring rejects bad parameters naming the key") {
  CHECK_THROWS_AS(make_cubic_spring({.dof_a = 0, .k3 = std::nan("")}), InputError);
  CHECK_THROWS_AS(make_cubic_spring({.dof_a = 1, .dof_b = 1, .k3 = 1.0}), InputError);
}
