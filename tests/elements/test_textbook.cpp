// The textbook elements: cubic spring, gap spring, dashpot, harmonic force.
#include "rub/elements/textbook.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "gradient_check.hpp"
#include "rub/model/error.hpp"

using namespace rub;
using rub::testing::check_gradients;
using rub::testing::GradientCheckOptions;

namespace {

Step at_angle(double theta) {
  Step s;
  s.from = {0.0, 0.0, 10.0, 0.0};
  s.to = {0.1, theta, 10.0, 0.0};
  return s;
}

Eigen::VectorXd eval_force(const Element& e, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                           const Step& step = at_angle(0.0)) {
  Eigen::VectorXd f(q.size());
  REQUIRE(e.evaluate(step, q, v, nullptr, f, nullptr, nullptr, nullptr) == Status::ok);
  return f;
}

}  // namespace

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
  CHECK(eval_force(*grounded, q1, v1)[0] == doctest::Approx(-2.5e3 * 0.008).epsilon(1e-14));

  Eigen::VectorXd q2(2), v2(2);
  q2 << 0.3, -0.1;  // u = 0.4
  v2 << 0.0, 0.0;
  const Eigen::VectorXd f = eval_force(*pair, q2, v2);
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

TEST_CASE("gap spring: open, closed, reaction and Jacobians on both sides of the gap") {
  const double gap = 1.0, k = 4.0;
  auto grounded = make_gap_spring({.dof_a = 0, .gap = gap, .stiffness = k});
  auto pair = make_gap_spring({.dof_a = 0, .dof_b = 1, .gap = gap, .stiffness = k});
  CHECK_FALSE(grounded->traits().smooth);

  Eigen::VectorXd q(1), v(1);
  v << 3.0;
  q << 0.999;
  CHECK(eval_force(*grounded, q, v)[0] == 0.0);
  q << -5.0;
  CHECK(eval_force(*grounded, q, v)[0] == 0.0);
  q << 1.25;
  CHECK(eval_force(*grounded, q, v)[0] == doctest::Approx(-k * 0.25).epsilon(1e-14));

  // Probe: force and contact flag.
  REQUIRE(grounded->probe_names() == std::vector<std::string>{"force", "contact"});
  Eigen::VectorXd p(2);
  grounded->probe(at_angle(0.0), q, v, nullptr, p);
  CHECK(p[0] == doctest::Approx(-1.0));
  CHECK(p[1] == 1.0);

  Eigen::VectorXd q2(2), v2(2);
  q2 << 2.0, 0.5;  // u = 1.5
  v2 << 0.0, 0.0;
  const Eigen::VectorXd f = eval_force(*pair, q2, v2);
  CHECK(f[0] == doctest::Approx(-2.0));
  CHECK(f[0] + f[1] == 0.0);
  q2 << 2.0, 1.5;  // u = 0.5: open
  CHECK(eval_force(*pair, q2, v2).cwiseAbs().maxCoeff() == 0.0);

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

TEST_CASE("dashpot: linear, velocity only, and its matrices match evaluate()") {
  const double c = 0.05;
  auto d = make_dashpot({.dof_a = 2, .dof_b = 0, .c = c});
  const Traits t = d->traits();
  CHECK(t.linear);
  CHECK(t.uses_velocity);
  Eigen::VectorXd q(2), v(2);
  q << 1.0, -3.0;
  v << 0.7, -0.2;
  const Eigen::VectorXd f = eval_force(*d, q, v);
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

TEST_CASE("harmonic force follows the rotor angle and ignores the state") {
  auto h = make_harmonic_force({.dof = 4, .amplitude = 0.18, .order = 2.0, .phase = 0.3});
  CHECK(h->traits().state_independent);
  CHECK(h->dofs()[0] == 4);
  Eigen::VectorXd q(1), v(1);
  q << 100.0;
  v << -3.0;
  for (double theta : {0.0, 0.4, 2.0, 17.3}) {
    const double expected = 0.18 * std::cos(2.0 * theta + 0.3);
    CHECK(eval_force(*h, q, v, at_angle(theta))[0] == doctest::Approx(expected).epsilon(1e-14));
  }
  const auto r = check_gradients(*h, at_angle(1.0), q, v);
  CHECK(r.ok(0.0));
}

TEST_CASE("textbook elements reject bad parameters naming the key") {
  CHECK_THROWS_AS(make_gap_spring({.dof_a = 0, .gap = 0.0, .stiffness = 0.0}), InputError);
  CHECK_THROWS_WITH_AS(make_gap_spring({.dof_a = 0, .gap = 1.0, .stiffness = -1.0, .where = "[element 2]"}),
                       doctest::Contains("[element 2] stiffness = -1: must be > 0"), InputError);
  CHECK_THROWS_AS(make_dashpot({.dof_a = 0, .c = -1.0}), InputError);
  CHECK_THROWS_AS(make_cubic_spring({.dof_a = 0, .k3 = std::nan("")}), InputError);
  CHECK_THROWS_AS(make_cubic_spring({.dof_a = 1, .dof_b = 1, .k3 = 1.0}), InputError);
  CHECK_THROWS_AS(make_harmonic_force({.dof = -2, .amplitude = 1.0}), InputError);
  CHECK(make_dashpot({.dof_a = 0, .c = 1.0, .where = "[element 4]"})->describe() ==
        "element 4 (dashpot)");
}

namespace {
// A spring whose analytic Jacobian is wrong by a factor of two: the checker must see it.
class WrongSpring final : public Element {
 public:
  std::span<const Index> dofs() const override { return {&dof_, 1}; }
  Traits traits() const override { return {}; }
  Status evaluate(const Step&, ConstVec q, ConstVec, const History*, Vec force, Mat* dfdq,
                  Mat* dfdv, History*) const override {
    force[0] = -3.0 * q[0];
    if (dfdq) (*dfdq)(0, 0) = -6.0;
    if (dfdv) (*dfdv)(0, 0) = 0.0;
    return Status::ok;
  }

 private:
  Index dof_ = 0;
};
// One that forgets to write dfdv.
class ForgetfulSpring final : public Element {
 public:
  std::span<const Index> dofs() const override { return {&dof_, 1}; }
  Traits traits() const override { return {}; }
  Status evaluate(const Step&, ConstVec q, ConstVec, const History*, Vec force, Mat* dfdq, Mat*,
                  History*) const override {
    force[0] = -3.0 * q[0];
    if (dfdq) (*dfdq)(0, 0) = -3.0;
    return Status::ok;
  }

 private:
  Index dof_ = 0;
};
}  // namespace

TEST_CASE("the gradient checker catches a wrong Jacobian and an unwritten output") {
  Eigen::VectorXd q(1), v(1);
  q << 0.3;
  v << 0.0;
  const auto wrong = check_gradients(WrongSpring(), at_angle(0.0), q, v);
  CHECK(wrong.dfdq_error > 0.4);
  CHECK_FALSE(wrong.ok(1e-6));
  const auto forgetful = check_gradients(ForgetfulSpring(), at_angle(0.0), q, v);
  CHECK_FALSE(forgetful.outputs_written);
  CHECK_FALSE(forgetful.ok(1e-6));
}
