// Liner validation (issue 10 item 9(a); PHYSICS.md section 6): an advancing
// casing segment cut through an abradable liner reaches the steady state the
// section predicts. Three rigid blades on a stiff Jeffcott rotor turn at
// Omega = 200 rad/s under a segment (centred at 1 rad, 0.8 rad wide, 0.15 rad C1
// tapers) advancing at v = 1 mm/s (segment.toml). The liner keeps its datum on the
// casing, so each pass meets v T_pass of fresh material, T_pass = 2 pi/(N Omega):
//   per-pass cut  delta = v T_pass            (the blades' cut probe, peak per pass)
//   peak load     P = D^-1(v T_pass) = P0 + k_L v T_pass   (the force probe)
//   wear rate     dw/dt = v under the flat part (wear.csv, one snapshot per revolution)
// each measured over the last two revolutions (six passes) on the flat part
// (|phi - 1| < 0.2 rad: on the tapers a cell sees the casing's slope across its
// width), for two blade stiffnesses (the steady state does not depend on k_b).
// Tolerance 1 % (long variant: 1440 cells, 20 revolutions, 0.2 %): a per-revolution
// instead of a per-pass cut is a factor N = 3, the rate x Delta t reading of eq 8
// a factor 10^-3 (PHYSICS.md section 2), a wrong sign no cut at all.
// Plot: validation-out/<suite>/liner_segment.png (plot_liner.py segment).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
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
constexpr int kBlades = 3;
constexpr double kOmega = 200.0, kRate = 1e-3, kCentre = 1.0, kFlat = 0.2;
constexpr double kThreshold = 50.0, kCutStiffness = 1e7;  // the linear cut law D
constexpr int kCells = RUB_LONG ? 1440 : 720, kRevolutions = RUB_LONG ? 20 : 10;
constexpr double kTolerance = RUB_LONG ? 2e-3 : 1e-2;
const std::string kSuite = RUB_LONG ? "liner_segment_long" : "liner_segment";

// Unwrapped distance of a blade angle from the segment centre, in (-pi, pi].
double from_centre(double phi) { return std::remainder(phi - kCentre, 2 * kPi); }

struct Measured {
  double cut_worst = 0.0, load_worst = 0.0, rate_worst = 0.0;  // relative errors
  double cut = 0.0, load = 0.0, rate = 0.0;                    // at the worst
};

// One pass of blade k over the flat part: its peak load and peak cut.
struct Pass {
  double t = 0.0;
  int blade = 0;
  double load = 0.0, cut = 0.0;
};

Measured measure(const fs::path& out, double blade_stiffness, std::vector<Pass>* passes_out) {
  const double t_rev = 2 * kPi / kOmega, t_pass = t_rev / kBlades;
  const double cut = kRate * t_pass, load = kThreshold + kCutStiffness * cut;
  const Table h = read_table(out / "history.csv");
  const double t_end = h["t"].back(), t_from = t_end - 2 * t_rev;
  std::map<std::pair<long, int>, Pass> passes;
  for (int k = 1; k <= kBlades; ++k) {
    const std::string b = "element.1:blade" + std::to_string(k) + ".MC.";
    const auto &f = h[b + "force"], &c = h[b + "cut"];
    for (size_t i = 0; i < h.rows(); ++i) {
      const double phi = h["theta"][i] + 2 * kPi * (k - 1) / kBlades;
      if (std::abs(from_centre(phi)) >= kFlat) continue;
      const long rev = std::lround((phi - kCentre) / (2 * kPi));
      Pass& p = passes[{rev, k}];
      p.t = h["t"][i];
      p.blade = k;
      p.load = std::max(p.load, f[i]);
      p.cut = std::max(p.cut, c[i]);
    }
  }
  Measured m;
  int counted = 0;
  for (const auto& [key, p] : passes) {
    passes_out->push_back(p);
    if (p.t < t_from) continue;
    ++counted;
    const double ec = std::abs(p.cut / cut - 1.0), el = std::abs(p.load / load - 1.0);
    if (ec >= m.cut_worst) m.cut_worst = ec, m.cut = p.cut;
    if (el >= m.load_worst) m.load_worst = el, m.load = p.load;
  }
  CHECK(counted == 2 * kBlades);
  // Wear rate per flat cell between the snapshots two revolutions apart.
  const Table w = read_table(out / "wear.csv");
  std::map<double, std::map<int, double>> snaps;  // t -> cell -> wear (cells of the flat part)
  for (size_t i = 0; i < w.rows(); ++i)
    if (std::abs(from_centre(w["angle"][i])) < kFlat)
      snaps[w["t"][i]][static_cast<int>(w["cell"][i])] = w["wear"][i];
  REQUIRE(snaps.size() >= 3);
  auto last = std::prev(snaps.end());
  auto first = std::prev(last, 2);
  REQUIRE(std::abs(last->first - first->first - 2 * t_rev) < 1e-9);
  REQUIRE(last->second.size() > 10);
  for (const auto& [cell, wear] : last->second) {
    const double rate = (wear - first->second.at(cell)) / (last->first - first->first);
    const double e = std::abs(rate / kRate - 1.0);
    if (e >= m.rate_worst) m.rate_worst = e, m.rate = rate;
  }
  std::cout << kSuite << ": k_b " << blade_stiffness << " N/m, " << kCells
            << " cells: per-pass cut " << m.cut << " m (v T_pass " << cut << ", worst of "
            << counted << " passes " << m.cut_worst << "); peak load " << m.load << " N (D^-1(v T) "
            << load << ", worst " << m.load_worst << "); wear rate " << m.rate << " m/s (v "
            << kRate << ", worst of " << last->second.size() << " flat cells " << m.rate_worst
            << "); tolerance " << kTolerance << "\n";
  return m;
}

}  // namespace

TEST_CASE("an advancing segment reaches the section 6 steady state: cut v T, load D^-1(v T), rate v") {
  const fs::path case_file = case_path("liner_segment", "segment.toml");
  std::vector<std::string> common = {"--set", "timedomain.duration=" + num(kRevolutions * 2 * kPi / kOmega),
                                     "--set", "element.1.liner.cells=" + std::to_string(kCells)};
  if (RUB_LONG) common.insert(common.end(), {"--set", "timedomain.dt_max=1.0e-5"});
  std::vector<std::vector<Pass>> all;
  std::vector<fs::path> outs;
  for (double kb : {1e7, 4e6}) {
    const fs::path out = output_root() / ("kb" + std::to_string(static_cast<long>(kb)));
    std::vector<std::string> args = {case_file.string(), "-o", out.string()};
    args.insert(args.end(), common.begin(), common.end());
    args.insert(args.end(), {"--set", "element.1.blade_law.stiffness=" + num(kb)});
    REQUIRE(run_rubtm(args) == 0);
    CHECK(json_text(out / "summary.json", "status") == "ok");
    std::vector<Pass> passes;
    const Measured m = measure(out, kb, &passes);
    CHECK(m.cut_worst <= kTolerance);
    CHECK(m.load_worst <= kTolerance);
    CHECK(m.rate_worst <= kTolerance);
    all.push_back(passes);
    outs.push_back(out);
  }
  // The plot: per-pass peak load and cut of both runs against the closed forms,
  // and the wear under the segment's centre against v t.
  std::vector<std::vector<double>> rows;
  for (size_t r = 0; r < all.size(); ++r)
    for (const Pass& p : all[r])
      rows.push_back({double(r), p.t, double(p.blade), p.load, p.cut});
  const fs::path csv = output_root() / "passes.csv";
  write_table(csv, {"run", "t", "blade", "load", "cut"}, rows);
  const fs::path script = source_dir() / "validation" / "liner_segment" / "plot_liner.py";
  const double t_pass = 2 * kPi / (kBlades * kOmega);
  const std::string cmd = "/usr/bin/python3 '" + script.string() + "' segment '" + csv.string() +
                          "' '" + (outs[0] / "wear.csv").string() + "' " + num(kRate) + " " +
                          num(t_pass) + " " + num(kThreshold + kCutStiffness * kRate * t_pass) +
                          " '" + (output_root() / "liner_segment.png").string() + "' > /dev/null";
  if (std::system(cmd.c_str()) != 0) std::cout << kSuite << ": no plot (" << cmd << ")\n";
}
