// Liner validation (issue 10 item 9(b); the paper's Fig 20, PHYSICS.md section 9:
// lobes = response frequency / rotation frequency): a modal blade rubbing a liner
// at a speed where its first mode is k x the rotation frequency wears a k-lobe
// pattern. lobes.toml: one reduced blade (tip radial mode f1 = 100 Hz, 0.5 %
// damping) strikes a rigid high spot at 0 rad once per revolution and rings at
// f1; the liner, 10 um away, records the outward swings. The suite runs speed.hz
// = f1/k for k = 3, 4, 6 (long: 2, 3, 4, 5, 6, 8 on 720 cells at half the step)
// and counts the lobes of the final wear map by three stated rules:
//   (a) harmonic: the dominant harmonic m >= 1 of the map's DFT over the cells is
//       k, and every harmonic that is not a multiple of k is below 0.35 of it
//       (rub's own summary.json `lobes` is rule (a)'s m);
//   (b) count: the map's worn regions (circular runs of cells worn deeper than
//       10 % of the deepest) number k;
//   (c) phase: the kick is inward, so the tip swings out a quarter period after
//       each strike's quarter period, x ~ -sin(2 pi f1 t): region j's
//       wear-weighted centroid lies at (3/4 + j) 2 pi/k within 0.1 of the spacing
//       2 pi/k (an outward kick or a reversed rotation puts it half a spacing
//       off), and the deepest region is the first after the strike (damping).
// Control: at f1/f_rot = 4.5 the strikes do not add up, the tip never reaches
// the liner, nothing is removed (the lobes are the mode's, not the high spot's).
// Plot: validation-out/<suite>/liner_lobes.png (plot_liner.py lobes).
//
// The liner example's LE lobe count 11 (data/examples/liner_segment.toml,
// summary.json) is not such a pattern and not a bug: the LE track is worn in
// ~11 separate spots by secondary rubs of the six dynamic blades ringing after
// each pass through the segment, in a mix of their 103.1 and 125.3 Hz modes
// (the LE incursion's spectrum peaks at 110 Hz; 110 Hz / 10 Hz = 11), and the
// dominant harmonic of such a sparse map only reflects the spots' mean spacing
// (its runner-up, 14, is at 0.75 of it, and the count moves to 3 or 12 at 9 or
// 11 Hz). Rule (a)'s margin is what tells a lobe pattern from that.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "suite.hpp"

using namespace rub::validation;
namespace fs = std::filesystem;

#ifndef RUB_LONG
#define RUB_LONG 0
#endif

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kModeHz = 100.0;
constexpr int kCells = RUB_LONG ? 720 : 360;
constexpr double kMargin = 0.35, kRegionLevel = 0.1, kPhaseTolerance = 0.1;
const std::string kSuite = RUB_LONG ? "liner_lobes_long" : "liner_lobes";

struct Map {
  std::vector<double> angle, wear;
  double volume = 0.0;
  int summary_lobes = -1;
};

Map run(double ratio, const std::string& name) {
  const fs::path out = output_root() / name;
  std::vector<std::string> args = {case_path("liner_lobes", "lobes.toml").string(), "-o",
                                   out.string(), "--set", "speed.hz=" + num(kModeHz / ratio), "--set",
                                   "element.2.liner.cells=" + std::to_string(kCells)};
  if (RUB_LONG) args.insert(args.end(), {"--set", "timedomain.dt_max=1.0e-5"});
  REQUIRE(run_rubtm(args) == 0);
  CHECK(json_text(out / "summary.json", "status") == "ok");
  const Table w = read_table(out / "wear.csv");
  const double t_last = *std::max_element(w["t"].begin(), w["t"].end());
  Map m;
  for (size_t i = 0; i < w.rows(); ++i)
    if (w["t"][i] == t_last) m.angle.push_back(w["angle"][i]), m.wear.push_back(w["wear"][i]);
  REQUIRE(m.wear.size() == static_cast<size_t>(kCells));
  m.volume = json_number(out / "summary.json", "removed_volume_m3");
  return m;
}

// |DFT| of the map at harmonic n.
double harmonic(const std::vector<double>& w, int n) {
  std::complex<double> s = 0.0;
  for (size_t j = 0; j < w.size(); ++j)
    s += w[j] * std::polar(1.0, -2 * kPi * n * static_cast<double>(j) / static_cast<double>(w.size()));
  return std::abs(s);
}

struct Region {
  double centroid = 0.0, depth = 0.0;
};

// Circular runs of cells deeper than level * the deepest, in angle order from 0.
std::vector<Region> regions(const Map& m) {
  const size_t n = m.wear.size();
  const double deepest = *std::max_element(m.wear.begin(), m.wear.end());
  auto worn = [&](size_t j) { return m.wear[j % n] > kRegionLevel * deepest; };
  size_t start = 0;
  while (start < n && worn(start)) ++start;  // begin on an unworn cell
  std::vector<Region> out;
  if (start == n) return out;
  for (size_t j = start; j < start + n; ++j) {
    if (!worn(j)) continue;
    double sw = 0.0, sx = 0.0, sy = 0.0, depth = 0.0;
    for (; j < start + n && worn(j); ++j) {
      const double w = m.wear[j % n], a = m.angle[j % n];
      sw += w, sx += w * std::cos(a), sy += w * std::sin(a), depth = std::max(depth, w);
    }
    double c = std::atan2(sy / sw, sx / sw);
    if (c < 0.0) c += 2 * kPi;
    out.push_back({c, depth});
  }
  std::sort(out.begin(), out.end(), [](const Region& a, const Region& b) { return a.centroid < b.centroid; });
  return out;
}

}  // namespace

TEST_CASE("a modal blade at mode 1 = k x rotation wears k lobes; off resonance it wears none") {
  const std::vector<int> orders = RUB_LONG ? std::vector<int>{2, 3, 4, 5, 6, 8}
                                           : std::vector<int>{3, 4, 6};
  std::vector<std::string> plots;
  double volume_ref = 0.0;
  for (int k : orders) {
    CAPTURE(k);
    std::string name = "k";  // (not "k" + to_string: GCC 12 warns -Wrestrict on it)
    name += std::to_string(k);
    const Map m = run(k, name);
    volume_ref = std::max(volume_ref, m.volume);
    // (a) harmonic rule.
    int dominant = 0;
    double top = 0.0, other = 0.0;
    std::vector<double> amp(static_cast<size_t>(kCells / 4) + 1, 0.0);
    for (int n = 1; n <= kCells / 4; ++n) {
      amp[size_t(n)] = harmonic(m.wear, n);
      if (amp[size_t(n)] > top) top = amp[size_t(n)], dominant = n;
    }
    for (int n = 1; n <= kCells / 4; ++n)
      if (n % k != 0) other = std::max(other, amp[size_t(n)]);
    const double summary_lobes = json_number(output_root() / name / "summary.json", "lobes");
    // (b) count rule, (c) phase rule.
    const std::vector<Region> r = regions(m);
    const double spacing = 2 * kPi / k;
    double phase_worst = 0.0;
    size_t deepest = 0;
    for (size_t j = 0; j < r.size(); ++j) {
      const double predicted = (0.75 + static_cast<double>(j)) * spacing;
      phase_worst = std::max(phase_worst, std::abs(std::remainder(r[j].centroid - predicted, 2 * kPi)) / spacing);
      if (r[j].depth > r[deepest].depth) deepest = j;
    }
    std::cout << kSuite << ": k = " << k << " (" << kModeHz / k << " Hz, " << kCells
              << " cells): dominant harmonic " << dominant << " (summary lobes " << summary_lobes
              << "), largest other-than-multiple harmonic " << other / top << " of it (rule < "
              << kMargin << "); " << r.size() << " worn regions; worst centroid offset "
              << phase_worst << " of the spacing (tol " << kPhaseTolerance
              << "); deepest region " << deepest << "; removed " << m.volume << " m^3\n";
    CHECK(dominant == k);
    CHECK(summary_lobes == k);
    CHECK(other < kMargin * top);
    CHECK(r.size() == static_cast<size_t>(k));
    CHECK(phase_worst < kPhaseTolerance);
    CHECK(deepest == 0);
    plots.push_back((output_root() / name / "wear.csv").string() + ":f1 = " + std::to_string(k) +
                    " x rotation (" + std::to_string(static_cast<int>(std::lround(kModeHz / k))) +
                    " Hz)");
  }
  // Control: off resonance the strikes do not build up and the liner is untouched.
  const Map off = run(4.5, "k4.5");
  std::cout << kSuite << ": control f1/f_rot = 4.5: removed " << off.volume
            << " m^3 (the resonant runs: up to " << volume_ref << ")\n";
  CHECK(off.volume <= 1e-3 * volume_ref);
  CHECK(volume_ref > 0.0);

  const fs::path script = source_dir() / "validation" / "liner_segment" / "plot_liner.py";
  std::string cmd = "/usr/bin/python3 '" + script.string() + "' lobes '" +
                    (output_root() / "liner_lobes.png").string() +
                    "' 'A modal blade (f1 = 100 Hz) striking a high spot: final wear maps'";
  for (const std::string& p : plots) cmd += " '" + p + "'";
  cmd += " > /dev/null";
  if (std::system(cmd.c_str()) != 0) std::cout << kSuite << ": no plot (" << cmd << ")\n";
}
