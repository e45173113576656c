// HB with an element that has history (a Jenkins friction element, marched
// over two periods per evaluation) against a long transient of the time
// marcher on the same model: the first harmonics and max |q| agree.
//
//   q'' + 0.04 q' + q + f_J(q, s) = 0.12 cos(0.95 t),  Jenkins k = 0.6, fs = 0.04.
// The marcher (Newmark, fixed step T/8000) runs 150 forcing periods (after 100
// the transient is still 3 % off: the stick phases decay slowly); its last
// period is sampled at the step ends. Tolerance: 1e-3 of the first-harmonic
// amplitude on a1, b1 and max |q| (measured: ~1e-5). The Jacobian
// of the marched element is its local tangent, so the corrector converges on
// the exact residual with an approximate Jacobian.

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "hb_models.hpp"
#include "rub/elements/schedule.hpp"
#include "rub/harmonic/continuation.hpp"
#include "rub/timedomain/marcher.hpp"

using namespace rub;

TEST_CASE("HB with a hysteretic (history) element matches a long transient") {
  const LinearModel model =
      test::dense_model(Eigen::MatrixXd::Identity(1, 1), Eigen::MatrixXd::Identity(1, 1));
  test::Jenkins jenkins(0, 0.6, 0.04);
  auto damper = make_dashpot({0, kGround, 0.04, ""});
  auto load = make_harmonic_force({0, 0.12, 1.0, 0.0, ""});
  const double omega = 0.95, period = 2.0 * std::numbers::pi / omega;

  HarmonicOptions o;
  o.harmonics = 9;
  o.samples = 512;
  o.stability = StabilityMethod::none;
  o.from_omega = o.to_omega = omega;
  Solution hb;
  const auto summary = run_harmonic(model, {&jenkins, damper.get(), load.get()}, o,
                                    [&hb](const Solution& s) { hb = s; });
  REQUIRE_MESSAGE(summary.ok(), summary.message);

  const auto schedule = constant_speed(omega);
  MarcherOptions mo;
  mo.scheme = Scheme::newmark;
  mo.adaptive = false;
  mo.dt_max = period / 8000.0;
  mo.dt_initial = mo.dt_max;
  mo.dt_min = mo.dt_max * 1e-6;
  Marcher marcher(model, {&jenkins, damper.get(), load.get()}, *schedule, mo);
  marcher.set_state(0.0, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1));
  const int periods = 150;
  // The last period from the step ends (uniform steps: a rectangle rule).
  const double t_last = (periods - 1) * period;
  double a1 = 0.0, b1 = 0.0, qmax = 0.0;
  int samples = 0;
  const auto summary_tm = marcher.advance_to(
      periods * period, [&](const MarchPoint&, const MarchPoint& to) {
        if (to.instant.t <= t_last + 0.5 * mo.dt_max) return;
        const double q = (*to.q)[0], phi = omega * to.instant.t;
        a1 += q * std::cos(phi);
        b1 += q * std::sin(phi);
        qmax = std::max(qmax, std::abs(q));
        ++samples;
      });
  REQUIRE(summary_tm.ok());
  REQUIRE(std::abs(samples - 8000) <= 1);
  a1 *= 2.0 / samples;
  b1 *= 2.0 / samples;
  const double amp_tm = std::hypot(a1, b1), amp_hb = harmonic_amplitudes(hb, 0)[1];
  MESSAGE("first harmonic: HB " << amp_hb << ", transient " << amp_tm << "; max |q|: HB "
                                << max_abs(hb, 0) << ", transient " << qmax);
  REQUIRE(amp_tm > 0.1);  // the slider slips: a strongly non-linear response
  CHECK(amp_hb == doctest::Approx(amp_tm).epsilon(1e-3));
  CHECK(max_abs(hb, 0) == doctest::Approx(qmax).epsilon(1e-3));
  CHECK(std::abs(hb.coefficients(0, cosine_column(1)) - a1) < 1e-3 * amp_tm);
  CHECK(std::abs(hb.coefficients(0, sine_column(1)) - b1) < 1e-3 * amp_tm);
}
