// HB of a forced gap (unilateral contact) oscillator converges in H towards a
// long-transient reference.
//
//   m q'' + c q' + k q + kc (q - g)_+ = F cos(w t)
// The reference is an RK4 integration over 150 forcing periods (transient decay
// exp(-zeta wn t) < 1e-25) with 4000 steps per period; its last period gives the
// harmonics by direct quadrature and max |q|. The contact law is C0 (a kink at
// q = g), so its Fourier coefficients decay like k^-2 and the HB error decays
// algebraically in H; the test asserts that the error of harmonics 0..3 falls
// by at least 3x per doubling of H from 3 to 12 and is below 3e-5 of the
// amplitude at H = 24 (the reference's floor is ~1e-5: RK4 steps across the
// kink), and that max |q| over the period agrees to 0.05 % at H = 24.

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "hb_models.hpp"
#include "rub/harmonic/continuation.hpp"

using namespace rub;

namespace {

constexpr double kM = 1.0, kK = 1.0, kC = 0.1, kKc = 4.0, kGap = 0.5, kF = 0.5;

double accel(double q, double v, double t, double w) {
  const double contact = q > kGap ? kKc * (q - kGap) : 0.0;
  return (kF * std::cos(w * t) - kC * v - kK * q - contact) / kM;
}

struct Reference {
  Eigen::VectorXd a, b;  // harmonics 0..h of the last period
  double max_abs = 0.0;
};

Reference rk4_reference(double w, int h) {
  const int per_period = 4000, periods = 150;
  const double period = 2.0 * std::numbers::pi / w, dt = period / per_period;
  double q = 0.0, v = 0.0, t = 0.0;
  Reference ref;
  ref.a = Eigen::VectorXd::Zero(h + 1);
  ref.b = Eigen::VectorXd::Zero(h + 1);
  for (int p = 0; p < periods; ++p)
    for (int s = 0; s < per_period; ++s) {
      if (p == periods - 1) {
        // Rectangle rule over a full period: exact for trigonometric polynomials
        // up to per_period/2, spectrally accurate here.
        const double phi = w * t;
        for (int k = 0; k <= h; ++k) {
          ref.a[k] += q * std::cos(k * phi) * (k == 0 ? 1.0 : 2.0) / per_period;
          ref.b[k] += q * std::sin(k * phi) * 2.0 / per_period;
        }
        ref.max_abs = std::max(ref.max_abs, std::abs(q));
      }
      const double k1q = v, k1v = accel(q, v, t, w);
      const double k2q = v + 0.5 * dt * k1v, k2v = accel(q + 0.5 * dt * k1q, k2q, t + 0.5 * dt, w);
      const double k3q = v + 0.5 * dt * k2v, k3v = accel(q + 0.5 * dt * k2q, k3q, t + 0.5 * dt, w);
      const double k4q = v + dt * k3v, k4v = accel(q + dt * k3q, k4q, t + dt, w);
      q += dt / 6.0 * (k1q + 2 * k2q + 2 * k3q + k4q);
      v += dt / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
      t = (p * per_period + s + 1) * dt;
    }
  return ref;
}

}  // namespace

TEST_CASE("HB of a forced gap oscillator converges in H to a long-transient reference") {
  const double w = 0.8;  // below resonance, linear amplitude 1.36 > gap: strong contact
  const LinearModel model =
      test::dense_model(kM * Eigen::MatrixXd::Identity(1, 1), kK * Eigen::MatrixXd::Identity(1, 1));
  auto gap = make_gap_spring({0, kGround, kGap, kKc, ""});
  auto damper = make_dashpot({0, kGround, kC, ""});
  auto load = make_harmonic_force({0, kF, 1.0, 0.0, ""});
  const Reference ref = rk4_reference(w, 3);
  const double amp1 = std::hypot(ref.a[1], ref.b[1]);
  REQUIRE(ref.max_abs > kGap);  // the contact closes
  std::vector<double> errors;
  Solution prev;
  Eigen::VectorXd start;
  for (int h : {3, 6, 12, 24}) {
    HarmonicOptions o;
    o.harmonics = h;
    o.samples = 512;
    o.stability = StabilityMethod::none;
    HarmonicSystem sys(model, {gap.get(), damper.get(), load.get()}, o);
    Solution got;
    // Start from the previous H's solution (padded) to stay on the same branch.
    Eigen::VectorXd x0 = sys.linear_start(w);
    if (start.size() > 0) x0.setZero(), x0.head(start.size()) = start;
    const auto summary = solve_point(sys, w, o, [&got](const Solution& s) { got = s; }, &x0);
    REQUIRE_MESSAGE(summary.ok(), summary.message);
    start = got.coefficients.row(0).transpose();
    double err = 0.0;
    for (int k = 0; k <= 3; ++k) {
      const double da = got.coefficients(0, cosine_column(k)) - ref.a[k];
      const double db = k > 0 ? got.coefficients(0, sine_column(k)) - ref.b[k] : 0.0;
      err += da * da + db * db;
    }
    err = std::sqrt(err) / amp1;
    errors.push_back(err);
    MESSAGE("H = " << h << ": relative error of harmonics 0..3 = " << err
                   << ", max|q| = " << max_abs(got, 0) << " (reference " << ref.max_abs << ")");
    if (h == 24) CHECK(max_abs(got, 0) == doctest::Approx(ref.max_abs).epsilon(5e-4));
  }
  // Algebraic convergence until the reference's own accuracy (~1e-5) is reached.
  CHECK(errors[1] < errors[0] / 3.0);
  CHECK(errors[2] < errors[1] / 3.0);
  CHECK(errors[3] < 3e-5);
}

TEST_CASE("a contact element raises the default samples to >= 16 H; the gap branch then continues") {
  // With samples = 0 a smooth model takes the smallest power of two > 4 H (32 for
  // H = 7); a non-smooth element (the gap) takes >= 16 H (128), which the
  // continuation of this strongly hardening curve needs: at 32 samples the
  // aliased contact force stalls the corrector near omega = 1.3.
  const LinearModel model =
      test::dense_model(kM * Eigen::MatrixXd::Identity(1, 1), kK * Eigen::MatrixXd::Identity(1, 1));
  auto gap = make_gap_spring({0, kGround, 1.0, kKc, ""});
  auto damper = make_dashpot({0, kGround, 0.05, ""});
  auto load = make_harmonic_force({0, kF, 1.0, 0.0, ""});
  HarmonicOptions o;
  o.harmonics = 7;
  o.stability = StabilityMethod::none;
  CHECK(o.resolved_samples() == 32);
  CHECK(o.resolved_samples(false) == 128);
  o.harmonics = 21;
  CHECK(o.resolved_samples(false) == 512);
  o.harmonics = 7;
  {
    HarmonicSystem smooth(model, {damper.get(), load.get()}, o);
    CHECK(smooth.samples() == 32);
  }
  HarmonicSystem sys(model, {gap.get(), damper.get(), load.get()}, o);
  CHECK(sys.samples() == 128);
  o.from_omega = 0.5;
  o.to_omega = 1.6;
  long points = 0;
  const auto summary = continuation(sys, o, [&points](const Solution&) { ++points; });
  MESSAGE(summary.brief());
  CHECK(summary.ok());
  CHECK(summary.reached_end);
  CHECK(summary.turning_points == 2);
  CHECK(summary.samples == 128);
}
