// The shared contact kernel: penalty normal law and regularised Coulomb friction.
#include "rub/elements/contact_kernel.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "rub/model/error.hpp"

using namespace rub;

TEST_CASE("penalty law: P = k max(E, 0), F_T = mu P, derivatives on each side") {
  const PenaltyLoad open = penalty_load(2e6, 0.2, -1e-6);
  CHECK_FALSE(open.contact);
  CHECK(open.load == 0.0);
  CHECK(open.dload == 0.0);
  CHECK_FALSE(penalty_load(2e6, 0.2, 0.0).contact);  // touching is not contact
  const PenaltyLoad in = penalty_load(2e6, 0.2, 3e-5);
  CHECK(in.contact);
  CHECK(in.load == doctest::Approx(60.0));
  CHECK(in.friction == doctest::Approx(12.0));
  CHECK(in.dload == 2e6);
  CHECK(in.dfriction == doctest::Approx(4e5));

  // The same through the TipNormalLaw interface.
  PenaltyLaw law(2e6, 0.2);
  TipKinematics k;
  k.incursion = 3e-5;
  TipLoad out;
  out.cut = 99.0;  // written whole
  CHECK(law.evaluate(Step{}, k, nullptr, nullptr, &out) == Status::ok);
  CHECK(out.load == in.load);
  CHECK(out.friction == in.friction);
  CHECK(out.dload_dE == in.dload);
  CHECK(out.cut == 0.0);
  CHECK(out.dload_dphi == 0.0);
  CHECK(law.initial_history(12, 3) == nullptr);
  CHECK_THROWS_AS(PenaltyLaw(0.0, 0.1), InputError);
  CHECK_THROWS_AS(PenaltyLaw(1.0, -0.1), InputError);
}

TEST_CASE("friction direction: fixed sense follows the rotation only") {
  const FrictionParams fixed{FrictionSense::rotation, 1e-3};
  CHECK(friction_direction(fixed, 300.0, -5.0, 2.0).t == 1.0);
  CHECK(friction_direction(fixed, -300.0, 5.0, 2.0).t == -1.0);
  CHECK(friction_direction(fixed, 0.0, 5.0, 2.0).t == 0.0);
  const FrictionDirection s = friction_direction(fixed, 300.0, -5.0, 2.0);
  CHECK(s.a == 0.0);
  CHECK(s.dt_dvt == 0.0);
}

TEST_CASE("friction direction: one-dimensional sliding is exactly tanh(v / v_reg)") {
  const FrictionParams p{FrictionSense::sliding, 2e-3};
  for (double v : {-1.0, -3e-3, -1e-7, 0.0, 1e-9, 1e-3, 0.5, 90.0}) {
    const FrictionDirection s = friction_direction(p, 1.0, v, 0.0);
    CHECK(s.t == std::tanh(v / 2e-3));
    CHECK(s.dt_dvt == doctest::Approx((1.0 - s.t * s.t) / 2e-3));
    CHECK(s.a == 0.0);
    CHECK(s.dt_dva == 0.0);
  }
}

TEST_CASE("friction direction: two-dimensional sliding, magnitude and central differences") {
  const double eps = 1e-3;
  const FrictionParams p{FrictionSense::sliding, eps};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    // Scales from far inside the regularisation (the series branch) to full sliding.
    const double scale = eps * std::pow(10.0, 5.0 * (u(rng) - 0.4));
    const double vt = scale * u(rng), va = scale * u(rng);
    const FrictionDirection s = friction_direction(p, 1.0, vt, va);
    const double r = std::hypot(vt, va);
    // |s| = tanh(|v| / eps) < 1, along v.
    CHECK(std::hypot(s.t, s.a) == doctest::Approx(std::tanh(r / eps)).epsilon(1e-9));
    CHECK(std::abs(s.t * va - s.a * vt) <= 1e-12 * std::hypot(s.t, s.a) * r + 1e-300);
    const double h = 1e-6 * std::max(r, eps);
    const FrictionDirection tp = friction_direction(p, 1.0, vt + h, va);
    const FrictionDirection tm = friction_direction(p, 1.0, vt - h, va);
    const FrictionDirection ap = friction_direction(p, 1.0, vt, va + h);
    const FrictionDirection am = friction_direction(p, 1.0, vt, va - h);
    const double tol = 1e-6 / eps;
    CHECK(std::abs(s.dt_dvt - (tp.t - tm.t) / (2 * h)) < tol);
    CHECK(std::abs(s.da_dvt - (tp.a - tm.a) / (2 * h)) < tol);
    CHECK(std::abs(s.dt_dva - (ap.t - am.t) / (2 * h)) < tol);
    CHECK(std::abs(s.da_dva - (ap.a - am.a) / (2 * h)) < tol);
  }
  // Far into sliding: a unit vector against which friction acts.
  const FrictionDirection fast = friction_direction(p, 1.0, 30.0, -40.0);
  CHECK(fast.t == doctest::Approx(0.6));
  CHECK(fast.a == doctest::Approx(-0.8));
}
