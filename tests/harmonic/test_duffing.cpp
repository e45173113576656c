// H = 1 harmonic balance of the Duffing oscillator against the closed-form
// single-harmonic solution.
//
//   m q'' + c q' + k q + k3 q^3 = F cos(w t).
// With q = a cos(wt) + b sin(wt) and A^2 = a^2 + b^2, cos^3 = (3 cos + cos 3)/4
// gives q^3 = (3/4) A^2 q + (terms at 3w), so balancing cos and sin (the
// first-order harmonic balance of Nayfeh & Mook, "Nonlinear Oscillations",
// Wiley 1979, sec. 4.1; Worden & Tomlinson, "Nonlinearity in Structural
// Dynamics", IOP 2001, ch. 3):
//   (k - m w^2 + 3/4 k3 A^2) a + c w b = F
//   (k - m w^2 + 3/4 k3 A^2) b - c w a = 0
// hence the amplitude equation [(k - m w^2) A + 3/4 k3 A^3]^2 + (c w A)^2 = F^2.
// The HB code samples the cubic force at N = 8 > 4H points, where the AFT of
// q^3 is exact for H = 1, so the equations hold to round-off.

#include <doctest/doctest.h>

#include <cmath>
#include <map>

#include "hb_models.hpp"
#include "rub/harmonic/continuation.hpp"

using namespace rub;

TEST_CASE("H = 1 Duffing equals the closed-form single-harmonic solution") {
  const double m = 1.0, k = 1.0, c = 0.05, k3 = 0.1, f = 0.18;
  const LinearModel model =
      test::dense_model(m * Eigen::MatrixXd::Identity(1, 1), k * Eigen::MatrixXd::Identity(1, 1));
  auto cubic = make_cubic_spring({0, kGround, k3, ""});
  auto damper = make_dashpot({0, kGround, c, ""});
  auto load = make_harmonic_force({0, f, 1.0, 0.0, ""});
  HarmonicOptions o;
  o.harmonics = 1;
  o.stability = StabilityMethod::none;
  o.tolerance = 1e-12;  // the checks below are at 1e-10 of F
  CHECK(o.resolved_samples() == 8);
  HarmonicSystem sys(model, {cubic.get(), damper.get(), load.get()}, o);
  // Two sweeps, each point started from the previous one: up from 0.5 along the
  // resonant branch to 1.25 (just below its fold near 1.27), and down from 2.0
  // along the non-resonant branch to 1.15 (just above its fold). Both branches
  // exist at 1.15 .. 1.25 and both must satisfy the closed form.
  // (A linear start at 1.1 finds a least-squares minimum that is not a root,
  // which the corrector reports as a failure: that is tested in test_continuation.)
  std::map<double, double> up, down;
  for (int sweep = 0; sweep < 2; ++sweep) {
    const double w0 = sweep == 0 ? 0.5 : 2.0, w1 = sweep == 0 ? 1.25 : 1.15;
    const double dw = sweep == 0 ? 0.05 : -0.05;
    Eigen::VectorXd x = sys.linear_start(w0);
    for (double w = w0; (w - w1) * dw <= 1e-9; w += dw) {
    Solution got;
    const auto summary = solve_point(sys, w, o, [&got](const Solution& s) { got = s; }, &x);
    REQUIRE_MESSAGE(summary.ok(), summary.message);
    x = got.coefficients.row(0).transpose();
    const double a = got.coefficients(0, cosine_column(1)), b = got.coefficients(0, sine_column(1));
    const double a2 = a * a + b * b;
    const double kd = k - m * w * w + 0.75 * k3 * a2;
    CHECK(std::abs(kd * a + c * w * b - f) <= 1e-10 * f);
    CHECK(std::abs(kd * b - c * w * a) <= 1e-10 * f);
    const double amp = std::sqrt(a2);
    const double lhs = std::pow((k - m * w * w) * amp + 0.75 * k3 * amp * amp * amp, 2) +
                       std::pow(c * w * amp, 2);
    CHECK(lhs == doctest::Approx(f * f).epsilon(1e-9));
    // No mean for a symmetric (odd) non-linearity.
    CHECK(std::abs(got.coefficients(0, 0)) <= 1e-12);
    (sweep == 0 ? up : down)[std::round(w * 100.0) / 100.0] = amp;
    }
  }
  // Two distinct solutions at the same speed: the resonant one is the larger.
  CHECK(up.at(1.2) > 2.0 * down.at(1.2));
}
