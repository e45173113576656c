// The rub-tolerance ranking of the paper's full-chord example (issue 12 item 3; Figs 18,
// 21): the critical liner density of blade A (baseline, 15 mm lean) and blade B (the
// redesign, 5 mm lean, similar frequencies) found by rubstudy's bisection
// (data/paper/paper_blade_threshold.toml: the three tracks' density together, the CI
// sweep 575 -> 605 rad/s at 5 %/s, tolerance 2000 kg/m^3; 2 x 6 probes), and the
// frequency rise of the resonance at a common density below both thresholds.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "blade_runs.hpp"
#include "rub/cases/study.hpp"
#include "rub/cases/study_threshold.hpp"

using namespace rub::validation;
using namespace rub::validation::blade;
namespace fs = std::filesystem;

namespace {

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof(buf), f, a, b, c, d);
  return buf;
}

std::vector<std::string> ci_sweep(double rho) {
  std::vector<std::string> s;
  for (const std::string& kv :
       {std::string("speed.from_omega=575.0"), std::string("speed.to_omega=605.0"), std::string("speed.rate=0.05"),
        std::string("timedomain.duration=1.03"), std::string("timedomain.tolerance=1e-3"),
        // the error per step, as the study file's runs (test_paper_blade.cpp: kStepControl)
        std::string("timedomain.error_time=0"),
        "element.1.liner.density=" + num(rho), "element.2.liner.density=" + num(rho),
        "element.3.liner.density=" + num(rho)})
    s.insert(s.end(), {"--set", kv});
  return s;
}

}  // namespace

TEST_CASE("critical density by bisection: the redesign B tolerates more than A, with a smaller frequency rise") {
  rub::Study s = rub::read_study(source_dir() / "data" / "paper" / "paper_blade_threshold.toml");
  s.output = output_root() / "study";
  const auto results = rub::find_thresholds(
      s, "element.1.liner.density,element.2.liner.density,element.3.liner.density", {});
  REQUIRE(results.size() == 2);
  for (const auto& r : results) {
    INFO(r.design, ": ", r.message);
    REQUIRE(r.found);
    std::cout << "paper_blade: critical density " << r.design << " " << r.threshold << " kg/m^3 (bracket ["
              << r.lower << ", " << r.upper << "], " << r.probes.size() << " probes), rank " << r.rank << "\n";
  }
  const auto &a = results[0], &b = results[1];
  CHECK(a.design == "blade_a");
  CHECK(b.lower > a.upper);  // the brackets do not overlap
  CHECK(b.rank == 1);
  // Below the threshold the probes peak at a few um to 30 um, above it they run away: the
  // criterion (60 um) sits between, 1.3x and 1.5x from the two sides.
  for (const auto& r : results)
    for (const auto& p : r.probes) {
      INFO(r.design, " ", p.id, " rho ", p.value, " peak ", p.metric);
      CHECK((p.met ? p.metric > 7.8e-5 : p.metric < 4e-5));
    }
  claim("21a", "the redesign tolerates much higher densities before instability",
        fmt("critical density A %.0f kg/m^3 [%.0f, %.0f], B %.0f kg/m^3", a.threshold, a.lower, a.upper, b.threshold) +
            fmt(" [%.0f, %.0f]: B/A = %.2f", b.lower, b.upper, b.threshold / a.threshold),
        b.lower > a.upper);

  // The frequency rise at 6000 kg/m^3 (below both thresholds): the resonant speed
  // against the free one (20 kg/m^3, the same sweep).
  double rise[2];
  int i = 0;
  for (const std::string d : {"a", "b"}) {
    const std::string c = "paper_blade_" + d + ".toml";
    const Peak free = peak(revolutions(read_table(rubtm(c, "free_" + d, ci_sweep(20.0)) / "history.csv"), "c50.y"));
    const Peak at = peak(revolutions(read_table(rubtm(c, "rise_" + d, ci_sweep(6000.0)) / "history.csv"), "c50.y"));
    rise[i++] = at.omega - free.omega;
    std::cout << "paper_blade: blade " << d << ": resonance " << free.omega << " rad/s free, " << at.omega
              << " rad/s at 6000 kg/m^3 (+" << at.omega - free.omega << "), peak " << at.amp << " m\n";
  }
  claim("21b", "the frequency rise during snubbing is much reduced for the redesign",
        fmt("resonant speed rise at 6000 kg/m^3: A +%.2f rad/s (%.2f %%), B +%.2f rad/s (%.2f %%)", rise[0],
            100 * rise[0] / 585.06, rise[1], 100 * rise[1] / 585.06),
        rise[1] < rise[0]);
  CHECK(rise[0] > 1.0);  // one revolution of the sweep is 0.31 rad/s
  CHECK(rise[1] < 0.5 * rise[0]);
  const std::string cmd = "/usr/bin/python3 " +
                          (source_dir() / "validation" / "paper_blade" / "plot_paper_blade.py").string() +
                          " threshold " + output_root().string() + " > /dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) std::cout << "paper_blade: no threshold plot\n";
}
