// A free disk precessing through a spin-up: the marcher with the gyroscopic
// element against the closed form (issue 16 item 7, the Omega-dot terms).
//
// Tilts (rx, ry) of a disk with diametral inertia Id and polar inertia Ip, no tilt
// stiffness, no damping: with z = rx + i ry the equation of motion is
//   Id z'' - i Ip (Omega z)' = 0   (gyroscopic.hpp),
// so Id z' - i Ip Omega z = c is conserved. Started with c = 0 (z'(0) = i (Ip/Id)
// Omega(0) z(0)) the disk precesses at (Ip/Id) Omega(t) with a constant tilt:
//   z(t) = z(0) exp(i (Ip/Id) (theta(t) - theta(0))).
// Without the Omega' terms the tilt would shrink as Omega(0)/Omega(t) (1/3 here).

#include <doctest/doctest.h>

#include <complex>
#include <memory>

#include "marcher_fixtures.hpp"
#include "rub/elements/gyroscopic.hpp"

using namespace rub;

TEST_CASE("spin-up of a free precessing disk: constant tilt, phase (Ip/Id) theta(t)") {
  const double id = 0.05, ip = 0.1;  // kg m^2: a thin disk, Ip = 2 Id
  const LinearModel model = test::make_model(Eigen::MatrixXd::Identity(2, 2) * id,
                                             Eigen::MatrixXd::Zero(2, 2));
  auto gyro = make_gyroscopic({.dof_rx = 0, .dof_ry = 1, .polar_inertia = ip});
  // 100 -> 300 rad/s in 0.5 s: Omega' = 400 rad/s^2; precession 200 -> 600 rad/s.
  const auto schedule = ramp_speed(100.0, 300.0, 0.5);
  MarcherOptions options;
  options.tolerance = 1e-9;
  options.dt_max = 1e-4;
  Marcher marcher(model, {gyro.get()}, *schedule, options);
  const std::complex<double> z0(1e-3, 0.0);
  const std::complex<double> dz0 = std::complex<double>(0.0, ip / id * 100.0) * z0;
  marcher.set_state(0.0, Eigen::Vector2d(z0.real(), z0.imag()),
                    Eigen::Vector2d(dz0.real(), dz0.imag()));
  double worst_tilt = 0.0, worst_phase = 0.0, worst_momentum = 0.0;
  for (double t = 0.05; t <= 0.6 + 1e-12; t += 0.05) {
    const MarcherSummary s = marcher.advance_to(t);
    REQUIRE(s.ok());
    const std::complex<double> z(marcher.q()[0], marcher.q()[1]);
    const std::complex<double> dz(marcher.v()[0], marcher.v()[1]);
    const Instant at = schedule->at(t);
    const std::complex<double> exact =
        z0 * std::exp(std::complex<double>(0.0, ip / id * (at.theta - schedule->at(0.0).theta)));
    worst_tilt = std::max(worst_tilt, std::abs(std::abs(z) / std::abs(z0) - 1.0));
    worst_phase = std::max(worst_phase, std::abs(std::arg(z / exact)));
    // The conserved angular momentum, relative to its spin part.
    const std::complex<double> h = id * dz - std::complex<double>(0.0, ip * at.omega) * z;
    worst_momentum = std::max(worst_momentum, std::abs(h) / (ip * at.omega * std::abs(z0)));
  }
  const double turned = ip / id * (schedule->at(0.6).theta - schedule->at(0.0).theta);
  MESSAGE("spin-up: tilt within " << worst_tilt << ", phase within " << worst_phase << " rad (of "
                                  << turned << " rad), momentum within " << worst_momentum);
  CHECK(worst_tilt < 1e-4);
  CHECK(worst_phase < 1e-3);
  CHECK(worst_momentum < 1e-4);
}
