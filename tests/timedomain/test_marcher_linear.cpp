// The marcher on linear problems with closed-form answers: exactness on
// constant acceleration, convergence order, the local error estimate, free and
// forced vibration, energy conservation of average acceleration.

#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

#include "marcher_fixtures.hpp"

using namespace rub;
using namespace rub::test;
using std::numbers::pi;

TEST_CASE("constant force: every scheme integrates constant acceleration exactly") {
  // m q'' = F: q = q0 + v0 t + F t^2 / (2 m), fixed and adaptive steps.
  const LinearModel model = oscillator(2.0, 0.0);
  std::vector<std::unique_ptr<Element>> e;
  e.push_back(make_harmonic_force({.dof = 0, .amplitude = 3.0, .order = 0.0, .phase = 0.0}));
  const auto schedule = constant_speed(100.0);
  for (Scheme s : kSchemes)
    for (bool adaptive : {false, true}) {
      MarcherOptions o = fixed(s, 1e-2);
      o.adaptive = adaptive;
      Marcher m(model, raw(e), *schedule, o);
      Eigen::VectorXd q0(1), v0(1);
      q0 << 0.25;
      v0 << -1.5;
      m.set_state(0.1, q0, v0);
      const MarcherSummary r = m.advance_to(1.337);
      REQUIRE(r.ok());
      const double t = 1.337 - 0.1;
      CHECK(m.q()[0] == doctest::Approx(0.25 - 1.5 * t + 0.75 * t * t).epsilon(1e-12));
      CHECK(m.v()[0] == doctest::Approx(-1.5 + 1.5 * t).epsilon(1e-12));
      CHECK(m.a()[0] == doctest::Approx(1.5).epsilon(1e-12));
      CHECK(m.time() == 1.337);
    }
}

namespace {
// Free oscillator q'' + w^2 q = 0, q(0) = 1, v(0) = 0, to t = 1 with step h.
double oscillator_error(Scheme s, double h) {
  const double w = 2.0 * pi * 1.3;
  const LinearModel model = oscillator(1.0, w * w);
  const auto schedule = constant_speed(0.0);
  Marcher m(model, {}, *schedule, fixed(s, h));
  m.set_state(0.0, Eigen::VectorXd::Ones(1), Eigen::VectorXd::Zero(1));
  REQUIRE(m.advance_to(1.0).ok());
  return std::abs(m.q()[0] - std::cos(w));
}
}  // namespace

TEST_CASE("convergence order 2 on a linear oscillator, each scheme") {
  for (Scheme s : kSchemes) {
    double prev = oscillator_error(s, 1.0 / 40);
    for (int k = 1; k <= 3; ++k) {
      const double e = oscillator_error(s, 1.0 / (40 << k));
      const double rate = std::log2(prev / e);
      INFO("scheme " << int(s) << " halving " << k << " error " << e);
      CHECK(rate > 1.9);
      CHECK(rate < 2.2);
      prev = e;
    }
  }
}

TEST_CASE("local error estimate within a factor 2 of the true local error") {
  // From each accepted state (q_n, v_n) the exact solution is
  // u(h) = q_n cos(w h) + v_n/w sin(w h); the true local error is q_{n+1} - u(h).
  // Checked away from turning points of the error (|sin(w t)| > 0.5, where q''' is large).
  const double w = 2.0 * pi;
  const LinearModel model = oscillator(1.0, w * w);
  const auto schedule = constant_speed(0.0);
  for (Scheme s : kSchemes) {
    const double h = 0.01;
    Marcher m(model, {}, *schedule, fixed(s, h));
    m.set_state(0.0, Eigen::VectorXd::Ones(1), Eigen::VectorXd::Zero(1));
    int checked = 0;
    double worst = 1.0;
    auto observer = [&](const MarchPoint& from, const MarchPoint& to) {
      if (from.instant.t < 0.5 || std::abs(std::sin(w * to.instant.t)) < 0.5) return;
      const double u = (*from.q)[0] * std::cos(w * h) + (*from.v)[0] / w * std::sin(w * h);
      const double truth = (*to.q)[0] - u;
      const double ratio = m.error_estimate()[0] / truth;
      worst = std::max(worst, std::max(ratio, 1.0 / ratio));
      ++checked;
    };
    REQUIRE(m.advance_to(3.0, observer).ok());
    INFO("scheme " << int(s) << " worst ratio " << worst);
    CHECK(checked > 100);
    CHECK(worst < 2.0);
  }
}

TEST_CASE("free vibration of a 2-DOF system matches the modal solution") {
  Eigen::MatrixXd mm(2, 2), kk(2, 2);
  mm << 1.0, 0.0, 0.0, 2.0;
  kk << 3.0e4, -1.0e4, -1.0e4, 1.0e4;
  const LinearModel model = make_model(mm, kk);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(kk, mm);
  const Eigen::VectorXd w = eig.eigenvalues().cwiseSqrt();
  const Eigen::MatrixXd phi = eig.eigenvectors();  // mass-normalised
  Eigen::VectorXd q0(2), v0(2);
  q0 << 1e-3, -2e-3;
  v0 << 0.05, 0.1;
  const Eigen::VectorXd eta0 = phi.transpose() * mm * q0, deta0 = phi.transpose() * mm * v0;
  auto exact = [&](double t) {
    Eigen::VectorXd eta(2);
    for (int i = 0; i < 2; ++i) eta[i] = eta0[i] * std::cos(w[i] * t) + deta0[i] / w[i] * std::sin(w[i] * t);
    return Eigen::VectorXd(phi * eta);
  };
  const auto schedule = constant_speed(0.0);
  for (Scheme s : kSchemes) {
    MarcherOptions o;
    o.scheme = s;
    o.tolerance = 1e-8;
    o.dt_max = 1e-3;
    Marcher m(model, {}, *schedule, o);
    m.set_state(0.0, q0, v0);
    double worst = 0.0;
    auto observer = [&](const MarchPoint&, const MarchPoint& to) {
      worst = std::max(worst, (*to.q - exact(to.instant.t)).lpNorm<Eigen::Infinity>());
    };
    const MarcherSummary r = m.advance_to(0.5, observer);
    REQUIRE(r.ok());
    INFO("scheme " << int(s) << ": " << r.brief() << ", worst error " << worst);
    // 0.5 s is ~ 14 periods of the fast mode; amplitude ~ 2.3e-3 m.
    CHECK(worst < 1e-6);  // 4e-4 of the amplitude (the sum of ~15000 local errors of 1e-8)
    CHECK(r.steps > 100);
  }
}

TEST_CASE("a forced damped oscillator reaches the analytic steady amplitude") {
  // m q'' + c q' + k q = F cos(W t): amplitude F / sqrt((k - m W^2)^2 + (c W)^2).
  const double m = 2.0, w0 = 2.0 * pi * 10.0, k = m * w0 * w0, zeta = 0.05,
               c = 2.0 * zeta * m * w0, force = 5.0, big_w = 2.0 * pi * 8.0;
  const LinearModel model = oscillator(m, k);
  std::vector<std::unique_ptr<Element>> e;
  e.push_back(make_dashpot({.dof_a = 0, .c = c}));
  e.push_back(make_harmonic_force({.dof = 0, .amplitude = force, .order = 1.0}));
  const auto schedule = constant_speed(big_w);
  const double amplitude = force / std::hypot(k - m * big_w * big_w, c * big_w);
  for (Scheme s : kSchemes) {
    MarcherOptions o;
    o.scheme = s;
    o.tolerance = 1e-7;
    o.dt_max = 1e-3;
    Marcher mm(model, raw(e), *schedule, o);
    mm.set_state(0.0, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1));
    double peak = 0.0;
    // Transient decays as exp(-zeta w0 t): after 3 s it is below 1e-8 of itself.
    auto observer = [&](const MarchPoint&, const MarchPoint& to) {
      if (to.instant.t > 3.0) peak = std::max(peak, std::abs((*to.q)[0]));
    };
    const MarcherSummary r = mm.advance_to(3.5, observer);
    REQUIRE(r.ok());
    INFO("scheme " << int(s) << ": " << r.brief());
    // Peak sampled at the steps: within a step's phase error (W h <= 0.05).
    CHECK(peak == doctest::Approx(amplitude).epsilon(2e-3));
  }
}

TEST_CASE("Newmark average acceleration conserves the energy of an undamped linear system") {
  Eigen::MatrixXd mm(2, 2), kk(2, 2);
  mm << 1.0, 0.2, 0.2, 2.0;
  kk << 3.0e4, -1.0e4, -1.0e4, 1.0e4;
  const LinearModel model = make_model(mm, kk);
  const auto schedule = constant_speed(0.0);
  Eigen::VectorXd q0(2), v0(2);
  q0 << 1e-3, -2e-3;
  v0 << 0.05, 0.1;
  auto energy = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    return 0.5 * v.dot(mm * v) + 0.5 * q.dot(kk * q);
  };
  const double e0 = energy(q0, v0);
  for (bool adaptive : {false, true}) {
    MarcherOptions o = fixed(Scheme::newmark, 2e-3);
    o.adaptive = adaptive;
    o.tolerance = 1e-5;
    Marcher m(model, {}, *schedule, o);
    m.set_state(0.0, q0, v0);
    double worst = 0.0;
    const MarcherSummary s = m.advance_to(2.0, [&](const MarchPoint&, const MarchPoint& to) {
      worst = std::max(worst, std::abs(energy(*to.q, *to.v) - e0) / e0);
    });
    REQUIRE(s.ok());
    MESSAGE("adaptive " << adaptive << ": " << s.steps << " steps, worst relative energy drift "
                        << worst);
    // Each step conserves the energy exactly (average acceleration, any h), so the
    // drift is round-off, which grows with the number of steps: at most 1e-15 (about
    // 5 ulp) per step. The fixed run takes 1,000 steps; the adaptive one (error per
    // unit step, tolerance 1e-5) takes many more, and a drift of the scheme's own
    // (a blend left in, a wrong gamma: 1e-6 and more, see below) stays far above.
    CHECK(worst < 1e-15 * static_cast<double>(s.steps));
  }
  // Generalised-alpha dissipates (rho_inf < 1), a sign the blend is present.
  MarcherOptions o = fixed(Scheme::generalized_alpha, 2e-3, 0.5);
  Marcher m(model, {}, *schedule, o);
  m.set_state(0.0, q0, v0);
  m.advance_to(2.0);
  CHECK(energy(m.q(), m.v()) < e0 * (1.0 - 1e-6));
}

TEST_CASE("spectral radius at high frequency is rho_inf") {
  // A mode with w h = 1e4: its amplitude sqrt(q^2 + (v/w)^2) shrinks by rho_inf
  // per step (Newmark: kept exactly). The roots at infinity are multiple and
  // beat, so the mean rate is taken over steps 100..800.
  const double w = 1.0e4;
  const LinearModel model = oscillator(1.0, w * w);
  const auto schedule = constant_speed(0.0);
  auto amplitude = [&](const Marcher& m) { return std::hypot(m.q()[0], m.v()[0] / w); };
  for (Scheme s : kSchemes)
    for (double rho : {0.6, 0.8}) {
      Marcher m(model, {}, *schedule, fixed(s, 1.0, rho));
      m.set_state(0.0, Eigen::VectorXd::Ones(1), Eigen::VectorXd::Zero(1));
      REQUIRE(m.advance_to(100.0).ok());
      const double a100 = amplitude(m);
      REQUIRE(m.advance_to(800.0).ok());
      const double rate = std::pow(amplitude(m) / a100, 1.0 / 700.0);
      INFO("scheme " << int(s) << " rho_inf " << rho);
      if (s == Scheme::newmark)
        CHECK(rate == doctest::Approx(1.0).epsilon(1e-9));
      else
        CHECK(rate == doctest::Approx(rho).epsilon(5e-3));
    }
}
