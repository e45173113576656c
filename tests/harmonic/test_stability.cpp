// Stability of HB points: Hill's method against the closed-form Floquet
// multipliers of a damped linear oscillator, and shooting (the time marcher's
// monodromy matrix) against Hill on a stable and an unstable Duffing point;
// the Solution helpers (time signal, amplitudes, max |q|).

#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "hb_models.hpp"
#include "rub/harmonic/continuation.hpp"
#include "rub/harmonic/stability.hpp"

using namespace rub;
using Complex = std::complex<double>;

namespace {

// |a - b| for the closest match of each a in b (multiplier sets).
double set_distance(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  double worst = 0.0;
  for (Index i = 0; i < a.size(); ++i) {
    double best = 1e300;
    for (Index j = 0; j < b.size(); ++j) best = std::min(best, std::abs(a[i] - b[j]));
    worst = std::max(worst, best);
  }
  return worst;
}

}  // namespace

TEST_CASE("Hill's method gives the Floquet multipliers of a damped linear oscillator") {
  // m q'' + c q' + k q = F cos(W t) (+ an open gap spring: one condensed DOF).
  const double m = 2.0, k = 8.0, c = 0.4;
  const LinearModel model = test::dense_model(m * Eigen::MatrixXd::Identity(1, 1),
                                              k * Eigen::MatrixXd::Identity(1, 1));
  auto damper = make_dashpot({0, kGround, c, ""});
  auto load = make_harmonic_force({0, 1.0, 1.0, 0.0, ""});
  auto gap = make_gap_spring({0, kGround, 100.0, 1e3, ""});
  for (HillSorting sorting : {HillSorting::imaginary, HillSorting::symmetric}) {
    HarmonicOptions o;
    o.harmonics = 6;
    o.hill_sorting = sorting;
    HarmonicSystem sys(model, {damper.get(), load.get(), gap.get()}, o);
    for (double omega : {1.3, 5.0}) {
      Eigen::VectorXd x = sys.linear_start(omega);
      const StabilityResult st = hill_stability(sys, x, omega, o);
      REQUIRE(st.computed);
      const double period = 2.0 * std::numbers::pi / omega;
      const double zw = c / (2.0 * m), wd = std::sqrt(k / m - zw * zw);
      Eigen::VectorXcd expected(2);
      expected << std::exp(Complex(-zw, wd) * period), std::exp(Complex(-zw, -wd) * period);
      CHECK(st.multipliers.size() == 2);
      CHECK(set_distance(st.multipliers, expected) < 1e-9);
      CHECK(st.stable);
      // The exponents' real parts are the decay rate, whatever copy was picked.
      for (Index i = 0; i < st.exponents.size(); ++i)
        CHECK(st.exponents[i].real() == doctest::Approx(-zw).epsilon(1e-9));
    }
  }
}

TEST_CASE("shooting agrees with Hill on stable and unstable Duffing points") {
  const test::Duffing d;
  HarmonicOptions o;
  o.harmonics = 7;
  o.from_omega = 0.8;
  o.to_omega = 1.6;
  o.step = 0.02;
  o.max_step = 0.1;
  o.stability = StabilityMethod::hill;
  HarmonicSystem sys(d.model, d.elements(), o);
  std::vector<Solution> points;
  const auto summary = continuation(sys, o, [&points](const Solution& s) { points.push_back(s); });
  REQUIRE(summary.ok());
  REQUIRE(summary.turning_points == 2);
  // One stable point before the first fold, one in the middle of the unstable branch.
  const long i0 = summary.turning_point_indices[0], i1 = summary.turning_point_indices[1];
  for (const Solution* s : {&points[static_cast<size_t>(i0 / 2)],
                            &points[static_cast<size_t>((i0 + i1) / 2)]}) {
    HarmonicOptions so = o;
    so.shooting_steps = 2000;
    const StabilityResult sh = shooting_stability(sys, *s, so);
    REQUIRE_MESSAGE(sh.computed, sh.message);
    CHECK(sh.method == "shooting");
    CHECK(sh.stable == s->stable);
    // The HB point is periodic to the marcher's accuracy.
    CHECK(sh.periodicity_error < 1e-4);
    const double hill_max = s->floquet_multipliers.cwiseAbs().maxCoeff();
    const double shoot_max = sh.multipliers.cwiseAbs().maxCoeff();
    MESSAGE("omega " << s->omega << ": max |mu| Hill " << hill_max << ", shooting " << shoot_max);
    CHECK(shoot_max == doctest::Approx(hill_max).epsilon(2e-3));
    // det(monodromy) = exp(-c T / m) (Liouville) for any point.
    const Complex det = sh.multipliers.prod();
    CHECK(std::abs(det) == doctest::Approx(std::exp(-0.05 * s->period())).epsilon(1e-3));
  }
  CHECK(!points[static_cast<size_t>((i0 + i1) / 2)].stable);
}

TEST_CASE("Solution helpers: time signal, amplitudes, max |q|, velocity") {
  Solution s;
  s.omega = 6.0;
  s.nu = 2;  // base frequency 3 rad/s
  s.harmonics = 2;
  s.coefficients.resize(1, 5);
  s.coefficients << 0.5, 3.0, 4.0, 0.0, -1.0;  // 0.5 + 3 cos + 4 sin + (-1) sin 2
  CHECK(s.period() == doctest::Approx(2.0 * std::numbers::pi / 3.0));
  const Eigen::VectorXd amp = harmonic_amplitudes(s, 0);
  CHECK(amp[0] == 0.5);
  CHECK(amp[1] == doctest::Approx(5.0));
  CHECK(amp[2] == doctest::Approx(1.0));
  const Eigen::VectorXd sig = time_signal(s, 0, 8);
  for (int n = 0; n < 8; ++n) {
    const double t = s.period() * n / 8.0;
    CHECK(sig[n] == doctest::Approx(displacement_at(s, t)[0]));
    const double h = 1e-6;
    CHECK(velocity_at(s, t)[0] ==
          doctest::Approx((displacement_at(s, t + h)[0] - displacement_at(s, t - h)[0]) / (2 * h))
              .epsilon(1e-7));
  }
  // max |q| by dense sampling against a brute-force search.
  double brute = 0.0;
  for (int n = 0; n < 200000; ++n)
    brute = std::max(brute, std::abs(displacement_at(s, s.period() * n / 200000.0)[0]));
  CHECK(max_abs(s, 0) == doctest::Approx(brute).epsilon(1e-3));
}
