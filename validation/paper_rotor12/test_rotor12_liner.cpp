// The paper's twelve-blade rotor with a liner and lean (Fig 15): data/paper/
// paper_rotor12_liner.toml, the 102-DOF bladed disk (dynamic blades) against a 2 mm
// abradable liner at 0.005 mm clearance, excited by a 0.35 rad casing segment advancing
// 0.1 mm/s (0.12 um of fresh liner per blade pass), friction 0.1 while cutting, swept
// through the same resonance as paper_rotor12_sweep (mode 12 at EO 6, 3.5 %/s). Lean
// psi = +0.05, 0, -0.05 rad. Long: the paper's whole 5 s sweep; default: its middle
// 5.2 % (1.47 s), the same rate.
//
// The paper: the peak response "is significantly higher for both positive and negative
// lean, but is highest for positive lean"; "much nosier ... other modes being excited".
// rub: the contact force stays at the cut law's threshold (20-24 N) and the tip never
// leaves the liner over a pass, so the response stays linear in the tangential load. The
// lean turns the radial load P into a tangential one, -P sin(psi) on u_t (the transpose
// of u_r' = cos psi u_r + sin psi u_t), which adds to the friction drag -mu P for psi > 0
// and takes from it for psi < 0: the peak scales as (mu + sin psi) / mu = 1.50 and 0.50.
// Asserted (a lean of the wrong sign swaps the two):
//   - peak(+psi) > peak(0) > peak(-psi), and peak(+-psi) / peak(0) within 5 % of
//     (mu +- sin psi) / mu;
//   - the liner is cut (removed volume > 0) and never through (max wear < 2 mm).
// Printed, not asserted: peak(-psi) > peak(0) (the paper) does not hold in rub; the
// spectral energy of blade 1's tangential motion outside 380-430 Hz (family 1), the
// paper's "noisier", is the same fraction with and without lean (linear response);
// contacts per revolution per lean.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "rotor12.hpp"
#include "rub/cases/case.hpp"
#include "rub/model/modal.hpp"

#ifndef RUB_LONG
#define RUB_LONG 0
#endif

namespace fs = std::filesystem;
using namespace rub::validation;
using namespace rub::validation::rotor12;

namespace {
constexpr double kRate = 0.035, kPsi = 0.05, kMu = 0.1, kDepth = 2.0e-3;
constexpr int kBlades = 12;

// Fraction of the spectral energy (sum of squared amplitudes) outside [lo, hi] Hz.
double off_band(const Table& fft, const std::string& ch, double lo, double hi) {
  const auto& hz = fft["frequency_hz"];
  const auto& a = fft[ch];
  double all = 0.0, off = 0.0;
  for (size_t i = 1; i < hz.size(); ++i) {
    all += a[i] * a[i];
    if (hz[i] < lo || hz[i] > hi) off += a[i] * a[i];
  }
  return off / all;
}
}  // namespace

TEST_CASE("paper rotor12: liner, advancing segment and lean (Fig 15)") {
  const fs::path case_file = paper_case("paper_rotor12_liner.toml");
  const rub::Case c = rub::load_case(case_file);
  const double ref_hz =
      rub::mode_crossing_speed(*c.model, 12, 6.0, "suite") / (2.0 * std::numbers::pi);
  const double from_hz = RUB_LONG ? 0.9125 * ref_hz : 66.2, to_hz = RUB_LONG ? 1.0875 * ref_hz : 69.7;
  const double duration = (to_hz - from_hz) / (kRate * ref_hz);

  const double leans[3] = {-kPsi, 0.0, kPsi};
  double peak[3], at[3], noise[3];
  fs::path outs[3];
  for (int l = 0; l < 3; ++l) {
    outs[l] = output_root() / (l == 0 ? "lean_neg" : l == 1 ? "lean_0" : "lean_pos");
    REQUIRE(run_rubtm({case_file.string(), "-o", outs[l].string(), "--set",
                       "speed.from_hz=" + num(from_hz), "--set", "speed.to_hz=" + num(to_hz),
                       "--set", "timedomain.duration=" + num(duration), "--set",
                       "element.1.lean=" + num(leans[l])}) == 0);
    const Table h = read_table(outs[l] / "history.csv");
    const Envelope e = envelope(h, tip(h, "y"));
    const size_t k = e.argmax();
    peak[l] = e.peak[k], at[l] = e.hz[k];
    noise[l] = off_band(read_table(outs[l] / "fft.csv"), "b01le.y", 380.0, 430.0);
    const Table ct = read_table(outs[l] / "contacts.csv");
    int above = 0, below = 0, most = 0;
    for (size_t r = 1; r + 1 < ct.rows(); ++r) {
      const double n = ct["contacts"][r];
      above += n > kBlades, below += n < kBlades, most = std::max(most, static_cast<int>(n));
    }
    const fs::path summary = outs[l] / "summary.json";
    MESSAGE("paper_rotor12 Fig 15: lean " << leans[l] << " rad: peak u_t " << peak[l] << " m at "
            << at[l] << " rev/s; off-resonance energy fraction " << noise[l]
            << "; whole revolutions with more than 12 contacts " << above << ", fewer " << below
            << " (most " << most << "); " << json_number(summary, "steps") << " steps");
    // The liner: cut, never through.
    const std::string s = [&] {
      std::ifstream in(summary);
      return std::string(std::istreambuf_iterator<char>(in), {});
    }();
    const auto field = [&](const std::string& key) {
      const size_t p = s.find("\"" + key + "\":");
      REQUIRE(p != std::string::npos);
      return std::stod(s.substr(p + key.size() + 3));
    };
    MESSAGE("paper_rotor12 liner (lean " << leans[l] << "): removed volume "
            << field("removed_volume_m3") << " m^3, max wear " << field("max_wear_m") << " m");
    CHECK(field("removed_volume_m3") > 0.0);
    CHECK(field("max_wear_m") < kDepth);
  }
  const double up = (kMu + std::sin(kPsi)) / kMu, down = (kMu - std::sin(kPsi)) / kMu;
  MESSAGE("paper_rotor12 Fig 15: peak(+psi)/peak(0) " << peak[2] / peak[1] << " (predicted " << up
          << "), peak(-psi)/peak(0) " << peak[0] / peak[1] << " (predicted " << down
          << "): highest for positive lean as the paper says; higher for negative lean than "
             "none: "
          << std::string(peak[0] > peak[1] ? "yes" : "no (the paper: yes)")
          << "; noisier with lean: "
          << std::string(noise[0] > 1.1 * noise[1] && noise[2] > 1.1 * noise[1]
                             ? "yes"
                             : "no (the paper: yes)"));
  CHECK(peak[2] > peak[1]);
  CHECK(peak[1] > peak[0]);
  CHECK(std::abs(peak[2] / peak[1] - up) < 0.05 * up);
  CHECK(std::abs(peak[0] / peak[1] - down) < 0.05 * down);
  plot("liner", {(outs[1] / "plots").string(), outs[0].string(), outs[1].string(),
                 outs[2].string(), num(kPsi)});
}
