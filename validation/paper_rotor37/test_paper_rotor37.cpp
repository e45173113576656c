// The NASA rotor 37 blade/casing rubbing benchmark (issue 12 item 4;
// data/paper/paper_rotor37.toml): the reduced rotor 37 blade clamped at its root, a
// rigid two-lobe casing, 1344 rad/s from rest, friction 0.15, 0.5 % modal damping,
// 50 revolutions. rubtm: the tip displacement history, its spectrum (the harmonics of
// the rotation over the last revolutions and fft.csv over the whole run), the contact
// forces and contacts per revolution; rubhb (H = 20, 512 samples): one point at 1344
// rad/s and a continuation 1334 -> 1354 rad/s; agreement of rubtm's last revolutions
// with the rubhb point, harmonic by harmonic.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <tuple>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "fourier.hpp"
#include "harmonic_gap.hpp"
#include "suite.hpp"

using namespace rub::validation;
namespace fs = std::filesystem;

namespace {

constexpr double kOmega = 1344.0;
constexpr int kRevolutions = 50, kLast = 10, kHarmonics = 20, kRows = 512;
const std::vector<std::string> kChannels = {"188.x", "188.y", "188.z", "267.x", "267.y", "267.z", "200.x", "200.y"};
const std::vector<std::string> kForces = {"element.1:blade1.n188.force", "element.1:blade1.n200.force",
                                          "element.2:blade1.n267.force"};

fs::path case_file() { return source_dir() / "data" / "paper" / "paper_rotor37.toml"; }

// rubtm from rest, rows T / 512 apart (whole periods for the DFT); run once per suite.
// The transient runs without numerical damping (rho_inf = 1) and with dt_max = 2e-6 s: the
// case's generalized-alpha at rho_inf 0.8 and dt_max 2e-5 damps and detunes the h12 response
// (12 x rotation = 2567 Hz, next to mode 6, 0.5 % modal damping), so rubtm's h12 came out
// 13 % below rubhb's (5.8 % of the peak). Measured, worst harmonic gap over the 8 channels:
// case settings 5.8e-2 (49,895 steps); rho_inf 1 1.4e-2 (80,193); rho_inf 1, dt_max 2e-6
// 3.8e-3 (117,202); HB truncation is not it (H = 40 moves h12 by 0.1 %).
// Run once per process (both test cases read it), never reused from an earlier run: a
// folder left by a run with other settings would be compared as if it were this one.
fs::path transient() {
  static bool done = false;
  const fs::path out = output_root() / "tm";
  if (!done) {
    fs::remove_all(out);
    const double T = 2 * std::numbers::pi / kOmega;
    REQUIRE(run_rubtm({case_file().string(), "-o", out.string(), "--set",
                       "output.interval=" + num(T / kRows), "--set",
                       "timedomain.duration=" + num(kRevolutions * T), "--set", "timedomain.rho_inf=1.0", "--set",
                       "timedomain.dt_max=2.0e-6"}) == 0);
    done = true;
  }
  return out;
}

}  // namespace

TEST_CASE("rotor 37 benchmark: 50 revolutions from rest on the two-lobe casing") {
  const fs::path tm = transient();
  const Table h = read_table(tm / "history.csv");
  const double T = 2 * std::numbers::pi / kOmega, w = kOmega;
  const auto& t = h["t"];
  REQUIRE(t.back() > (kRevolutions - 0.01) * T);
  // Displacement history: the largest tip motion over the run and over the last revolutions.
  for (const std::string& ch : kChannels)
    std::cout << "paper_rotor37: " << ch << " largest |u| " << window_max_abs(t, h[ch], 0.0) << " m, over the last "
              << kLast << " revolutions " << window_max_abs(t, h[ch], t.back() - kLast * T) << " m\n";
  // Spectrum of the settled response: the two lobes give a period of half a revolution,
  // so only even harmonics of the rotation; the odd ones measure what is left of the
  // start from rest (and of any other motion).
  for (const std::string& ch : {std::string("188.x"), std::string("188.y"), std::string("267.y")}) {
    const auto c = whole_period_harmonics(t, h[ch], w, kLast, kHarmonics);
    double even = 0.0, odd = 0.0;
    int top = 0;
    for (int k = 1; k <= kHarmonics; ++k) {
      (k % 2 ? odd : even) += std::norm(c[size_t(k)]);
      if (std::abs(c[size_t(k)]) > std::abs(c[size_t(top)]) || top == 0) top = k;
    }
    std::cout << "paper_rotor37: " << ch << " harmonics over the last " << kLast << " revolutions: largest h" << top
              << " (" << std::abs(c[size_t(top)]) << " m), h2 " << std::abs(c[2]) << ", h4 " << std::abs(c[4])
              << ", h6 " << std::abs(c[6]) << "; odd / even RMS " << std::sqrt(odd / even) << "\n";
    CHECK(top % 2 == 0);
    CHECK(std::sqrt(odd / even) < 0.05);
  }
  // fft.csv over the whole run: the largest peaks.
  const Table f = read_table(tm / "fft.csv");
  {
    const auto &hz = f["frequency_hz"], &a = f["188.y"];
    std::vector<std::pair<double, double>> peaks;
    for (size_t j = 1; j + 1 < hz.size(); ++j)
      if (a[j] > a[j - 1] && a[j] >= a[j + 1]) peaks.push_back({a[j], hz[j]});
    std::sort(peaks.rbegin(), peaks.rend());
    std::cout << "paper_rotor37: fft.csv (whole run) 188.y peaks:";
    for (size_t j = 0; j < std::min<size_t>(5, peaks.size()); ++j)
      std::cout << " " << peaks[j].second << " Hz (" << peaks[j].first << " m)";
    std::cout << "; 2 x rotation = " << 2 * kOmega / (2 * std::numbers::pi) << " Hz\n";
    REQUIRE(!peaks.empty());
    // The largest peak is an even harmonic of the rotation (within the FFT's bin).
    const double frot = kOmega / (2 * std::numbers::pi), bin = hz[1] - hz[0];
    const double k = peaks[0].second / frot;
    CHECK(std::abs(k - 2 * std::round(k / 2)) * frot <= 1.5 * bin);
  }
  // Contact forces per revolution: the peak normal force of three tip nodes.
  std::vector<std::vector<double>> rows;
  for (int r = 0; r < kRevolutions; ++r) {
    std::vector<double> row = {double(r + 1)};
    for (const std::string& ch : kForces) {
      double m = 0.0;
      for (size_t j = 0; j < t.size(); ++j)
        if (t[j] >= r * T && t[j] < (r + 1) * T) m = std::max(m, h[ch][j]);
      row.push_back(m);
    }
    rows.push_back(row);
  }
  write_table(output_root() / "forces_per_revolution.csv", {"revolution", "n188", "n200", "n267"}, rows);
  std::cout << "paper_rotor37: peak contact force per revolution (N), n188 / n200 / n267: rev 1 " << rows[0][1] << " / "
            << rows[0][2] << " / " << rows[0][3] << "; rev 50 " << rows.back()[1] << " / " << rows.back()[2] << " / "
            << rows.back()[3] << "\n";
  // Settled: the last revolutions' peak forces agree to 2 %.
  for (size_t c = 1; c <= 3; ++c) {
    CHECK(rows.back()[c] > 0.0);
    CHECK(std::abs(rows.back()[c] - rows[rows.size() - 2][c]) <= 0.02 * rows.back()[c]);
  }
  const Table contacts = read_table(tm / "contacts.csv");
  REQUIRE(contacts.rows() >= size_t(kRevolutions));
  std::cout << "paper_rotor37: contacts per revolution: first " << contacts["contacts"][0] << ", last "
            << contacts["contacts"][contacts.rows() - 1] << " (" << contacts["points"][contacts.rows() - 1]
            << " of 16 points in contact)\n";
  for (size_t r = contacts.rows() - kLast; r < contacts.rows(); ++r)
    CHECK(contacts["contacts"][r] == contacts["contacts"][contacts.rows() - 1]);
  plot({tm.string(), "--out", (output_root() / "plots").string(), "--title", "rotor 37 benchmark, 1344 rad/s"});
}

TEST_CASE("rotor 37 benchmark: rubhb at 1344 rad/s = rubtm's settled revolutions; continuation around it") {
  const fs::path tm = transient(), hb = output_root() / "hb", cont = output_root() / "hb_continuation";
  REQUIRE(run_rubhb({case_file().string(), "-o", hb.string(), "--set", "harmonic.stability=\"none\"", "--set",
                     "harmonic.samples=512"}) == 0);
  const Table frf = read_table(hb / "frf.csv");
  REQUIRE(frf.rows() == 1);
  const Table h = read_table(tm / "history.csv");
  double worst_all = 0.0;
  for (const std::string& ch : kChannels) {
    const HarmonicGap g = harmonic_gap(h, frf, ch, kOmega, kLast, kHarmonics);
    REQUIRE(g.peak > 0.0);
    const double peak = g.peak, worst = g.worst;
    const int at = g.at;
    worst_all = std::max(worst_all, worst);
    std::cout << "paper_rotor37: " << ch << " HB peak " << peak << " m; worst harmonic gap rubtm (last " << kLast
              << " of 50 revolutions) vs rubhb " << worst << " of the peak at h" << at << "\n";
    CHECK(worst <= 1e-2);  // measured 0.09 .. 0.38 %, worst at h12 (see transient())
  }
  std::cout << "paper_rotor37: worst over the channels " << worst_all << " of the peak\n";
  // Continuation 1334 -> 1354 rad/s (the transient's point drawn on top).
  REQUIRE(run_rubhb({case_file().string(), "-o", cont.string(), "--set", "harmonic.stability=\"none\"", "--set",
                     "harmonic.samples=512", "--set", "harmonic.from_omega=1334.0", "--set",
                     "harmonic.to_omega=1354.0", "--set", "harmonic.step=2.0", "--set",
                     "harmonic.max_step=4.0", "--set", "harmonic.max_points=60"}) == 0);
  const Table curve = read_table(cont / "frf.csv");
  REQUIRE(curve.rows() > 3);
  CHECK(curve["omega"].front() == doctest::Approx(1334.0));
  CHECK(curve["omega"].back() == doctest::Approx(1354.0));
  // The curve passes through the single point: the nearest continuation point's h2 of
  // 188.y against the point's, within the change of h2 between neighbours.
  size_t near = 0;
  for (size_t j = 0; j < curve.rows(); ++j)
    if (std::abs(curve["omega"][j] - kOmega) < std::abs(curve["omega"][near] - kOmega)) near = j;
  std::cout << "paper_rotor37: continuation " << curve.rows() << " points; nearest to 1344: " << curve["omega"][near]
            << " rad/s, 188.y h2 " << curve["188.y:h2"][near] << " m (point: " << frf["188.y:h2"][0] << " m)\n";
  CHECK(std::abs(curve["188.y:h2"][near] - frf["188.y:h2"][0]) <= 0.05 * frf["188.y:h2"][0]);
  const auto c = whole_period_harmonics(h["t"], h["188.y"], kOmega, kLast, kHarmonics);
  write_table(output_root() / "tm_points.csv", {"omega", "188.y:h2"}, {{kOmega, std::abs(c[2])}});
  plot({"--overlay-frf", cont.string(), "--points", (output_root() / "tm_points.csv").string(), "--channel", "188.y",
        "--column", "h2", "--title", "rotor 37: rubhb H = 20 (line), rubtm 50 revolutions (marker)", "--out",
        (output_root() / "rotor37_hb_tm.png").string()});
}

TEST_CASE("the mirrored rotor 37 model is data/models/rotor37 seen in the y mirror") {
  // data/paper/rotor37_mirrored/{M,K,K1}.mtx = S A S, S = -1 on the y DOFs (mirror.py):
  // entry by entry, the same magnitude, the sign flipped where one index is a y DOF.
  const fs::path a = source_dir() / "data" / "models" / "rotor37", b = source_dir() / "data" / "paper" / "rotor37_mirrored";
  std::vector<bool> y(1, false);
  {
    std::ifstream d(a / "dofs.csv");
    std::string line;
    std::getline(d, line);
    while (std::getline(d, line)) y.push_back(line.find(",y,") != std::string::npos);
  }
  REQUIRE(y.size() == 99);
  for (const char* name : {"M.mtx", "K.mtx", "K1.mtx"}) {
    auto entries = [](const fs::path& f) {
      std::ifstream in(f);
      std::string line;
      std::vector<std::tuple<int, int, double>> e;
      bool size = false;
      while (std::getline(in, line)) {
        if (line.empty() || line[0] == '%') continue;
        if (!size) {
          size = true;
          continue;
        }
        std::istringstream s(line);
        int i, j;
        double v;
        s >> i >> j >> v;
        e.emplace_back(i, j, v);
      }
      return e;
    };
    const auto ea = entries(a / name), eb = entries(b / name);
    INFO(name);
    REQUIRE(ea.size() == eb.size());
    REQUIRE(!ea.empty());
    size_t flipped = 0;
    for (size_t k = 0; k < ea.size(); ++k) {
      const auto [i, j, v] = ea[k];
      const auto [i2, j2, v2] = eb[k];
      REQUIRE(i == i2);
      REQUIRE(j == j2);
      const bool flip = y[size_t(i)] != y[size_t(j)];
      flipped += flip && v != 0.0;
      CHECK(v2 == (flip ? -v : v));
    }
    CHECK(flipped > 0);
  }
}
