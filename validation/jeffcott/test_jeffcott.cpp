// Validation suite 4: a Jeffcott rotor with unbalance in full annular rub on a
// snubber ring (centreline_snub against ground), jeffcott_rub.toml.
//
// 1. At 400 rad/s the only synchronous orbit is a circle of radius r on the
//    ring; jeffcott_rub_radii (closed_forms.hpp) gives r and the phase lag phi of
//    the orbit behind the unbalance. rubhb (H = 5) must give h1 of x and y = r
//    within 1e-6 and no higher harmonics; the rubtm steady state must be a
//    circle of the same radius within 1e-3 whirling at the lag phi within 1e-3
//    rad. The same closed form with the friction sign reversed differs by more
//    than 1 % and its lag by 0.15 rad, so a wrong friction sense fails the checks.
// 2. rubhb continues the orbit over 250..600 rad/s, through the fold of the rub
//    branch and the corner where the small rub orbit meets the free orbit; its fold
//    agrees with the closed-form fold within 1e-3. rubtm sweeps the speed up
//    through the rub range at several rates (ramp): the orbit leaves the ring
//    (jump-down) above the fold, within 8 % of the fold speed at 200 rad/s^2,
//    and each halving of the rate multiplies that distance by 0.5 to 0.8
//    (slow passage through a saddle-node: delay ~ rate^(2/3), 2^(-2/3) = 0.63).
// Plots in build/validation-out/<target>/jeffcott/: the HB branch with the swept radii
// on top (sweep_over_hb.png), the orbits and histories (*/plots/).

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "closed_forms.hpp"
#include "suite.hpp"

#ifndef RUB_LONG
#define RUB_LONG 0
#endif

namespace fs = std::filesystem;
using namespace rub::validation;

namespace {

// jeffcott_rub.toml
constexpr double kMass = 10.0, kDamping = 300.0, kStiffness = 1e6, kMe = 5e-4;
constexpr double kClearance = 1e-4, kRing = 2e6, kMu = 0.05;

fs::path case_file() { return case_path("jeffcott", "jeffcott_rub.toml"); }
fs::path out_dir(const std::string& name) { return output_root() / "jeffcott" / name; }

std::vector<double> rub_radii(double omega, double mu) {
  return jeffcott_rub_radii(kMass, kDamping, kStiffness, kMe, kClearance, kRing, mu, omega, 2e-3);
}

// Phase lag phi of the orbit z = r exp(i(W t - phi)) behind the unbalance:
// me W^2 exp(i phi) = [k - m W^2 + i c W] r + N (1 + i mu).
double rub_lag(double omega, double r, double mu) {
  const double n = kRing * (r - kClearance);
  return std::arg(std::complex<double>((kStiffness - kMass * omega * omega) * r + n,
                                       kDamping * omega * r + mu * n));
}

// The largest speed with two rub orbits (the fold of the rub branch), by bisection.
double closed_form_fold(double lo, double hi) {
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (rub_radii(mid, kMu).size() >= 2 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

}  // namespace

TEST_CASE("jeffcott: synchronous full annular rub radius, closed form vs rubhb vs rubtm") {
  const double omega = 400.0;
  const auto radii = rub_radii(omega, kMu);
  REQUIRE(radii.size() == 1);  // the only synchronous orbit at this speed
  const double r_ref = radii[0], lag_ref = rub_lag(omega, r_ref, kMu);
  // The friction sense matters: reversed, the radius moves by more than 1 % (10x the TM
  // tolerance), the lag by more than 0.1 rad (100x).
  const auto flipped = rub_radii(omega, -kMu);
  REQUIRE(flipped.size() == 1);
  CHECK(std::abs(flipped[0] - r_ref) > 0.01 * r_ref);
  CHECK(std::abs(rub_lag(omega, flipped[0], -kMu) - lag_ref) > 0.1);
  MESSAGE("jeffcott: closed form at " << omega << " rad/s: r = " << r_ref << " m, lag " << lag_ref
                                      << " rad (reversed friction: r = " << flipped[0] << ")");

  // rubhb, one point at the case's constant 400 rad/s. From the linear guess (the free
  // orbit, lagging by nearly pi) the corrector does not converge, so rubhb follows the
  // branch up from 200 rad/s and says so. Tolerance 1e-6 relative on h1; h2..h5 below
  // 1e-9 r.
  const fs::path hb = out_dir("point_hb");
  REQUIRE(run_rubhb({case_file().string(), "-o", hb.string()}) == 0);
  MESSAGE("jeffcott: rubhb point: " << json_text(hb / "summary.json", "message"));
  const Table frf = read_table(hb / "frf.csv");
  REQUIRE(frf.rows() == 1);
  const size_t last = frf.rows() - 1;
  REQUIRE(frf["omega"][last] == doctest::Approx(omega).epsilon(1e-12));
  CHECK(frf["stable"][last] == 1.0);
  for (const std::string dof : {"disk.x", "disk.y"}) {
    const double h1 = frf[dof + ":h1"][last];
    const double err = std::abs(h1 - r_ref) / r_ref;
    MESSAGE("jeffcott: rubhb " << dof << ":h1 " << h1 << " vs closed form " << r_ref << ", rel err "
                               << err << " (tol 1e-6)");
    CHECK(err < 1e-6);
    for (int k = 2; k <= 5; ++k) CHECK(frf[dof + ":h" + std::to_string(k)][last] < 1e-9 * r_ref);
  }
  const double r_hb = frf["disk.x:h1"][last];

  // rubtm from rest for 1.2 s; the last 0.1 s (6 revolutions) must be a circle of radius
  // r_ref within 1e-3 (mean and spread) whirling synchronously at the lag within 1e-3 rad.
  const fs::path tm = out_dir("point_tm");
  REQUIRE(run_rubtm(
              {case_file().string(), "-o", tm.string(), "--set", "timedomain.duration=1.2"}) == 0);
  const Table h = read_table(tm / "history.csv");
  double r_min = 1e9, r_max = 0.0, r_sum = 0.0, lag_err = 0.0;
  int n = 0;
  for (size_t i = 0; i < h.rows(); ++i) {
    if (h["t"][i] < 1.1) continue;
    const std::complex<double> z(h["disk.x"][i], h["disk.y"][i]);
    const double r = std::abs(z);
    r_min = std::min(r_min, r), r_max = std::max(r_max, r), r_sum += r, ++n;
    // z = r exp(i(theta - phi)): arg z - theta = -phi.
    lag_err = std::max(lag_err, std::abs(wrap(std::arg(z) - h["theta"][i] + lag_ref)));
  }
  REQUIRE(n > 100);
  const double r_tm = r_sum / n;
  const double err_tm = std::abs(r_tm - r_ref) / r_ref, spread = (r_max - r_min) / r_ref;
  const double tm_hb = std::abs(r_tm - r_hb) / r_hb;
  MESSAGE("jeffcott: rubtm steady orbit radius " << r_tm << " vs closed form " << r_ref
                                                 << ", rel err " << err_tm << " (tol 1e-3)");
  MESSAGE("jeffcott: rubtm radius spread " << spread << " of r (tol 1e-3), lag error " << lag_err
                                           << " rad (tol 1e-3)");
  MESSAGE("jeffcott: rubtm vs rubhb radius rel err " << tm_hb << " (tol 1e-3)");
  CHECK(err_tm < 1e-3);
  CHECK(spread < 1e-3);
  CHECK(lag_err < 1e-3);
  CHECK(tm_hb < 1e-3);
  plot({tm.string(), "--title", "Jeffcott rotor on the ring at 400 rad/s (rubtm)"});

  // The regularised friction law (radius = 0.05 m): the sliding speed of the rotor
  // surface, Omega rho + r W = 20 m/s, is far above slip_velocity (1e-3 m/s), so
  // s = tanh(...) = 1 and both solvers give the same orbit (tolerances as above).
  const fs::path hb_reg = out_dir("point_hb_regularised"), tm_reg = out_dir("point_tm_regularised");
  REQUIRE(run_rubhb({case_file().string(), "-o", hb_reg.string(), "--set", "element.2.radius=0.05",
                     "--set", "harmonic.from_omega=250", "--set", "harmonic.to_omega=400"}) == 0);
  const Table frf_reg = read_table(hb_reg / "frf.csv");
  const double r_hb_reg = frf_reg["disk.x:h1"][frf_reg.rows() - 1];
  REQUIRE(run_rubtm({case_file().string(), "-o", tm_reg.string(), "--set", "element.2.radius=0.05",
                     "--set", "timedomain.duration=1.2"}) == 0);
  const Table h_reg = read_table(tm_reg / "history.csv");
  const size_t end = h_reg.rows() - 1;
  const double r_tm_reg = std::hypot(h_reg["disk.x"][end], h_reg["disk.y"][end]);
  const double e_hb_reg = std::abs(r_hb_reg - r_ref) / r_ref,
               e_tm_reg = std::abs(r_tm_reg - r_ref) / r_ref;
  MESSAGE("jeffcott: regularised friction: rubhb h1 rel err "
          << e_hb_reg << " (tol 1e-6), rubtm radius rel err " << e_tm_reg << " (tol 1e-3)");
  CHECK(e_hb_reg < 1e-6);
  CHECK(e_tm_reg < 1e-3);
}

TEST_CASE("jeffcott: speed sweep jump-down vs the rubhb fold") {
  // rubhb over 250..600 rad/s: no contact, grazing near 259, the rub branch to its fold
  // near 525, back along the unstable small rub orbit to grazing near 445, and the free
  // orbit again up to 600. At that last grazing the small rub orbit and the free orbit
  // meet at a corner (r = clearance, a non-smooth turning point), which the
  // continuation passes with its mirrored predictor: two turning points, one a corner
  // at the speed where the free orbit radius equals the clearance.
  const fs::path hb = out_dir("branch_hb");
  const int rc = run_rubhb({case_file().string(), "-o", hb.string(), "--set",
                            "harmonic.harmonics=3", "--set", "harmonic.from_omega=250", "--set",
                            "harmonic.to_omega=600", "--set", "harmonic.max_step=4"});
  const std::string status = json_text(hb / "summary.json", "status");
  MESSAGE("jeffcott: rubhb continuation 250..600 rad/s: exit " << rc << ", " << status);
  REQUIRE(rc == 0);
  REQUIRE(status == "ok");
  CHECK(json_number(hb / "summary.json", "turning_points") == 2.0);
  CHECK(json_number(hb / "summary.json", "corners") == 1.0);
  {
    // Grazing of the free orbit above resonance, by bisection of r_free = clearance.
    double lo = 400.0, hi = 600.0;
    for (int it = 0; it < 80; ++it) {
      const double mid = 0.5 * (lo + hi);
      (jeffcott_free_radius(kMass, kDamping, kStiffness, kMe, mid) > kClearance ? lo : hi) = mid;
    }
    const double w_graze = 0.5 * (lo + hi);
    const std::vector<double> omegas = json_numbers(hb / "summary.json", "turning_point_omegas");
    REQUIRE(omegas.size() == 2);
    const double w_corner = omegas[1];
    const double corner_err = std::abs(w_corner - w_graze) / w_graze;
    MESSAGE("jeffcott: rubhb corner at " << w_corner << " rad/s vs free-orbit grazing "
                                         << w_graze << ", rel err " << corner_err
                                         << " (tol 1e-3)");
    CHECK(corner_err < 1e-3);
  }
  const Table frf = read_table(hb / "frf.csv");
  const auto& w = frf["omega"];
  const auto& a = frf["disk.x:h1"];
  // The fold: the largest omega along the branch on the ring, refined by a parabola
  // omega(h1) through the three points around it.
  size_t i_fold = 0;
  for (size_t i = 1; i + 1 < frf.rows(); ++i)
    if (a[i] > kClearance && w[i] >= w[i - 1] && w[i] >= w[i + 1] && w[i] > w[i_fold]) i_fold = i;
  REQUIRE(i_fold > 0);
  const double x0 = a[i_fold - 1], x1 = a[i_fold], x2 = a[i_fold + 1];
  const double y0 = w[i_fold - 1], y1 = w[i_fold], y2 = w[i_fold + 1];
  const double d01 = (y1 - y0) / (x1 - x0), d12 = (y2 - y1) / (x2 - x1);
  const double c2 = (d12 - d01) / (x2 - x0), c1 = d01 - c2 * (x0 + x1);
  const double r_fold = -c1 / (2.0 * c2);
  const double w_fold = y0 + d01 * (r_fold - x0) + c2 * (r_fold - x0) * (r_fold - x1);
  const double w_fold_cf = closed_form_fold(450.0, 600.0);
  const double fold_err = std::abs(w_fold - w_fold_cf) / w_fold_cf;
  MESSAGE("jeffcott: rubhb fold of the rub branch "
          << w_fold << " rad/s (r " << r_fold << ") vs closed form " << w_fold_cf << ", rel err "
          << fold_err << " (tol 1e-3)");
  CHECK(fold_err < 1e-3);
  // Along the branch HB's verdict: stable at the top of the rub branch, unstable just
  // below the fold on the small rub orbit.
  CHECK(frf["stable"][i_fold - 2] == 1.0);
  CHECK(frf["stable"][i_fold + 2] == 0.0);

  // rubtm: hold 400 rad/s for 0.4 s (settle on the rub orbit), then ramp up at `rate`
  // rad/s^2 until 600 rad/s. Jump-down speed: omega where the radius first falls below
  // the clearance.
  const std::vector<double> rates = RUB_LONG ? std::vector<double>{200.0, 100.0, 50.0, 25.0, 12.5}
                                             : std::vector<double>{200.0, 100.0, 50.0};
  const double hold = 0.4, w0 = 400.0, w1 = 600.0;
  std::vector<std::string> overlay = {"--overlay-frf", hb.string(), "--channel",
                                      "disk.x",        "--column",  "h1"};
  std::vector<double> distance;
  for (double rate : rates) {
    const std::string name = "sweep_" + std::to_string(static_cast<int>(rate));
    const fs::path tm = out_dir(name);
    const double ramp = (w1 - w0) / rate;
    const std::string speed = "speed={ schedule = \"ramp\", from_omega = " + num(w0) +
                              ", to_omega = " + num(w1) + ", duration = " + num(ramp) +
                              ", start = " + num(hold) + " }";
    REQUIRE(run_rubtm({case_file().string(), "-o", tm.string(), "--set", speed, "--set",
                       "timedomain.duration=" + num(hold + ramp), "--set",
                       "output.interval=2e-4"}) == 0);
    const Table h = read_table(tm / "history.csv");
    double w_jump = 0.0;
    std::vector<std::vector<double>> rows;
    for (size_t i = 0; i < h.rows(); ++i) {
      const double r = std::hypot(h["disk.x"][i], h["disk.y"][i]);
      if (h["t"][i] >= hold && i % 25 == 0) rows.push_back({h["omega"][i], r});
      if (w_jump == 0.0 && h["t"][i] > hold && r < kClearance) w_jump = h["omega"][i];
    }
    const fs::path csv = out_dir(name + ".csv");
    write_table(csv, {"omega", "disk.x:h1"}, rows);
    overlay.push_back("--points");
    overlay.push_back(csv.string());
    REQUIRE(w_jump > 0.0);
    distance.push_back((w_jump - w_fold) / w_fold);
    MESSAGE("jeffcott: sweep at " << rate << " rad/s^2: jump-down at " << w_jump
                                  << " rad/s, HB fold " << w_fold << ", distance "
                                  << distance.back() << " of the fold speed");
  }
  // Stated distance: above the fold, within 8 % of it at 200 rad/s^2 (the first rate of
  // both lists); each halving of the rate multiplies it by 0.5 to 0.8.
  CHECK(distance.front() > 0.0);
  CHECK(distance.front() < 0.08);
  for (size_t i = 1; i < distance.size(); ++i) {
    const double ratio = distance[i] / distance[i - 1];
    MESSAGE("jeffcott: distance ratio for half the rate " << ratio << " (tol [0.5, 0.8])");
    CHECK(distance[i] > 0.0);
    CHECK(ratio > 0.5);
    CHECK(ratio < 0.8);
  }
  overlay.insert(overlay.end(), {"--out", out_dir("sweep_over_hb.png").string(), "--title",
                                 "Jeffcott rub: HB branch, rubtm sweeps (radius) on top"});
  plot(overlay);
  plot({hb.string(), "--title", "Jeffcott rub: rubhb branch"});
  plot({out_dir("sweep_" + std::to_string(static_cast<int>(rates.back()))).string(), "--title",
        "Jeffcott rub: slowest sweep"});
}
