// Cross-domain validation (issue 10 item 9(c); PHYSICS.md 11(g)): rubtm's worn
// profile frozen into rubhb. A Jeffcott rotor with three rigid blades at
// 280 rad/s cuts a 72-cell liner from rest for 0.3 s (frozen_liner.toml); its
// wear.csv (the end state) is then read back as a frozen liner by
//   rubtm: the transient continued on the frozen liner, from rest, 1.5 s (the
//          free decay e^(-15 t) is 3e-10 there), harmonics by a DFT over the
//          last 5 whole periods;
//   rubhb: one point at 280 rad/s, H = 12.
// Every harmonic of disk.x and disk.y agrees to 1e-3 of the channel's peak (the
// house standard for cross-domain suites), and so does the peak over the last
// period. Measured: see the README's validation table. Against the VIRGIN liner
// (no wear_file) rubhb's orbit differs by far more than the tolerance, so the
// agreement is the wear map's, not the clearance's.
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

constexpr double kOmega = 280.0;
constexpr int kHarmonics = 12, kDftPeriods = 5;
constexpr double kTolerance = 1e-3;  // of the channel's peak
const std::vector<std::string> kChannels = {"disk.x", "disk.y"};

}  // namespace

TEST_CASE("a worn liner frozen into rubhb: the HB steady state = the transient on the frozen liner") {
  const fs::path case_file = case_path("liner", "frozen_liner.toml");
  const fs::path worn = output_root() / "worn", tm = output_root() / "tm",
                 hb = output_root() / "hb", virgin = output_root() / "virgin";
  REQUIRE(run_rubtm({case_file.string(), "-o", worn.string()}) == 0);
  const fs::path wear = worn / "wear.csv";
  REQUIRE(fs::exists(wear));
  const std::vector<std::string> frozen = {"--set", "element.2.liner.frozen=true", "--set",
                                           "element.2.liner.wear_file=" + wear.string()};
  const double T = 2 * M_PI / kOmega;
  char interval[64];
  std::snprintf(interval, sizeof(interval), "output.interval=%.17g", T / 1024);
  std::vector<std::string> tm_args = {case_file.string(), "-o", tm.string(), "--set",
                                      "timedomain.duration=1.5", "--set", interval};
  tm_args.insert(tm_args.end(), frozen.begin(), frozen.end());
  REQUIRE(run_rubtm(tm_args) == 0);
  std::vector<std::string> hb_args = {case_file.string(), "-o", hb.string()};
  hb_args.insert(hb_args.end(), frozen.begin(), frozen.end());
  REQUIRE(run_rubhb(hb_args) == 0);
  REQUIRE(run_rubhb({case_file.string(), "-o", virgin.string()}) == 0);
  CHECK(json_text(hb / "summary.json", "status") == "ok");

  const Table frf = read_table(hb / "frf.csv"), free = read_table(virgin / "frf.csv");
  REQUIRE(frf.rows() == 1);
  const Table h = read_table(tm / "history.csv");
  std::vector<std::vector<double>> rows;
  for (int k = 0; k <= kHarmonics; ++k) rows.push_back({double(k)});
  std::vector<std::string> header = {"k"};
  for (const std::string& ch : kChannels) {
    const HarmonicGap g = harmonic_gap(h, frf, ch, kOmega, kDftPeriods, kHarmonics);
    REQUIRE(g.peak > 0.0);
    const double peak = g.peak, worst = g.worst;
    const int at = g.at;
    double virgin_gap = 0.0;  // rubtm against rubhb on the virgin liner, of the same peak
    for (int k = 0; k <= kHarmonics; ++k) {
      const double tm_k = g.tm[size_t(k)];
      virgin_gap = std::max(virgin_gap, std::abs(tm_k - free[ch + ":h" + std::to_string(k)][0]) / peak);
      rows[size_t(k)].push_back(std::abs(g.hb[size_t(k)]));
      rows[size_t(k)].push_back(std::abs(tm_k));
    }
    header.push_back(ch + ":hb");
    header.push_back(ch + ":tm");
    const double tm_peak = window_peak_abs(h["t"], h[ch], h["t"].back() - T);
    const double peak_gap = std::abs(tm_peak - peak) / peak;
    std::cout << "liner frozen: " << ch << " peak " << peak << " m; worst harmonic gap " << worst
              << " of the peak at h" << at << " (tol " << kTolerance << "); peak gap " << peak_gap
              << "; rubhb on the virgin liner: " << virgin_gap << " of the peak\n";
    CHECK(worst <= kTolerance);
    CHECK(peak_gap <= kTolerance);
    CHECK(virgin_gap >= 10 * kTolerance);
  }
  const fs::path csv = output_root() / "harmonics.csv";
  write_table(csv, header, rows);
  plot({"--harmonics", csv.string(), "--title",
        "Jeffcott rotor on a worn liner frozen into rubhb: H = 12 (line) vs rubtm (markers)",
        "--out", (output_root() / "liner_frozen_harmonics.png").string()});
}
