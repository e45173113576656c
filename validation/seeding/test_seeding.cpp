// Validation suite 5: rubhb points seed rubtm, and the transient agrees with HB's
// stability verdict (jeffcott_seed.toml: the Jeffcott rub branch of suite 4, with
// a stable large rub orbit and an unstable small one between 445 and 524.8 rad/s).
//
// For each chosen point (two stable on the large rub orbit, two unstable on the
// small one) rubtm starts from the point file (--seed) at the point's speed and
// runs P periods T = 2 pi / omega, with history rows at T / 64 so that row 64k is
// t = kT. With q_k = (x, y)(kT) and r the HB first-harmonic amplitude:
//   drift per period  d_k = |q_k - q_(k-1)| / r,   departure D_k = |q_k - q_0| / r.
// Stable (HB) points: every d_k below 1e-4 (tolerance), and the first harmonic of
// the last period within 1e-4 of HB's h1. Unstable points: the departure grows
// past 1e-2 (100x the stable tolerance) within P periods and the drift per period
// grows (its largest value at least 100 times its first).
// Plot: the HB branch with the seed points and the first harmonic of each
// transient's last period on top (seeds_over_hb.png), and each transient's history and orbit
// (*/plots/).

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "suite.hpp"

#ifndef RUB_LONG
#define RUB_LONG 0
#endif

namespace fs = std::filesystem;
using namespace rub::validation;

namespace {

constexpr double kClearance = 1e-4;
constexpr int kRowsPerPeriod = 64;

fs::path out_dir(const std::string& name) { return output_root() / "seeding" / name; }

struct Pick {
  size_t row;  // 0-based frf.csv data row; the point file is row + 1
  bool stable;
};

// The row nearest omega among rows with the given stability and h1 in [lo, hi].
size_t nearest(const Table& frf, double omega, bool stable, double lo, double hi) {
  size_t best = frf.rows();
  for (size_t i = 0; i < frf.rows(); ++i) {
    const double a = frf["disk.x:h1"][i];
    if ((frf["stable"][i] == 1.0) != stable || a < lo || a > hi) continue;
    if (best == frf.rows() ||
        std::abs(frf["omega"][i] - omega) < std::abs(frf["omega"][best] - omega))
      best = i;
  }
  return best;
}

// First-harmonic amplitude of column `name` over rows [from, from + n) (one period).
double first_harmonic(const Table& h, const std::string& name, size_t from, size_t n) {
  double a = 0.0, b = 0.0;
  for (size_t j = 0; j < n; ++j) {
    const double phase = 2.0 * std::numbers::pi * static_cast<double>(j) / static_cast<double>(n);
    a += h[name][from + j] * std::cos(phase);
    b += h[name][from + j] * std::sin(phase);
  }
  return 2.0 * std::hypot(a, b) / static_cast<double>(n);
}

}  // namespace

TEST_CASE("seeding: HB points seed rubtm; the transient agrees with HB's stability verdict") {
  const fs::path case_file = case_path("seeding", "jeffcott_seed.toml");
  // rubhb over 250..600 rad/s with point files: as in suite 4, through the fold of the
  // rub branch and the corner where the small rub orbit meets the free orbit.
  const fs::path hb = out_dir("hb");
  const int rc = run_rubhb({case_file.string(), "-o", hb.string()});
  const std::string status = json_text(hb / "summary.json", "status");
  MESSAGE("seeding: rubhb 250..600 rad/s: exit " << rc << ", " << status);
  REQUIRE(rc == 0);
  const Table frf = read_table(hb / "frf.csv");

  // Two stable points on the large rub orbit, two unstable on the small one (well inside
  // the branch: away from the fold at 524.8 and from grazing).
  std::vector<Pick> picks = {{nearest(frf, 480.0, true, 3e-4, 1.0), true},
                             {nearest(frf, 510.0, true, 3e-4, 1.0), true},
                             {nearest(frf, 490.0, false, 1.3 * kClearance, 3e-4), false},
                             {nearest(frf, 515.0, false, 1.3 * kClearance, 3e-4), false}};
  const int periods = RUB_LONG ? 80 : 40;
  std::vector<std::vector<double>> ends;    // omega, h1 of the last period of each transient
  std::vector<std::vector<double>> starts;  // omega, HB h1 of each seed point
  for (const Pick& p : picks) {
    REQUIRE(p.row < frf.rows());
    const double omega = frf["omega"][p.row], r = frf["disk.x:h1"][p.row];
    const double T = 2.0 * std::numbers::pi / omega;
    char file[32];
    std::snprintf(file, sizeof(file), "%04zu.toml", p.row + 1);
    const fs::path seed = hb / "points" / file;
    REQUIRE(fs::exists(seed));
    const std::string name = std::string(p.stable ? "stable_" : "unstable_") + file;
    const fs::path tm = out_dir(name.substr(0, name.size() - 5));
    REQUIRE(
        run_rubtm({case_file.string(), "-o", tm.string(), "--seed", seed.string(), "--set",
                   "speed.omega=" + num(omega), "--set", "timedomain.duration=" + num(periods * T),
                   "--set", "output.interval=" + num(T / kRowsPerPeriod)}) == 0);
    const Table h = read_table(tm / "history.csv");
    REQUIRE(h.rows() >= static_cast<size_t>(periods * kRowsPerPeriod));
    auto q = [&](int k) {
      const size_t i = static_cast<size_t>(k * kRowsPerPeriod);
      REQUIRE(h["t"][i] == doctest::Approx(k * T).epsilon(1e-9));
      return std::array<double, 2>{h["disk.x"][i], h["disk.y"][i]};
    };
    auto dist = [&](int i, int j) {
      const auto a = q(i), b = q(j);
      return std::hypot(a[0] - b[0], a[1] - b[1]) / r;
    };
    double drift_max = 0.0, departure_max = 0.0;
    for (int k = 1; k < periods; ++k) {
      drift_max = std::max(drift_max, dist(k, k - 1));
      departure_max = std::max(departure_max, dist(k, 0));
    }
    const int last = periods - 1;
    const double first_drift = dist(1, 0), last_drift = dist(last, last - 1);
    const size_t from = static_cast<size_t>((last - 1) * kRowsPerPeriod);
    const double h1 = first_harmonic(h, "disk.x", from, kRowsPerPeriod);
    ends.push_back({omega, h1});
    starts.push_back({omega, r});
    MESSAGE("seeding: point " << file << " omega " << omega << " rad/s, r " << r << ", HB "
                              << std::string(p.stable ? "stable" : "unstable")
                              << ": drift per period " << first_drift << " (first) .. "
                              << last_drift << " (last), max " << drift_max << "; departure max "
                              << departure_max << " over " << periods << " periods; last-period h1 "
                              << h1);
    if (p.stable) {
      const double err = std::abs(h1 - r) / r;
      MESSAGE("seeding: stable point " << file << ": max drift per period " << drift_max
                                       << " (tol 1e-4), h1 rel err vs HB " << err << " (tol 1e-4)");
      CHECK(drift_max < 1e-4);
      CHECK(err < 1e-4);
    } else {
      MESSAGE("seeding: unstable point " << file << ": departure " << departure_max
                                         << " (must exceed 1e-2), drift growth "
                                         << drift_max / first_drift << " (must exceed 100)");
      CHECK(departure_max > 1e-2);
      CHECK(drift_max > 100.0 * first_drift);
    }
    plot({tm.string(), "--title",
          "seeded from " + std::string(file) + (p.stable ? " (HB: stable)" : " (HB: unstable)")});
  }
  const fs::path csv = out_dir("seed_ends.csv");
  write_table(csv, {"omega", "disk.x:h1"}, ends);
  const fs::path csv_starts = out_dir("seed_starts.csv");
  write_table(csv_starts, {"omega", "disk.x:h1"}, starts);
  plot({"--overlay-frf", hb.string(), "--points", csv_starts.string(), "--points", csv.string(),
        "--channel", "disk.x", "--column", "h1", "--out", out_dir("seeds_over_hb.png").string(),
        "--title", "HB branch, seed points, first harmonic of each transient's last period"});
}
