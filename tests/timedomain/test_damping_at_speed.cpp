// Damping from K(W) in the marcher (issue 16 item 2): a two-speed oscillator
// decays freely at its top speed with the modal ratio asked for.
//
// m q'' + c q' + k(W) q = 0 with m = 1, k0 = 1e4 N/m at rest and k1 = 4e4 N/m at
// W1 = 1000 rad/s, so w = 200 rad/s at W1. Modal damping zeta = 0.05 from K(W)
// gives c = 2 zeta w(W1) = 20 there; from K0 it gives c = 10 (zeta 0.025 at W1).
// The closed form from q(0) = q0, q'(0) = 0:
//   q(t) = q0 e^{-zeta w t} (cos wd t + zeta w / wd sin wd t),  wd = w sqrt(1 - zeta^2).

#include <doctest/doctest.h>

#include <cmath>
#include <memory>

#include "marcher_fixtures.hpp"
#include "rub/elements/damping.hpp"

using namespace rub;

namespace {

double worst_error(bool current, double zeta) {
  SpeedStiffness s;
  s.k1 = Eigen::MatrixXd::Constant(1, 1, 4e4).sparseView();
  s.omega0 = 0.0;
  s.omega1 = 1000.0;
  const LinearModel model = test::make_model(Eigen::MatrixXd::Constant(1, 1, 1.0),
                                             Eigen::MatrixXd::Constant(1, 1, 1e4), s);
  auto damping = make_modal_damping({.ratios = {0.05}, .current = current}, model);
  const auto schedule = constant_speed(1000.0);
  MarcherOptions options;
  options.tolerance = 1e-9;
  options.dt_max = 1e-4;
  Marcher marcher(model, {damping.get()}, *schedule, options);
  const double q0 = 1e-3, w = 200.0, wd = w * std::sqrt(1.0 - zeta * zeta);
  marcher.set_state(0.0, Eigen::VectorXd::Constant(1, q0), Eigen::VectorXd::Zero(1));
  double worst = 0.0;
  for (double t = 0.01; t <= 0.2 + 1e-12; t += 0.01) {
    REQUIRE(marcher.advance_to(t).ok());
    const double exact =
        q0 * std::exp(-zeta * w * t) * (std::cos(wd * t) + zeta * w / wd * std::sin(wd * t));
    worst = std::max(worst, std::abs(marcher.q()[0] - exact) / q0);
  }
  return worst;
}

}  // namespace

TEST_CASE("free decay at the top speed of a two-speed model: damping from K(W) keeps its ratio") {
  const double current = worst_error(true, 0.05);
  const double rest = worst_error(false, 0.025);  // from K0: the ratio halves at W1
  const double rest_vs_asked = worst_error(false, 0.05);
  MESSAGE("decay at 1000 rad/s against the closed form (relative to q0): from K(W) " << current
          << "; from K0 " << rest << " against zeta 0.025, " << rest_vs_asked
          << " against the 0.05 asked for");
  CHECK(current < 5e-5);
  CHECK(rest < 5e-5);
  CHECK(rest_vs_asked > 1e-2);
}
