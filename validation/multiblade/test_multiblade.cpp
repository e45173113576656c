// Validation suite 6: twelve blades (annular_snub) on a rigid casing with one high
// spot at low speed (multiblade.toml). Each blade knocks the spot once per
// revolution; between knocks the rotor rings freely, so the spectrum (rubtm's
// fft.csv) over a window between two knocks peaks at the model's natural
// frequencies, which the suite computes with rub::modal_analysis on the loaded
// model.
//
// Knock k (k = 0, 1, ...) is blade j = 1 - k (mod 12) reaching the spot angle a:
// t_k = (a + 2 pi k / 12) / Omega. The history's blade force probes must show
// exactly these contacts (one blade, within 5 ms of t_k) and none in the windows.
// Window k: [t_k + 20 ms, t_(k+1) - 12 ms] (about 0.23 s, a 4.35 Hz bin), Hann.
// Peak: the largest bin within 3 bins of the modal frequency, refined by the
// two-bin Hann interpolation (exact for a steady sinusoid): with rho = larger
// neighbour / peak, the offset is (2 rho - 1) / (1 + rho) bins towards that
// neighbour. Tolerance: 0.5 % of each modal frequency (a bin is 7 % of mode 1).
// Both modes are read from disk.x and from brg.x (mode 1 is mostly disk motion,
// mode 2 mostly bearing motion). Each peak must stand 10x above the spectrum at
// 1.5 times its frequency.
// Default: the gaps after knocks 0 and 1; long: the gaps after all twelve knocks of
// one revolution. Plots: fft.png and history.png of each run (window_<k>/plots/).

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "rub/cases/case.hpp"
#include "rub/model/modal.hpp"
#include "suite.hpp"

#ifndef RUB_LONG
#define RUB_LONG 0
#endif

namespace fs = std::filesystem;
using namespace rub::validation;

namespace {

// multiblade.toml
constexpr double kOmega = 2.0, kSpot = 0.1;
constexpr int kBlades = 12;

double knock_time(int k) { return (kSpot + 2.0 * std::numbers::pi * k / kBlades) / kOmega; }

struct Peak {
  double bin_hz, interpolated_hz, amplitude;
};

// The peak near f (within 3 bins), refined by the two-bin Hann interpolation.
Peak find_peak(const Table& fft, const std::string& channel, double f) {
  const auto& hz = fft["frequency_hz"];
  const auto& a = fft[channel];
  const double df = hz[1] - hz[0];
  size_t best = 0;
  for (size_t i = 1; i + 1 < hz.size(); ++i)
    if (std::abs(hz[i] - f) <= 3.0 * df && (best == 0 || a[i] > a[best])) best = i;
  REQUIRE(best > 0);
  const bool right = a[best + 1] > a[best - 1];
  const double rho = (right ? a[best + 1] : a[best - 1]) / a[best];
  const double offset = (2.0 * rho - 1.0) / (1.0 + rho);
  return {hz[best], hz[best] + (right ? offset : -offset) * df, a[best]};
}

double amplitude_at(const Table& fft, const std::string& channel, double f) {
  const auto& hz = fft["frequency_hz"];
  size_t best = 0;
  for (size_t i = 0; i < hz.size(); ++i)
    if (std::abs(hz[i] - f) < std::abs(hz[best] - f)) best = i;
  return fft[channel][best];
}

}  // namespace

TEST_CASE("multiblade: free response between knocks shows the modal frequencies") {
  const fs::path case_file = case_path("multiblade", "multiblade.toml");
  const rub::Case c = rub::load_case(case_file);
  const rub::Modes modes = rub::modal_analysis(*c.model);
  REQUIRE(modes.frequency_hz.size() == 4);
  // x and y are alike: the frequencies come in pairs.
  CHECK(modes.frequency_hz(1) == doctest::Approx(modes.frequency_hz(0)).epsilon(1e-10));
  CHECK(modes.frequency_hz(3) == doctest::Approx(modes.frequency_hz(2)).epsilon(1e-10));
  const std::vector<double> f_modal = {modes.frequency_hz(0), modes.frequency_hz(2)};
  MESSAGE("multiblade: modal frequencies " << f_modal[0] << " Hz, " << f_modal[1] << " Hz");

  const int windows = RUB_LONG ? kBlades : 2;
  for (int k = 0; k < windows; ++k) {
    const double start = knock_time(k) + 0.020, end = knock_time(k + 1) - 0.012;
    const fs::path out = output_root() / "multiblade" / ("window_" + std::to_string(k));
    REQUIRE(run_rubtm({case_file.string(), "-o", out.string(), "--set", "output.probes=true",
                       "--set", "timedomain.duration=" + num(end), "--set",
                       "output.fft_start=" + num(start), "--set", "output.fft_end=" + num(end)}) ==
            0);

    // Contacts: only the predicted knocks, one blade each, none inside the window.
    const Table h = read_table(out / "history.csv");
    int in_window = 0, stray = 0;
    std::vector<int> seen(static_cast<size_t>(k + 1), 0);
    for (size_t i = 0; i < h.rows(); ++i) {
      const double t = h["t"][i];
      for (int j = 1; j <= kBlades; ++j) {
        if (h["element.1:blade" + std::to_string(j) + ".force"][i] <= 0.0) continue;
        if (t >= start) ++in_window;
        bool expected = false;
        for (int m = 0; m <= k; ++m) {
          const int blade = ((1 - m) % kBlades + kBlades - 1) % kBlades + 1;
          if (blade == j && std::abs(t - knock_time(m)) < 0.005) expected = true, seen[m] = 1;
        }
        if (!expected) ++stray;
      }
    }
    CHECK(in_window == 0);
    CHECK(stray == 0);
    for (int m = 0; m <= k; ++m) CHECK(seen[static_cast<size_t>(m)] == 1);

    const Table fft = read_table(out / "fft.csv");
    const double df = fft["frequency_hz"][1] - fft["frequency_hz"][0];
    for (const std::string ch : {"disk.x", "brg.x"}) {
      for (double f : f_modal) {
        const Peak p = find_peak(fft, ch, f);
        const double err = std::abs(p.interpolated_hz - f) / f;
        MESSAGE("multiblade: window " << k << " [" << start << ", " << end << "] s, " << ch
                                      << ": peak " << p.interpolated_hz << " Hz (bin " << p.bin_hz
                                      << ", df " << df << ") vs modal " << f << " Hz, rel err "
                                      << err << " (tol 5e-3)");
        CHECK(err < 5e-3);
        CHECK(p.amplitude > 10.0 * amplitude_at(fft, ch, 1.5 * f));
      }
    }
    if (k < 2)
      plot({out.string(), "--channels",
            "disk.x,disk.y,brg.x,element.1:blade1.force,"
            "element.1:blade12.force",
            "--title", "12 blades, casing high spot: window after knock " + std::to_string(k),
            "--mark-hz", num(f_modal[0]) + "," + num(f_modal[1])});
  }
}
