// wear.csv and the liner part of summary.json through the transient job (issue 10
// items 5, 7, 8; PHYSICS.md sections 2, 6, 8): a rotor (x, y) carrying three
// rigid blades of one contact point that cut an abradable liner on an advancing
// casing segment (the steady state of section 6), run by the marcher. Checked:
// the header and the snapshots, volume conservation between wear.csv and
// summary.json, the wear under the segment following the casing's advance, the
// lobe count, step invariance of the wear through the solver (fixed steps h and
// h/2) with the literal "rate x Delta t" reading failing it, and an interrupted
// and restarted run writing wear.csv and summary.json's liner figures bit for bit.
//
// The stage element is built here in code (rub::TipContact with a rub::LinerLaw)
// and appended to a case loaded from text; the case keys that build the same
// element from a case file are tested in tests/elements/test_liner_case.cpp.
#include <doctest/doctest.h>

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "rub/cases/case.hpp"
#include "rub/cases/transient_job.hpp"
#include "rub/elements/blade_law.hpp"
#include "rub/elements/liner_law.hpp"
#include "rub/elements/tip_contact.hpp"
#include "wear_writer.hpp"
#include "scratch.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kOmega = 200.0;      // rad/s
constexpr int kBlades = 3, kCells = 720;
constexpr double kRadius = 0.3, kClearance = 5e-6, kWidth = 0.01, kDensity = 1500.0;
constexpr double kAdvance = 1e-3;     // m/s, the segment's advance rate
constexpr double kBlade = 1e8;        // N/m, blade radial stiffness
constexpr double kThreshold = 50.0, kCut = 1e7;  // cut law P0 (N), k_L (N/m)
constexpr double kSegment = 1.0;      // rad, the segment's centre

fs::path scratch(const std::string& name) {
  return rub::test::scratch_dir("rub_test_wear_", name);
}

std::string case_text(double duration, double dt, const std::string& output_extra) {
  std::ostringstream s;
  s.precision(17);
  s << "title = \"liner on an advancing segment\"\n"
    << "[model]\nmass = [[10.0, 0.0], [0.0, 10.0]]\nstiffness = [[1.0e10, 0.0], [0.0, 1.0e10]]\n"
    << "dofs = [\"disk.x\", \"disk.y\"]\n"
    << "[speed]\nomega = " << kOmega << "\n"
    << "[timedomain]\nduration = " << duration << "\ndt_max = " << dt << "\nadaptive = false\n"
    << "[output]\ninterval = " << duration / 50 << "\n"
    << output_extra;
  return s.str();
}

// Rotor rows 0 (x), 1 (y); three rigid blades, one point "MC"; a segment
// advancing at kAdvance; the liner with a linear cut law of stiffness `cut`.
std::unique_ptr<rub::TipContact> stage(double cut = kCut) {
  rub::LinerTrackParams t;
  t.name = "MC";
  t.cells = kCells;
  t.blades = kBlades;
  t.depth = 2e-3;
  t.radius = kRadius + kClearance;
  t.width = kWidth;
  t.density = kDensity;
  t.friction_wear = 0.15;
  t.friction_casing = 0.3;
  t.cut = rub::CutLaw::linear(kThreshold, cut);
  rub::WipeoutParams w;
  w.density = kDensity;
  w.width = kWidth;
  rub::LinerLawParams l;
  l.blade = std::make_shared<rub::LinearPenaltyLaw>(kBlade);
  l.blades = kBlades;
  l.points = 1;
  l.tracks = {t};
  l.wipeout = {w};
  l.where = "[element 1]";

  rub::TipContactParams p;
  p.blades = kBlades;
  p.points = {{.name = "MC", .angle = 0.0, .axial = 0.0, .radius = kRadius}};
  p.clearance = kClearance;
  rub::RotorRows r;
  r.x = 0;
  r.y = 1;
  p.rotor = r;
  rub::CasingProfileParams seg;
  seg.kind = rub::ProfileKind::segment;
  seg.angle = kSegment;
  seg.width = 0.8;
  seg.taper = 0.15;
  seg.has_rate = true;
  seg.rate = kAdvance;
  p.profiles = {seg};
  p.law = std::make_shared<rub::LinerLaw>(l);
  p.where = "[element 1]";
  return std::make_unique<rub::TipContact>(p);
}

rub::Case load(const fs::path& dir, const std::string& text, double cut = kCut) {
  rub::LoadOptions o;
  o.purpose = rub::CasePurpose::transient;
  o.output_dir = dir / "out";
  std::ofstream(dir / "case.toml") << text;
  rub::Case c = rub::load_case(dir / "case.toml", o);
  c.elements.push_back(stage(cut));
  c.element_types.push_back("tip_contact");
  return c;
}

using rub::test::slurp;

struct WearRow {
  double t, angle, wear;
  int element, cell;
  std::string track;
};

std::vector<WearRow> read_wear(const fs::path& p, std::string* header) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  *header = line;
  std::vector<WearRow> rows;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string f[6];
    for (auto& x : f) std::getline(s, x, ',');
    rows.push_back({std::stod(f[0]), std::stod(f[4]), std::stod(f[5]), std::stoi(f[1]),
                    std::stoi(f[3]), f[2]});
  }
  return rows;
}

// The rows of the snapshot at time t, by cell.
std::vector<double> snapshot(const std::vector<WearRow>& rows, double t) {
  std::vector<double> map(kCells, -1.0);
  for (const WearRow& r : rows)
    if (std::abs(r.t - t) <= 1e-12) map[static_cast<size_t>(r.cell)] = r.wear;
  return map;
}

double json_number(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": ");
  REQUIRE(at != std::string::npos);
  return std::stod(json.substr(at + key.size() + 4));
}

double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double diff = 0.0, top = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    diff = std::max(diff, std::abs(a[i] - b[i]));
    top = std::max(top, std::abs(a[i]));
  }
  return diff / top;
}

const double kRevolution = kTwoPi / kOmega;
const double kTransit = kTwoPi / kCells / kOmega;  // one cell transit, s

}  // namespace

TEST_CASE("wear.csv: header, snapshots, volume conservation with summary.json, the casing's advance") {
  const fs::path d = scratch("segment");
  const double duration = 8 * kRevolution, interval = 2 * kRevolution;
  const rub::Case c = load(d, case_text(duration, 0.8 * kTransit,
                                        "wear_interval = " + std::to_string(interval) + "\n"));
  REQUIRE(rub::run_transient_job(c, {}).exit_code == 0);
  std::string header;
  const std::vector<WearRow> rows = read_wear(d / "out/wear.csv", &header);
  CHECK(header == "t,element,track,cell,angle,wear");
  // Snapshots at 0, 2, 4, 6 revolutions and the end (8 revolutions, a multiple
  // of the interval too, so written once).
  std::map<double, int> per_time;
  for (const WearRow& r : rows) ++per_time[r.t];
  REQUIRE(per_time.size() == 5);
  for (const auto& [t, n] : per_time) CHECK(n == kCells);
  CHECK(per_time.rbegin()->first == doctest::Approx(duration).epsilon(1e-12));
  for (const WearRow& r : rows) {
    CHECK(r.element == 1);
    CHECK(r.track == "MC");
    CHECK(r.angle == doctest::Approx((r.cell + 0.5) * kTwoPi / kCells).epsilon(1e-15));
  }
  const std::vector<double> end = snapshot(rows, per_time.rbegin()->first);
  for (double w : snapshot(rows, 0.0)) CHECK(w == 0.0);
  // Wear grows between snapshots and never above the depth.
  const std::vector<double> mid = snapshot(rows, 4 * kRevolution);
  double sum = 0.0, peak = 0.0;
  for (int j = 0; j < kCells; ++j) {
    CHECK(end[size_t(j)] >= mid[size_t(j)]);
    CHECK(end[size_t(j)] <= 2e-3);
    sum += end[size_t(j)];
    peak = std::max(peak, end[size_t(j)]);
  }
  // Conservation: b R dphi sum w is the removed volume summary.json gives.
  const std::string summary = slurp(d / "out/summary.json");
  const double volume = json_number(summary, "removed_volume_m3");
  const double expected = kWidth * (kRadius + kClearance) * (kTwoPi / kCells) * sum;
  MESSAGE("removed volume ", volume, " m^3, from wear.csv ", expected);
  CHECK(volume == doctest::Approx(expected).epsilon(1e-12));
  CHECK(json_number(summary, "removed_mass_kg") ==
        doctest::Approx(kDensity * volume).epsilon(1e-12));
  CHECK(json_number(summary, "max_wear_m") == doctest::Approx(peak).epsilon(1e-15));
  // One segment: one lobe.
  CHECK(json_number(summary, "lobes") == 1);

  // PHYSICS.md section 6: in the steady state each blade pass cuts v T / N and the
  // wear under the flat part follows the casing: at the centre cell, at the last
  // pass of a blade, the tip stood P/k_b above the advanced casing with
  // P = D^-1(v T / N).
  const int centre = static_cast<int>(kSegment / (kTwoPi / kCells));
  const double phi = (centre + 0.5) * kTwoPi / kCells;
  double t_last = 0.0;
  for (int k = 0; k < kBlades; ++k) {
    // Blade k is at Omega t + 2 pi k / N: its passes over phi.
    double t = (phi - kTwoPi * k / kBlades) / kOmega;
    while (t + kRevolution <= duration) t += kRevolution;
    while (t > duration) t -= kRevolution;
    t_last = std::max(t_last, t);
  }
  const double load = kThreshold + kCut * kAdvance * kRevolution / kBlades;
  const double w_expected = kAdvance * t_last - kClearance - load / kBlade;
  MESSAGE("wear at the segment centre ", end[size_t(centre)], " m (expected ", w_expected, ")");
  CHECK(end[size_t(centre)] == doctest::Approx(w_expected).epsilon(2e-3));
  // Outside the segment (opposite side) the liner is untouched.
  CHECK(end[size_t((centre + kCells / 2) % kCells)] == 0.0);
}

TEST_CASE("step invariance through the solver: halving a fixed step keeps the wear; the literal "
          "reading fails") {
  const double duration = 6 * kRevolution;
  const auto run = [&](const std::string& name, double dt, double cut) {
    const fs::path d = scratch(name);
    const rub::Case c = load(d, case_text(duration, dt, ""), cut);
    REQUIRE(rub::run_transient_job(c, {}).exit_code == 0);
    std::string header;
    const std::vector<WearRow> rows = read_wear(d / "out/wear.csv", &header);
    std::vector<double> map = snapshot(rows, rows.back().t);
    const double volume = json_number(slurp(d / "out/summary.json"), "removed_volume_m3");
    return std::pair{map, volume};
  };
  const double h = 0.8 * kTransit;
  const auto [coarse, v_coarse] = run("coarse", h, kCut);
  const auto [fine, v_fine] = run("fine", 0.5 * h, kCut);
  const double map_change = max_relative_difference(coarse, fine);
  const double volume_change = std::abs(v_fine / v_coarse - 1.0);
  MESSAGE("depth reading: volume ", v_coarse, " -> ", v_fine, " m^3 (", volume_change,
          "), wear map ", map_change);
  CHECK(v_coarse > 0.0);
  CHECK(volume_change < 1e-3);
  CHECK(map_change < 1e-2);

  // The literal reading, "Delta e_wear(P) Delta t": the same table read as a rate
  // (m/s) times the solver's step, i.e. cut depths that scale with Delta t.
  const auto [lc, vl_coarse] = run("literal_coarse", h, kCut / h);
  const auto [lf, vl_fine] = run("literal_fine", 0.5 * h, kCut / (0.5 * h));
  const double literal_change = std::abs(vl_fine / vl_coarse - 1.0);
  MESSAGE("literal reading: volume ", vl_coarse, " -> ", vl_fine, " m^3 (change ",
          literal_change, ")");
  CHECK(literal_change > 0.3);  // what the depth reading keeps below 1e-3
  CHECK(vl_fine < vl_coarse);
}

TEST_CASE("an interrupted run restarts to the same wear.csv and liner summary, bit for bit") {
  const double duration = 6 * kRevolution;
  const std::string extra = "wear_interval = " + std::to_string(kRevolution) +
                            "\ncheckpoint_interval = " + std::to_string(2 * kRevolution) + "\n";
  const fs::path a = scratch("whole");
  const rub::Case ca = load(a, case_text(duration, 0.8 * kTransit, extra));
  REQUIRE(rub::run_transient_job(ca, {}).exit_code == 0);

  const fs::path b = scratch("interrupted");
  const rub::Case cb = load(b, case_text(duration, 0.8 * kTransit, extra));
  std::atomic<bool> stop{false};
  rub::TransientJobOptions o;
  o.stop = &stop;
  o.on_step = [&](double t) {
    if (t > 3.3 * kRevolution) stop = true;  // between checkpoints and between snapshots
  };
  REQUIRE(rub::run_transient_job(cb, o).exit_code == 130);
  rub::TransientJobOptions again;
  again.restart = true;
  REQUIRE(rub::run_transient_job(cb, again).exit_code == 0);
  const std::string wa = slurp(a / "out/wear.csv"), wb = slurp(b / "out/wear.csv");
  CHECK(wa.size() > 7 * kCells * 10);
  CHECK(wa == wb);  // bit for bit
  CHECK(slurp(a / "out/history.csv") == slurp(b / "out/history.csv"));
  const std::string sa = slurp(a / "out/summary.json"), sb = slurp(b / "out/summary.json");
  const auto liners = [](const std::string& s) { return s.substr(s.find("\"liners\"")); };
  CHECK(liners(sa) == liners(sb));
}

TEST_CASE("dominant_lobes: the harmonic of largest amplitude") {
  std::vector<double> w(360);
  for (int j = 0; j < 360; ++j) {
    const double a = kTwoPi * (j + 0.5) / 360;
    w[size_t(j)] = 1e-5 * (1.2 + std::cos(4 * a) + 0.3 * std::cos(7 * a + 1.0));
  }
  CHECK(rub::detail::dominant_lobes(w) == 4);
  CHECK(rub::detail::dominant_lobes(std::vector<double>(90, 0.0)) == 0);
}

TEST_CASE("the examples: wipeout only wears the liner down to the advanced casing; the liner case "
          "cuts less") {
  const fs::path examples = RUB_EXAMPLES_DIR;
  const auto run = [&](const std::string& name) {
    const fs::path d = scratch(name);
    rub::LoadOptions o;
    o.purpose = rub::CasePurpose::transient;
    o.output_dir = d / "out";
    o.overrides = {"timedomain.duration=0.25", "output.wear_interval=0.05"};
    const rub::Case c = rub::load_case(examples / (name + ".toml"), o);
    REQUIRE(rub::run_transient_job(c, {}).exit_code == 0);
    return slurp(d / "out/summary.json");
  };
  // Wipeout only: the free cut leaves the liner at the casing's advance, v t - c0
  // (0.4 mm/s x 0.25 s - 50 um = 50 um), on every track.
  const std::string wipeout = run("wipeout_segment");
  const double w_max = json_number(wipeout, "max_wear_m");
  MESSAGE("wipeout only: deepest wear ", w_max, " m (v t - c0 = 5e-05)");
  CHECK(w_max == doctest::Approx(4e-4 * 0.25 - 5e-5).epsilon(0.02));
  // With the cut law and the Fig 3 blades the liner resists: less is removed.
  const std::string liner = run("liner_segment");
  const double v_liner = json_number(liner, "removed_volume_m3");
  const double v_wipeout = json_number(wipeout, "removed_volume_m3");
  MESSAGE("removed volume (track LE): liner ", v_liner, ", wipeout only ", v_wipeout, " m^3");
  CHECK(v_liner > 0.0);
  CHECK(v_liner < v_wipeout);
}
