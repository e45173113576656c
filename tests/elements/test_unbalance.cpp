// The unbalance load: minus the rotating mass times its acceleration; from a table.
#include "rub/elements/unbalance.hpp"

#include <doctest/doctest.h>

#include <cmath>

#include "element_test_support.hpp"
#include "gradient_check.hpp"
#include "map_params.hpp"
#include "rub/elements/factory.hpp"
#include "rub/elements/schedule.hpp"

using namespace rub;
using namespace rub::testing;

TEST_CASE("unbalance: the force is minus the rotating mass times its acceleration") {
  const double m = 0.01, e = 0.05, phase = 0.7;
  auto u = make_unbalance({.dof_x = 0, .dof_y = 1, .me = m * e, .phase = phase});
  CHECK(u->traits().state_independent);
  // A ramp with a large angular acceleration, so the W-dot term matters.
  auto schedule = ramp_speed(50.0, 450.0, 2.0);
  auto position = [&](double t) {
    const double a = schedule->at(t).theta + phase;
    return Eigen::Vector2d(e * std::cos(a), e * std::sin(a));
  };
  Eigen::VectorXd q = Eigen::Vector2d::Zero(), v = Eigen::Vector2d::Zero();
  for (double t : {0.1, 0.77, 1.5}) {
    // Truncation (W h)^2 / 12 ~ 1e-7, round-off ~ 1e-7 at this step.
    const double h = 3e-6;
    const Eigen::Vector2d acc = (position(t + h) - 2 * position(t) + position(t - h)) / (h * h);
    Step s;
    s.to = schedule->at(t);
    s.from = s.to;
    const Eigen::VectorXd f = force_of(*u, s, q, v);
    CAPTURE(t);
    CHECK(f[0] == doctest::Approx(-m * acc[0]).epsilon(1e-6));
    CHECK(f[1] == doctest::Approx(-m * acc[1]).epsilon(1e-6));
    // The W-dot part is 200 / W^2 of the W^2 part here; a sign error would show.
    CHECK(std::abs(s.to.omega_dot) > 0.0);
  }
  const auto r = check_gradients(*u, step_at(0.0, 1.0, 100.0, 5.0), q, v);
  CHECK(r.ok(0.0));
}

TEST_CASE("unbalance from a table: the force at speed, bad me named") {
  Eigen::MatrixXd mm = Eigen::MatrixXd::Identity(2, 2);
  const LinearModel model = model_of({"disk.x", "disk.y"}, mm, mm);
  MapParams p("[element 1]");
  p.set("type", "unbalance").set("node", "disk").set("me", 5e-4);
  auto u = make_element(p, model);
  Eigen::VectorXd q = Eigen::Vector2d::Zero();
  const Eigen::VectorXd f = force_of(*u, step_at(0.0, 0.0, 100.0), q, q);
  CHECK(f[0] == doctest::Approx(5e-4 * 1e4));
  CHECK(f[1] == doctest::Approx(0.0));
  MapParams neg("[element 1]");
  neg.set("type", "unbalance").set("node", "disk").set("me", -1.0);
  CHECK_THROWS_WITH_AS(make_element(neg, model), doctest::Contains("[element 1] me = -1: must be >= 0"),
                       InputError);
}
