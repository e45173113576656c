// The gap spring: open, closed, reaction, Jacobians on both sides, bad parameters.
#include "rub/elements/gap_spring.hpp"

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

TEST_CASE("gap spring: open, closed, reaction and Jacobians on both sides of the gap") {
  const double gap = 1.0, k = 4.0;
  auto grounded = make_gap_spring({.dof_a = 0, .gap = gap, .stiffness = k});
  auto pair = make_gap_spring({.dof_a = 0, .dof_b = 1, .gap = gap, .stiffness = k});
  CHECK_FALSE(grounded->traits().smooth);

  Eigen::VectorXd q(1), v(1);
  v << 3.0;
  q << 0.999;
  CHECK(force_of(*grounded, at_angle(0.0), q, v)[0] == 0.0);
  q << -5.0;
  CHECK(force_of(*grounded, at_angle(0.0), q, v)[0] == 0.0);
  q << 1.25;
  CHECK(force_of(*grounded, at_angle(0.0), q, v)[0] == doctest::Approx(-k * 0.25).epsilon(1e-14));

  // Probe: force and contact flag.
  REQUIRE(grounded->probe_names() == std::vector<std::string>{"force", "contact"});
  Eigen::VectorXd p(2);
  grounded->probe(at_angle(0.0), q, v, nullptr, p);
  CHECK(p[0] == doctest::Approx(-1.0));
  CHECK(p[1] == 1.0);

  Eigen::VectorXd q2(2), v2(2);
  q2 << 2.0, 0.5;  // u = 1.5
  v2 << 0.0, 0.0;
  const Eigen::VectorXd f = force_of(*pair, at_angle(0.0), q2, v2);
  CHECK(f[0] == doctest::Approx(-2.0));
  CHECK(f[0] + f[1] == 0.0);
  q2 << 2.0, 1.5;  // u = 0.5: open
  CHECK(force_of(*pair, at_angle(0.0), q2, v2).cwiseAbs().maxCoeff() == 0.0);

  // Jacobians just inside and just outside contact (|u - gap| >> FD step, 6e-6).
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> offset(1e-4, 1e-2);
  std::uniform_real_distribution<double> any(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double side = trial % 2 ? 1.0 : -1.0;
    const double b = any(rng);
    Eigen::VectorXd qs(2), vs(2);
    qs << b + gap + side * offset(rng), b;
    vs << any(rng), any(rng);
    GradientCheckOptions opt;
    opt.q_scale = 1e-3;
    const auto r = check_gradients(*pair, at_angle(0.0), qs, vs, nullptr, opt);
    INFO(r.message);
    CHECK(r.ok(1e-6));
    CHECK(r.dfdq(0, 0) == (side > 0 ? -k : 0.0));
  }
}

TEST_CASE("gap spring rejects bad parameters naming the key") {
  CHECK_THROWS_AS(make_gap_spring({.dof_a = 0, .gap = 0.0, .stiffness = 0.0}), InputError);
  CHECK_THROWS_WITH_AS(make_gap_spring({.dof_a = 0, .gap = 1.0, .stiffness = -1.0, .where = "[element 2]"}),
                       doctest::Contains("[element 2] stiffness = -1: must be > 0"), InputError);
}
