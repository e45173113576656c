// A linear 2-DOF system (no contact): HB equals the analytic receptance at
// every harmonic to 1e-10, with and without a (never touching) gap spring that
// makes one DOF a non-linear unknown, so that the condensation and the
// recovery of the full response are both exercised.

#include <doctest/doctest.h>

#include <complex>
#include <numbers>

#include "hb_models.hpp"
#include "rub/harmonic/continuation.hpp"

using namespace rub;
using Complex = std::complex<double>;

namespace {

// 2-DOF chain: m1 = 1, m2 = 2; k1 = 100 (ground-1), k2 = 50 (1-2); a dashpot
// c = 0.4 between 1 and 2 and c = 0.2 from 1 to ground. Loads: order 1 on DOF
// 0, order 2 on DOF 1 with a phase, order 3 on DOF 0.
struct Chain {
  Eigen::MatrixXd m{{1.0, 0.0}, {0.0, 2.0}};
  Eigen::MatrixXd k{{150.0, -50.0}, {-50.0, 50.0}};
  Eigen::MatrixXd c{{0.6, -0.4}, {-0.4, 0.4}};
  LinearModel model = test::dense_model(m, k);
  std::unique_ptr<Element> d1 = make_dashpot({0, 1, 0.4, ""});
  std::unique_ptr<Element> d2 = make_dashpot({0, kGround, 0.2, ""});
  std::unique_ptr<Element> f1 = make_harmonic_force({0, 1.5, 1.0, 0.0, ""});
  std::unique_ptr<Element> f2 = make_harmonic_force({1, 0.7, 2.0, 0.3, ""});
  std::unique_ptr<Element> f3 = make_harmonic_force({0, 0.2, 3.0, -1.1, ""});
  std::unique_ptr<Element> gap = make_gap_spring({1, kGround, 10.0, 1e4, ""});

  // Analytic receptance of the 2x2 dynamic stiffness: adj(D) / det(D).
  Eigen::Vector2cd response(int order, double omega) const {
    const double w = order * omega;
    Eigen::Matrix2cd d = k.cast<Complex>() - w * w * m.cast<Complex>() +
                         Complex(0.0, w) * c.cast<Complex>();
    const Complex det = d(0, 0) * d(1, 1) - d(0, 1) * d(1, 0);
    Eigen::Matrix2cd r;
    r << d(1, 1), -d(0, 1), -d(1, 0), d(0, 0);
    r /= det;
    // Load amplitude * cos(order theta + phase) = Re(A e^{i phase} e^{i order w t}).
    Eigen::Vector2cd p = Eigen::Vector2cd::Zero();
    if (order == 1) p[0] = 1.5;
    if (order == 2) p[1] = 0.7 * std::exp(Complex(0.0, 0.3));
    if (order == 3) p[0] = 0.2 * std::exp(Complex(0.0, -1.1));
    return r * p;
  }
};

void check_against_receptance(const Chain& ch, const Solution& s, double omega) {
  REQUIRE(s.coefficients.rows() == 2);
  for (int k = 0; k <= s.harmonics; ++k)
    for (int j = 0; j < 2; ++j) {
      const Complex expected = (k >= 1 && k <= 3) ? ch.response(k, omega)[j] : Complex(0.0);
      // q = Re(Q e^{i k w t}) = a cos + b sin with Q = a - i b.
      const double a = s.coefficients(j, cosine_column(k));
      const double b = k > 0 ? s.coefficients(j, sine_column(k)) : 0.0;
      const double scale = std::abs(ch.response(1, omega)[0]);
      CHECK(std::abs(a - expected.real()) <= 1e-10 * scale);
      CHECK(std::abs(-b - expected.imag()) <= 1e-10 * scale);
    }
}

}  // namespace

TEST_CASE("a linear system equals the analytic receptance at every harmonic") {
  Chain ch;
  HarmonicOptions o;
  o.harmonics = 4;
  o.stability = StabilityMethod::none;
  for (double omega : {3.0, 6.2, 11.0}) {  // below, near and between the resonances
    o.from_omega = o.to_omega = omega;
    SUBCASE("no non-linear DOF") {
      Solution got;
      const auto summary = run_harmonic(ch.model, {ch.d1.get(), ch.d2.get(), ch.f1.get(),
                                                   ch.f2.get(), ch.f3.get()},
                                        o, [&got](const Solution& s) { got = s; });
      REQUIRE(summary.ok());
      CHECK(summary.points == 1);
      check_against_receptance(ch, got, omega);
    }
    SUBCASE("one DOF condensed (open gap spring)") {
      Solution got;
      const auto summary = run_harmonic(ch.model, {ch.d1.get(), ch.d2.get(), ch.f1.get(),
                                                   ch.f2.get(), ch.f3.get(), ch.gap.get()},
                                        o, [&got](const Solution& s) { got = s; });
      REQUIRE(summary.ok());
      check_against_receptance(ch, got, omega);
      CHECK(got.residual_norm <= 1e-9 * got.residual_scale);
    }
  }
}

TEST_CASE("nu = 2: loads at engine order k appear at harmonic 2k of omega / 2") {
  Chain ch;
  HarmonicOptions o;
  o.harmonics = 7;
  o.nu = 2;
  o.stability = StabilityMethod::none;
  const double omega = 6.2;
  o.from_omega = o.to_omega = omega;
  Solution got;
  const auto summary = run_harmonic(ch.model, {ch.d1.get(), ch.d2.get(), ch.f1.get(), ch.f2.get(),
                                               ch.f3.get(), ch.gap.get()},
                                    o, [&got](const Solution& s) { got = s; });
  REQUIRE(summary.ok());
  CHECK(got.base_frequency() == doctest::Approx(omega / 2));
  const double scale = std::abs(ch.response(1, omega)[0]);
  for (int k = 0; k <= 7; ++k)
    for (int j = 0; j < 2; ++j) {
      const bool even = k % 2 == 0 && k >= 2 && k <= 6;
      const Complex expected = even ? ch.response(k / 2, omega)[j] : Complex(0.0);
      const double a = got.coefficients(j, cosine_column(k));
      const double b = k > 0 ? got.coefficients(j, sine_column(k)) : 0.0;
      CHECK(std::abs(a - expected.real()) <= 1e-10 * scale);
      CHECK(std::abs(-b - expected.imag()) <= 1e-10 * scale);
    }
  CHECK(got.period() == doctest::Approx(2.0 * 2.0 * std::numbers::pi / omega));
}
