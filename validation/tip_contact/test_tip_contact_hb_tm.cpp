// Cross-domain validation (issue 9 item 7): six reduced blades (the bladed_stage
// example model: two tip nodes per blade, LE/MC/TE contact points, lean 0.05,
// hade 0.05, regularised sliding friction 0.1) rub a two-lobed oval casing at a
// constant 15 Hz (oval_casing.toml). Both solvers run the same tip_contact
// element (rubhb through its sparse Jacobians):
//   rubhb: one point at the case's speed, H = 25, 512 samples (long: H = 50, 1024);
//   rubtm: from rest for 15 revolutions (dt_max = T / 2048; long: T / 4096 and
//          tolerance 1e-6 per unit step), the harmonics by a DFT over the last 5
//          whole periods.
// Every harmonic 0..25 of the blade tips (radial, tangential, axial) and of the
// rotor's axial motion agrees to 1e-3 of the channel's peak. Measured (worst
// harmonic per channel): 3.1e-5 .. 1.8e-4 (disk.z at h10); long 5.3e-6 ..
// 4.5e-5. The default's gap is HB's truncation: against the long rubtm run it
// stays 1.8e-4, at H = 50 it falls to 4.5e-5. The peak over the last period
// agrees to 1.8e-5 .. 1.4e-3 (long 6.1e-6 .. 3.6e-4): the radial b1le.x is
// impact-shaped and HB's max is that of a truncated series, so the peak is held
// to 3e-3 (long 1e-3). The rotor's lateral motion vanishes in both (six blades,
// two lobes: 2 is not +-1 modulo 6, so the blade loads cancel at the rotor);
// contacts per revolution settle at 36 (18 points, each twice per revolution).
// Run by rubhb with the lean or the hade of the other sign, without friction or
// with twice the stiffness, the worst gap against this rubtm run is 0.25 .. 1.2
// of a peak (measured), far beyond the tolerance.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "fourier.hpp"
#include "harmonic_gap.hpp"
#include "suite.hpp"

using namespace rub::validation;
namespace fs = std::filesystem;

namespace {

#ifndef RUB_LONG
#define RUB_LONG 0
#endif

constexpr double kHz = 15.0;
constexpr int kHarmonics = 25;  // compared (HB solves RUB_LONG ? 50 : 25)
constexpr int kPeriods = 15, kDftPeriods = 5;
constexpr double kTolerance = RUB_LONG ? 1e-4 : 1e-3;      // of the channel's peak
constexpr double kPeakTolerance = RUB_LONG ? 1e-3 : 3e-3;  // the peak over the last period
const std::vector<std::string> kChannels = {"disk.z", "b1le.x", "b1le.y", "b1le.z", "b1te.y",
                                            "b1te.z"};

}  // namespace

TEST_CASE("six reduced blades against an oval casing: rubhb harmonics = rubtm steady state") {
  const fs::path case_file = case_path("tip_contact", "oval_casing.toml");
  const fs::path hb = output_root() / "hb", tm = output_root() / "tm";
  const double w = 2 * M_PI * kHz, T = 1.0 / kHz;
  std::vector<std::string> hb_args = {case_file.string(), "-o", hb.string()};
  if (RUB_LONG)
    hb_args.insert(hb_args.end(), {"--set", "harmonic.harmonics=50", "--set", "harmonic.samples=1024"});
  REQUIRE(run_rubhb(hb_args) == 0);
  std::vector<std::string> tm_args = {case_file.string(), "-o", tm.string(), "--set",
                                      "timedomain.duration=" + num(kPeriods * T)};
  if (RUB_LONG)
    tm_args.insert(tm_args.end(), {"--set", "timedomain.dt_max=" + num(T / 4096), "--set",
                                   "timedomain.tolerance=1e-6", "--set",
                                   "timedomain.error_time=0.1"});
  // 1e-6 per unit step: the gaps of the former 1e-8 per step (worst 4.49e-5 harmonic,
  // 3.58e-4 peak) at its steps (98,350; was 97,987); 1e-5: 71,600 steps, gaps up to 1.5x
  REQUIRE(run_rubtm(tm_args) == 0);
  const Table frf = read_table(hb / "frf.csv");
  REQUIRE(frf.rows() == 1);
  CHECK(frf["omega"][0] == doctest::Approx(w).epsilon(1e-12));
  const Table h = read_table(tm / "history.csv");

  std::vector<std::vector<double>> rows;  // harmonic k, then hb and tm per channel
  for (int k = 0; k <= kHarmonics; ++k) rows.push_back({double(k)});
  std::vector<std::string> header = {"k"};
  for (const std::string& ch : kChannels) {
    const HarmonicGap g = harmonic_gap(h, frf, ch, w, kDftPeriods, kHarmonics);
    REQUIRE(g.peak > 0.0);
    const double peak = g.peak, worst = g.worst;
    const int at = g.at;
    for (int k = 0; k <= kHarmonics; ++k) {
      rows[size_t(k)].push_back(std::abs(g.hb[size_t(k)]));
      rows[size_t(k)].push_back(std::abs(g.tm[size_t(k)]));
    }
    header.push_back(ch + ":hb");
    header.push_back(ch + ":tm");
    // The peak over the last period, too.
    const double tm_peak = window_peak_abs(h["t"], h[ch], h["t"].back() - T);
    const double peak_gap = std::abs(tm_peak - peak) / peak;
    std::cout << "tip_contact: " << ch << " peak " << peak << " m; worst harmonic gap " << worst
              << " of the peak at h" << at << " (tol " << kTolerance << "); peak gap " << peak_gap
              << " (tol " << kPeakTolerance << ")\n";
    CHECK(worst <= kTolerance);
    CHECK(peak_gap <= kPeakTolerance);
  }
  // The rotor's lateral motion cancels (2 lobes, 6 blades) in both solvers.
  const double blade = frf["b1le.y:max"][0];
  CHECK(frf["disk.x:max"][0] <= 1e-9 * blade);
  CHECK(window_max_abs(h["t"], h["disk.x"], h["t"].back() - kDftPeriods * T) <= 1e-6 * blade);
  // Contacts per revolution settle at 36: 18 points, each twice per revolution.
  const Table contacts = read_table(tm / "contacts.csv");
  REQUIRE(contacts.rows() >= kPeriods);
  for (size_t r = kPeriods - kDftPeriods; r < kPeriods; ++r) {
    CHECK(contacts["contacts"][r] == 36.0);
    CHECK(contacts["points"][r] == 18.0);
  }
  const fs::path csv = output_root() / "harmonics.csv";
  write_table(csv, header, rows);
  plot({"--harmonics", csv.string(), "--title",
        std::string("six reduced blades, oval casing, 15 Hz: rubhb H = ") + (RUB_LONG ? "50" : "25") +
            " (line) vs rubtm (markers)", "--out",
        (output_root() / "tip_contact_harmonics.png").string()});
}
