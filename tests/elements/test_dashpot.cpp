// The dashpot: linear, velocity only, its matrices, bad parameters.
#include "rub/elements/dashpot.hpp"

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

TEST_CASE("dashpot: linear, velocity only, and its matrices match evaluate()") {
  const double c = 0.05;
  auto d = make_dashpot({.dof_a = 2, .dof_b = 0, .c = c});
  const Traits t = d->traits();
  CHECK(t.linear);
  CHECK(t.uses_velocity);
  Eigen::VectorXd q(2), v(2);
  q << 1.0, -3.0;
  v << 0.7, -0.2;
  const Eigen::VectorXd f = force_of(*d, at_angle(0.0), q, v);
  CHECK(f[0] == doctest::Approx(-c * 0.9).epsilon(1e-14));
  CHECK(f[0] + f[1] == 0.0);

  std::vector<Triplet> damping, stiffness;
  REQUIRE(d->linear_matrices(0.0, &damping, &stiffness));
  CHECK(stiffness.empty());
  // f = -C v over the global rows 0 and 2.
  Eigen::MatrixXd cg = Eigen::MatrixXd::Zero(3, 3);
  for (const auto& tr : damping) cg(tr.row(), tr.col()) += tr.value();
  Eigen::VectorXd vg = Eigen::VectorXd::Zero(3);
  vg[2] = v[0];
  vg[0] = v[1];
  const Eigen::VectorXd fg = -cg * vg;
  CHECK(fg[2] == doctest::Approx(f[0]).epsilon(1e-14));
  CHECK(fg[0] == doctest::Approx(f[1]).epsilon(1e-14));
  CHECK(d->linear_matrices(0.0, nullptr, nullptr));

  const auto r = check_gradients(*d, at_angle(0.0), q, v);
  INFO(r.message);
  CHECK(r.ok(1e-8));
  CHECK(r.dfdv(0, 0) == -c);
  CHECK(r.dfdq.cwiseAbs().maxCoeff() == 0.0);

  auto g = make_dashpot({.dof_a = 1, .c = 2.0});
  damping.clear();
  REQUIRE(g->linear_matrices(0.0, &damping, nullptr));
  REQUIRE(damping.size() == 1);
  CHECK(damping[0].row() == 1);
  CHECK(damping[0].value() == 2.0);
}

TEST_CASE("dashpot rejects bad parameters naming the key") {
  CHECK_THROWS_AS(make_dashpot({.dof_a = 0, .c = -1.0}), InputError);
  CHECK(make_dashpot({.dof_a = 0, .c = 1.0, .where = "[element 4]"})->describe() ==
        "element 4 (dashpot)");
}
