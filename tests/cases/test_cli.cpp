// The command line of rubtm and rubhb: --help with an example, --version,
// --check printing the resolved case and running nothing, exit statuses.
#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rub/cases/case.hpp"
#include "spawn.hpp"

namespace fs = std::filesystem;

namespace {

using rub::test::Run;
using rub::test::slurp;

Run run(const char* exe, const std::vector<std::string>& args) {
  return rub::test::run_captured(exe, args, rub::test::process_dir("rub_test_cli_"));
}

const std::string kExample = std::string(RUB_EXAMPLES_DIR) + "/jeffcott_snub.toml";

}  // namespace

TEST_CASE("--help and --version") {
  for (const char* exe : {RUB_RUBTM, RUB_RUBHB}) {
    CAPTURE(exe);
    const Run h = run(exe, {"--help"});
    CHECK(h.code == 0);
    CHECK(h.out.find("Example:") != std::string::npos);
    CHECK(h.out.find("--set") != std::string::npos);
    CHECK(h.out.find("--check") != std::string::npos);
    CHECK(h.out.find("-o [ --output ]") != std::string::npos);
    const Run v = run(exe, {"--version"});
    CHECK(v.code == 0);
    CHECK(v.out.find("rub 0.") != std::string::npos);
    CHECK(v.out.find("toml++") != std::string::npos);
  }
  CHECK(run(RUB_RUBTM, {"--help"}).out.find("--restart") != std::string::npos);
  CHECK(run(RUB_RUBHB, {"--help"}).out.find("--restart") == std::string::npos);
  const Run none = run(RUB_RUBTM, {});
  CHECK(none.code == 2);
  CHECK(none.err.find("no case file given") != std::string::npos);
}

TEST_CASE("--check prints the resolved case, writes nothing, and it loads back") {
  const fs::path out = rub::test::process_dir("rub_test_cli_") / "check";
  fs::remove_all(out);
  const Run r = run(RUB_RUBTM, {kExample, "--check", "-o", out.string(), "--set", "timedomain.dt_max=5e-5"});
  CHECK(r.code == 0);
  CHECK(r.err.find("the case is valid (nothing was run)") != std::string::npos);
  CHECK(r.out.find("dt_max = 5e-05") != std::string::npos);
  CHECK(r.out.find("dir = \"" + out.string() + "\"") != std::string::npos);
  CHECK_FALSE(fs::exists(out));  // nothing run, nothing written
  const rub::Case a = rub::load_case_text(r.out, out.parent_path() / "resolved.toml");
  CHECK(a.timedomain.dt_max == 5e-5);
  CHECK(a.output.dir == out);
  CHECK(run(RUB_RUBTM, {kExample, "--check", "--quiet"}).err.empty());
}

TEST_CASE("rubhb validates with --check and runs the Duffing example") {
  CHECK(run(RUB_RUBHB, {kExample, "--check"}).code == 0);
  CHECK(run(RUB_RUBHB, {kExample, "--check", "--set", "harmonic.harmonics=0"}).code == 2);
  const fs::path out = rub::test::process_dir("rub_test_cli_") / "hb";
  const Run r = run(RUB_RUBHB, {std::string(RUB_EXAMPLES_DIR) + "/duffing.toml", "-o", out.string(), "--quiet"});
  CHECK(r.code == 0);
  CHECK(slurp(out / "frf.csv").rfind("omega,stable,q1:h0,q1:h1", 0) == 0);
  CHECK(slurp(out / "case.toml").find("from_omega = 0.8") != std::string::npos);
  CHECK(slurp(out / "summary.json").find("\"stability_unknown_points\": 0,") != std::string::npos);
  // Hill's method above hill_max_size (n (2 H + 1) = 11 unknowns here): the points'
  // stability is unknown; summary.json counts them and rubhb says so.
  const Run skipped = run(RUB_RUBHB, {std::string(RUB_EXAMPLES_DIR) + "/duffing.toml", "-o",
                                      out.string(), "--set", "harmonic.hill_max_size=10"});
  CHECK(skipped.code == 0);
  CHECK(skipped.err.find("rubhb: note: the stability of") != std::string::npos);
  const std::string summary = slurp(out / "summary.json");
  const std::string points = "\"points\": ";
  const auto at = summary.find(points);
  REQUIRE(at != std::string::npos);
  const long n = std::stol(summary.substr(at + points.size()));
  CHECK(n > 10);
  CHECK(summary.find("\"stability_unknown_points\": " + std::to_string(n) + ",") !=
        std::string::npos);
  fs::remove_all(out);
}

TEST_CASE("a rubhb point seeds rubtm, which stays on the periodic orbit (Duffing)") {
  const fs::path out = rub::test::process_dir("rub_test_cli_") / "seed";
  fs::remove_all(out);
  const std::string duffing = std::string(RUB_EXAMPLES_DIR) + "/duffing.toml";
  REQUIRE(run(RUB_RUBHB, {duffing, "-o", (out / "hb").string(), "--set", "output.points=true", "--quiet"}).code == 0);
  // The stable point nearest omega = 1.3 rad/s (on the upper branch of the Duffing curve).
  std::istringstream frf(slurp(out / "hb/frf.csv"));
  std::string line;
  std::getline(frf, line);
  int row = 0, best = 0;
  double best_omega = 0.0, best_max = 0.0;
  while (std::getline(frf, line)) {
    ++row;
    std::vector<double> x;
    std::istringstream s(line);
    std::string f;
    while (std::getline(s, f, ',')) x.push_back(std::stod(f));
    if (x[1] == 1.0 && (best == 0 || std::abs(x[0] - 1.3) < std::abs(best_omega - 1.3))) {
      best = row;
      best_omega = x[0];
      best_max = x.back();  // q1:max
    }
  }
  REQUIRE(best > 0);
  char name[32];
  std::snprintf(name, sizeof(name), "points/%04d.toml", best);
  std::ostringstream omega;
  omega.precision(17);
  omega << best_omega;
  const Run r = run(RUB_RUBTM, {duffing, "-o", (out / "tm").string(), "--seed", (out / "hb" / name).string(),
                                "--set", "speed.omega=" + omega.str(), "--set", "timedomain.duration=100",
                                "--set", "timedomain.tolerance=1e-9", "--set", "output.fft_start=50", "--quiet"});
  REQUIRE(r.code == 0);
  std::istringstream h(slurp(out / "tm/history.csv"));
  std::getline(h, line);
  double peak = 0.0;
  while (std::getline(h, line)) {  // t, theta, omega, q1, q1:v
    std::istringstream s(line);
    std::string f;
    for (int k = 0; k < 4; ++k) std::getline(s, f, ',');
    peak = std::max(peak, std::abs(std::stod(f)));
  }
  // Over 100 s (about 20 periods) the seeded transient keeps the HB amplitude.
  CHECK(peak == doctest::Approx(best_max).epsilon(1e-4));
  fs::remove_all(out);
}

TEST_CASE("--list-elements prints the element reference without a case file") {
  for (const char* exe : {RUB_RUBTM, RUB_RUBHB}) {
    const std::string program = exe;
    CAPTURE(program);
    const Run all = run(exe, {"--list-elements"});
    CHECK(all.code == 0);
    CHECK(all.out.find("annular_snub -- ") != std::string::npos);
    CHECK(all.out.find("cubic_spring -- ") != std::string::npos);
    CHECK(all.out.find("[damping] -- ") != std::string::npos);
    const Run one = run(exe, {"--list-elements", "centreline_snub"});
    CHECK(one.code == 0);
    CHECK(one.out.find("centreline_snub -- ") == 0);
    CHECK(one.out.find("slip_velocity") != std::string::npos);
    CHECK(one.out.find("annular_snub") == std::string::npos);
    CHECK(run(exe, {"--list-elements=centreline_snub"}).out == one.out);
    const Run md = run(exe, {"--list-elements", "gap_spring", "--markdown"});
    CHECK(md.code == 0);
    CHECK(md.out.find("### `gap_spring`") == 0);
    CHECK(md.out.find("| `stiffness` | number | required | N/m | > 0 |") != std::string::npos);
    const Run bad = run(exe, {"--list-elements", "wobbler"});
    CHECK(bad.code == 2);
    CHECK(bad.err.find("unknown element type (known: damping, annular_snub") != std::string::npos);
  }
}
