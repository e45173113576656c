// Validation suite 1 (issue 6): the forced response of a linear 3-mass chain with Rayleigh
// damping (validation/linear/chain3.toml). Three answers must agree at every mass:
//   - the receptance X = (K - w^2 M + i w C)^-1 F, solved here with Eigen (reference);
//   - rubhb: a continuation over 1..22 rad/s through all three resonances, amplitude (frf.csv)
//     and phase (points/NNNN.toml) at every point, tolerance 1e-8 relative;
//   - rubtm: the steady state from rest at three speeds (nine in the long variant), the
//     first harmonic from a DFT over the last 10 whole periods of history.csv, tolerance 1e-3
//     relative (amplitude and phase together: |c1 - X| / |X|). What limits it: the step-size
//     error of the marcher (tolerance 1e-9, dt <= T/64; measured 1e-6 at 2.5 rad/s growing to
//     3e-5 at 17.6 rad/s) and the residual transient (exp(-0.26 t) from rest, t >= 60 s at
//     the start of the DFT window: < 2e-7).
// A wrong sign of the damping, a conjugated phase or a factor of two in M, K, C or F would
// each move the complex first harmonic far outside these tolerances.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "fourier.hpp"
#include "rub/cases/point_file.hpp"
#include "suite.hpp"

using namespace rub::validation;
namespace fs = std::filesystem;
using cd = std::complex<double>;

#ifndef RUB_VALIDATION_LONG
#define RUB_VALIDATION_LONG 0
#endif

namespace {

// The long variant (validation_linear_long, label `long`) runs rubtm at nine speeds, three of
// them on the undamped natural frequencies, and writes into validation-out/linear_long.
constexpr bool kLong = RUB_VALIDATION_LONG;
const std::string kSuite = kLong ? "linear_long" : "linear";
const std::vector<double> kSpeeds =
    kLong ? std::vector<double>{1.5, 2.5, 3.69417632, 6.0, 8.0, 9.72063141, 13.0, 17.61237405,
                                21.0}
          : std::vector<double>{2.5, 6.0, 9.7};
const std::vector<std::string> kLabels = {"m1.x", "m2.x", "m3.x"};
constexpr double kHbTolerance = 1e-8;  // rubhb vs receptance, relative
constexpr double kTmTolerance = 1e-3;  // rubtm steady state vs receptance, relative

// The receptance of chain3.toml (numbers repeated from the case file): X(w) for F = 1 N on m1.
Eigen::VectorXcd receptance(double w) {
  Eigen::Matrix3d M = Eigen::Vector3d(1.0, 2.0, 1.5).asDiagonal();
  Eigen::Matrix3d K;
  K << 250, -150, 0, -150, 230, -80, 0, -80, 80;
  const double alpha = 0.5, beta = 1e-3;
  const Eigen::Matrix3d C = alpha * M + beta * K;
  const Eigen::Matrix3cd D = (K - w * w * M).cast<cd>() + cd(0.0, w) * C.cast<cd>();
  const Eigen::Vector3cd F(1.0, 0.0, 0.0);
  return D.partialPivLu().solve(F);
}

const fs::path kCase = case_path("linear", "chain3.toml");

// Runs the rubhb continuation once per process; returns its output folder.
const fs::path& hb_dir() {
  static const fs::path dir = [] {
    const fs::path d = output_root() / kSuite / "hb";
    REQUIRE(run_rubhb({kCase.string(), "-o", d.string()}) == 0);
    return d;
  }();
  return dir;
}

}  // namespace

TEST_CASE("linear chain: rubhb through three resonances against the receptance") {
  const fs::path dir = hb_dir();
  const Table frf = read_table(dir / "frf.csv");
  REQUIRE(frf.rows() >= 40);
  CHECK(frf["omega"].front() == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(frf["omega"].back() == doctest::Approx(22.0).epsilon(1e-12));

  double worst_amp = 0.0, worst_phase = 0.0, worst_higher = 0.0;
  for (size_t r = 0; r < frf.rows(); ++r) {
    const double w = frf["omega"][r];
    const Eigen::VectorXcd X = receptance(w);
    CHECK(frf["stable"][r] == 1.0);  // a damped linear system is stable everywhere
    char name[32];
    std::snprintf(name, sizeof(name), "%04zu.toml", r + 1);
    const rub::HarmonicPoint p = rub::read_point_file(dir / "points" / name);
    REQUIRE(p.omega == doctest::Approx(w).epsilon(1e-15));
    for (size_t i = 0; i < kLabels.size(); ++i) {
      const double ref = std::abs(X(static_cast<Eigen::Index>(i)));
      const double h1 = frf[kLabels[i] + ":h1"][r];
      worst_amp = std::max(worst_amp, std::abs(h1 - ref) / ref);
      // q = a1 cos + b1 sin = Re((a1 - i b1) e^{i w t}) for F = Re(e^{i w t}).
      const cd c1(p.coefficients(static_cast<Eigen::Index>(i), 1),
                  -p.coefficients(static_cast<Eigen::Index>(i), 2));
      worst_phase = std::max(worst_phase, std::abs(c1 - X(static_cast<Eigen::Index>(i))) / ref);
      for (const char* h : {":h0", ":h2", ":h3"})
        worst_higher = std::max(worst_higher, std::abs(frf[kLabels[i] + h][r]) / ref);
    }
  }
  std::cout << "linear: rubhb h1 vs receptance over " << frf.rows()
            << " points x 3 masses: worst rel err " << worst_amp << " (tol " << kHbTolerance
            << ")\n"
            << "linear: rubhb complex first harmonic vs receptance: worst |c1 - X|/|X| "
            << worst_phase << " (tol " << kHbTolerance << ")\n"
            << "linear: rubhb h0, h2, h3 / |X|: worst " << worst_higher << " (tol 1e-10)\n";
  CHECK(worst_amp <= kHbTolerance);
  CHECK(worst_phase <= kHbTolerance);
  CHECK(worst_higher <= 1e-10);

  // The continuation covers and resolves all three resonances: the driving-point curve has
  // three local maxima.
  const auto& h1 = frf["m1.x:h1"];
  int peaks = 0;
  for (size_t r = 1; r + 1 < frf.rows(); ++r)
    if (h1[r] > h1[r - 1] && h1[r] > h1[r + 1]) ++peaks;
  CHECK(peaks == 3);
}

TEST_CASE("linear chain: rubtm steady state at several speeds against the receptance") {
  const fs::path dir = hb_dir();
  std::vector<std::vector<double>> rows[3];
  for (double w : kSpeeds) {
    const double T = 2 * M_PI / w;
    const int per_period = 64;
    const int periods = static_cast<int>(std::ceil(60.0 / T)) + 10;  // settle, then 10
    const fs::path out = output_root() / kSuite / ("tm_w" + num(w));
    REQUIRE(run_rubtm({kCase.string(), "-o", out.string(), "--set", "speed.omega=" + num(w),
                       "--set", "timedomain.duration=" + num(periods * T), "--set",
                       "timedomain.dt_max=" + num(T / per_period), "--set",
                       "output.interval=" + num(T / per_period)}) == 0);
    const Table hist = read_table(out / "history.csv");
    const Eigen::VectorXcd X = receptance(w);
    for (size_t i = 0; i < kLabels.size(); ++i) {
      const auto c = whole_period_harmonics(hist["t"], hist[kLabels[i]], w, 10, 3);
      const cd ref = X(static_cast<Eigen::Index>(i));
      const double err = std::abs(c[1] - ref) / std::abs(ref);
      std::cout << "linear: rubtm " << kLabels[i] << " at omega " << w << ": h1 "
                << std::abs(c[1]) << " vs receptance " << std::abs(ref)
                << ", complex rel err " << err << " (tol " << kTmTolerance << ")\n";
      CHECK(err <= kTmTolerance);
      CHECK(std::abs(c[2]) + std::abs(c[3]) <= 1e-4 * std::abs(ref));
      rows[i].push_back({w, std::abs(c[1])});
    }
  }
  for (size_t i = 0; i < kLabels.size(); ++i) {
    // Analytic receptance as a second set of markers (rubplot's overlay draws CSV points).
    std::vector<std::vector<double>> analytic;
    for (int j = 0; j <= 60; ++j) {
      const double w = 1.0 + 21.0 * j / 60.0;
      analytic.push_back({w, std::abs(receptance(w)(static_cast<Eigen::Index>(i)))});
    }
    const fs::path base = output_root() / kSuite;
    const std::string col = kLabels[i] + ":h1";
    write_table(base / ("receptance_" + kLabels[i] + ".csv"), {"omega", col}, analytic);
    write_table(base / ("rubtm_" + kLabels[i] + ".csv"), {"omega", col}, rows[i]);
    plot({"--overlay-frf", dir.string(), "--points",
          (base / ("receptance_" + kLabels[i] + ".csv")).string(), "--points",
          (base / ("rubtm_" + kLabels[i] + ".csv")).string(), "--channel", kLabels[i], "--column",
          "h1", "--title", "3-mass chain: rubhb (line), receptance, rubtm steady state", "--out",
          (base / ("linear_" + kLabels[i] + ".png")).string()});
  }
}
