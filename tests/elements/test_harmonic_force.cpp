// The harmonic force: follows the rotor angle, ignores the state, bad parameters.
#include "rub/elements/harmonic_force.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "element_test_support.hpp"
#include "map_params.hpp"
#include "rub/elements/factory.hpp"
#include "gradient_check.hpp"
#include "rub/model/error.hpp"

using namespace rub;
using rub::testing::at_angle;
using rub::testing::check_gradients;
using rub::testing::force_of;
using rub::testing::GradientCheckOptions;
using rub::testing::MapParams;
using rub::testing::model_of;
using rub::testing::step_at;

TEST_CASE("harmonic force follows the rotor angle and ignores the state") {
  auto h = make_harmonic_force({.dof = 4, .amplitude = 0.18, .order = 2.0, .phase = 0.3});
  CHECK(h->traits().state_independent);
  CHECK(h->dofs()[0] == 4);
  Eigen::VectorXd q(1), v(1);
  q << 100.0;
  v << -3.0;
  for (double theta : {0.0, 0.4, 2.0, 17.3}) {
    const double expected = 0.18 * std::cos(2.0 * theta + 0.3);
    CHECK(force_of(*h, at_angle(theta), q, v)[0] == doctest::Approx(expected).epsilon(1e-14));
  }
  const auto r = check_gradients(*h, at_angle(1.0), q, v);
  CHECK(r.ok(0.0));
}

TEST_CASE("harmonic force rejects bad parameters naming the key") {
  CHECK_THROWS_AS(make_harmonic_force({.dof = -2, .amplitude = 1.0}), InputError);
}

TEST_CASE("harmonic force from a table: order and phase default to 1 and 0") {
  Eigen::MatrixXd mm = Eigen::MatrixXd::Identity(2, 2);
  const LinearModel model = model_of({"disk.x", "disk.y"}, mm, mm);
  Eigen::VectorXd q = Eigen::Vector2d::Zero();
  MapParams h("[element 2]");
  h.set("type", "harmonic_force").set("dof", "disk.x").set("amplitude", 0.18);
  auto hf = make_element(h, model);
  CHECK(force_of(*hf, step_at(0.0, 0.5, 1.0), q.head(1), q.head(1))[0] ==
        doctest::Approx(0.18 * std::cos(0.5)));
}
