// Studies (issue 14): study files expanded into cases, bad study files, metrics
// on results written by the test, a study run with a failing case, --resume
// after a lost case, shards merged by collect, and the threshold search checked
// against the physics (contact starts at the clearance the free whirl reaches).
#include <doctest/doctest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "input_error_of.hpp"
#include "rub/cases/output_folder.hpp"
#include "rub/cases/study.hpp"
#include "rub/cases/study_run.hpp"
#include "rub/cases/study_threshold.hpp"
#include "scratch.hpp"

namespace fs = std::filesystem;
using rub::testing::input_error_of;

namespace {

// A scratch folder per test process (ctest -j runs several test programs at once),
// removed when the process ends.
const fs::path& scratch_root() {
  static const fs::path root = rub::test::process_dir("rub_test_study.");
  static const struct Cleanup {
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(root, ec);
    }
  } cleanup;
  return root;
}

fs::path scratch(const std::string& name) {
  const fs::path d = scratch_root() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
}

std::string read(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A Jeffcott rotor with unbalance and a snubber ring (data/examples/jeffcott_snub.toml,
// shortened to 0.05 s): the free whirl reaches about 1e-4 m in that time.
const char* kCase = R"(
title = "Jeffcott, short"
[model]
mass = [[10.0, 0.0], [0.0, 10.0]]
stiffness = [[1.0e6, 0.0], [0.0, 1.0e6]]
dofs = ["disk.x", "disk.y"]
[damping]
rayleigh = { alpha = 0.0, beta = 3.0e-4 }
[speed]
schedule = "constant"
omega = 280.0
[[element]]
type = "unbalance"
node = "disk"
me = 5.0e-4
[[element]]
type = "centreline_snub"
rotor = "disk"
stator = "ground"
clearance = 1.0e-4
stiffness = 1.0e7
friction = 0.02
[timedomain]
duration = 0.05
tolerance = 1.0e-6
dt_max = 1.0e-4
[output]
interval = 1.0e-4
channels = ["disk.x", "disk.y", "element.2:normal_force"]
)";

// Removes the wall_time_s column (the last) of a study.csv text.
std::string without_wall_time(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

rub::MetricSpec metric(std::string name, std::string kind, std::string channel = "",
                       std::string key = "", double after = 0.0, bool abs = true) {
  rub::MetricSpec m;
  m.name = std::move(name);
  m.kind = std::move(kind);
  m.channel = std::move(channel);
  m.key = std::move(key);
  m.after = after;
  m.abs = abs;
  return m;
}

}  // namespace

TEST_CASE("a grid expands to every combination, the last key fastest; nested dotted keys are paths") {
  const fs::path d = scratch("grid");
  write(d / "case.toml", kCase);
  const rub::Study s = rub::read_study_text(R"(
case = "case.toml"
set = { timedomain.duration = 0.01 }
[grid]
element.2.clearance = [5e-5, 1e-4]
"element.2.friction" = [0.0, 0.1, 0.2]
)", d / "study.toml");
  REQUIRE(s.keys == std::vector<std::string>{"element.2.clearance", "element.2.friction"});
  REQUIRE(s.cases.size() == 6);
  CHECK(s.cases[0].values == std::vector<std::string>{"5e-05", "0.0"});
  CHECK(s.cases[1].values == std::vector<std::string>{"5e-05", "0.1"});
  CHECK(s.cases[5].values == std::vector<std::string>{"1e-04", "0.2"});
  CHECK(s.cases[5].id == "0006");
  CHECK(s.case_dir(s.cases[5]) == d / "out" / "study" / "cases" / "0006");
  CHECK(s.case_sets(s.cases[1]) == std::vector<std::string>{"timedomain.duration=0.01",
                                                            "element.2.clearance=5e-05",
                                                            "element.2.friction=0.1"});
}

TEST_CASE("a Latin hypercube puts one case in each stratum of every range, the same for a seed") {
  const fs::path d = scratch("lhs");
  write(d / "case.toml", kCase);
  auto study = [&](long seed, const char* method) {
    return rub::read_study_text(std::string("case = \"case.toml\"\n[sample]\nmethod = \"") + method +
                                    "\"\ncount = 16\nseed = " + std::to_string(seed) +
                                    "\nranges = { element.2.clearance = [1e-5, 2e-4], "
                                    "\"element.2.friction\" = [0.0, 0.4] }\n",
                                d / "study.toml");
  };
  const rub::Study a = study(7, "lhs"), b = study(7, "lhs"), c = study(8, "lhs");
  REQUIRE(a.cases.size() == 16);
  const double lo[2] = {1e-5, 0.0}, hi[2] = {2e-4, 0.4};
  for (size_t k = 0; k < 2; ++k) {
    std::set<long> strata;
    for (const auto& cs : a.cases) {
      const double x = std::stod(cs.values[k]);
      CHECK(x >= lo[k]);
      CHECK(x < hi[k]);
      strata.insert(static_cast<long>(std::floor((x - lo[k]) / (hi[k] - lo[k]) * 16)));
    }
    CHECK(strata.size() == 16);  // every stratum once
  }
  bool same = true, differs = false;
  for (size_t i = 0; i < 16; ++i) {
    same = same && a.cases[i].values == b.cases[i].values;
    differs = differs || a.cases[i].values != c.cases[i].values;
  }
  CHECK(same);
  CHECK(differs);
  // The values are written so that they read back bit for bit.
  for (double x : {0.1, 1.0 / 3.0, 2e-5, 100.0, -7.25e-300})
    CHECK(std::stod(rub::toml_float_text(x)) == x);
  CHECK(rub::toml_float_text(100.0) == "100.0");
  CHECK(study(3, "random").cases.size() == 16);
}

TEST_CASE("a list gives one case per row; shards split the cases round robin") {
  const fs::path d = scratch("list");
  write(d / "case.toml", kCase);
  const rub::Study s = rub::read_study_text(R"(
case = "case.toml"
[list]
keys = ["element.2.clearance", "speed.omega"]
rows = [[1e-4, 250.0], [2e-4, 300.0], [3e-4, 320.0]]
)", d / "study.toml");
  REQUIRE(s.cases.size() == 3);
  CHECK(s.cases[2].values == std::vector<std::string>{"3e-04", "320.0"});
  CHECK(rub::parse_shard("2/3") == std::pair<size_t, size_t>{2, 3});
  CHECK(rub::in_shard(1, {2, 3}));
  CHECK(rub::in_shard(4, {2, 3}));
  CHECK(!rub::in_shard(2, {2, 3}));
  CHECK(input_error_of([] { rub::parse_shard("4/3"); }).find("1 <= K <= N") != std::string::npos);
  CHECK(input_error_of([] { rub::parse_shard("x"); }).find("--shard x") != std::string::npos);
}

TEST_CASE("bad study files name the file, line and key") {
  const fs::path d = scratch("bad");
  write(d / "case.toml", kCase);
  auto error = [&](const std::string& text) {
    return input_error_of([&] { rub::read_study_text(text, d / "study.toml"); });
  };
  CHECK(error("case = \"case.toml\"\n[grid]\nx = [1.0]\ncolour = 3\n")
            .find("study.toml:4:10: [grid] colour = 3: expected a non-empty array") != std::string::npos);
  CHECK(error("case = \"case.toml\"\nprogramme = \"rubtm\"\n[grid]\nx = [1.0]\n")
            .find("study.toml:2:1") != std::string::npos);
  CHECK(error("case = \"case.toml\"\nprogramme = \"rubtm\"\n[grid]\nx = [1.0]\n")
            .find("programme") != std::string::npos);
  CHECK(error("case = \"case.toml\"\n[grid]\nx = [1.0]\n[[metric]]\nname = \"m\"\nkind = \"maximum\"\n")
            .find("study.toml:6:8: [metric 1]") == std::string::npos);  // the table is named ...
  CHECK(error("case = \"case.toml\"\n[grid]\nx = [1.0]\n[[metric]]\nname = \"m\"\nkind = \"maximum\"\n")
            .find("kind = \"maximum\": expected one of max, final") != std::string::npos);
  CHECK(error("case = \"case.toml\"\n[sample]\nmethod = \"lhs\"\ncount = 4\nranges = { a = [2.0, 1.0] }\n")
            .find("study.toml:5:") != std::string::npos);
  CHECK(error("case = \"case.toml\"\n[grid]\nx = [1.0]\n[list]\nkeys = [\"y\"]\nrows = [[1]]\n")
            .find("not several") != std::string::npos);
  CHECK(error("case = \"case.toml\"\n[grid]\nx = [1.0\n").find("study.toml:3:") != std::string::npos);
  CHECK(error("case = \"case.toml\"\n[grid]\nx = [1.0]\n[[metric]]\nname = \"p\"\nkind = \"hb_peak\"\nchannel = \"q:max\"\n")
            .find("needs program = \"rubhb\"") != std::string::npos);
  CHECK(error("case = \"case.toml\"\n[grid]\nx = [1.0]\n[threshold]\nrange = [0.0, 1.0]\ntolerance = 0.1\nmetric = \"none\"\nabove = 0.0\n")
            .find("metric = \"none\": not the name of a [[metric]]") != std::string::npos);
}

TEST_CASE("metrics on a wear map and tables written by the test") {
  const fs::path d = scratch("metrics");
  // wear.csv (liner contract): two snapshots; the last has a 3-lobe map on track a of
  // element 4 (depth 1e-5 (1 + cos 3 phi) / 2) and a smaller flat wear on track b.
  std::string wear = "t,element,track,cell,angle,wear\n";
  const int n = 36;
  for (int j = 0; j < n; ++j) wear += "0.5,4,a," + std::to_string(j) + ",0,9e-3\n";  // older, larger
  for (int j = 0; j < n; ++j) {
    const double phi = 2.0 * M_PI * (j + 0.5) / n;
    std::ostringstream row;
    row.precision(17);
    row << "1.0,4,a," << j << "," << phi << "," << 0.5e-5 * (1.0 + std::cos(3.0 * phi)) << "\n";
    row << "1.0,4,b," << j << "," << phi << "," << 1e-7 << "\n";
    wear += row.str();
  }
  write(d / "wear.csv", wear);
  write(d / "history.csv", "t,theta,omega,disk.x\n0,0,1,0.5\n0.1,0,1,-2.0\n0.2,0,1,1.5\n0.3,0,1,");
  // summary.json with members of the same name nested before the top-level ones (a
  // text search for "steps" would find the liner's), a member name holding dots.
  write(d / "summary.json", R"({
  "status": "ok",
  "liners": [{"element": 3, "steps": 5, "tracks": [{"removed_volume": 2.5e-9}]}],
  "contact_events_per_point": {"element.3": {"LE": 7, "TE": 0}},
  "steps": 1234,
  "flag": true
}
)");
  std::vector<rub::MetricSpec> m(7);
  m[0] = metric("w", "max_wear");
  m[1] = metric("l", "lobes");
  m[2] = metric("x", "max", "disk.x");
  m[3] = metric("x_late", "max", "disk.x", "", 0.15);
  m[4] = metric("x_signed", "max", "disk.x", "", 0.0, false);
  m[5] = metric("steps", "summary", "", "steps");
  m[6] = metric("x_end", "final", "disk.x");
  const auto v = rub::evaluate_metrics(m, d, true, "ok");
  CHECK(v[0] == doctest::Approx(1e-5).epsilon(1e-3));  // the last snapshot, not the older 9e-3
  CHECK(v[1] == 3);
  CHECK(v[2] == 2.0);                                   // |-2.0|; the cut row is skipped
  CHECK(v[3] == 1.5);
  CHECK(v[4] == 1.5);
  CHECK(v[5] == 1234);
  CHECK(v[6] == 1.5);
  CHECK(rub::evaluate_metrics({metric("f", "failed")}, d, true, "step collapse")[0] == 1.0);
  CHECK(std::isnan(rub::evaluate_metrics({metric("s", "summary", "", "nothing")}, d, true, "ok")[0]));
  const auto at = [&](const std::string& path) {
    return rub::evaluate_metrics({metric("s", "summary", "", path)}, d, true, "ok")[0];
  };
  CHECK(at("flag") == 1.0);
  CHECK(at("liners.0.steps") == 5);
  CHECK(at("liners.0.tracks.0.removed_volume") == 2.5e-9);
  CHECK(at("contact_events_per_point.element.3.LE") == 7);
  CHECK(std::isnan(at("liners.1.steps")));   // no second liner
  CHECK(std::isnan(at("liners")));           // not a number
  CHECK(std::isnan(at("status")));           // a string
  CHECK(input_error_of([&] { rub::evaluate_metrics({metric("y", "max", "disk.y")}, d, true, "ok"); })
            .find("history.csv: no column 'disk.y'") != std::string::npos);
  // frf.csv (rubhb): the peak, its speed, stability.
  write(d / "frf.csv", "omega,stable,q:h0,q:max\n1.0,1,0,0.2\n1.1,0,0,0.9\n1.2,1,0,0.4\n");
  std::vector<rub::MetricSpec> hb(3);
  hb[0] = metric("peak", "hb_peak", "q:max");
  hb[1] = metric("at", "hb_peak_speed", "q:max");
  hb[2] = metric("stable", "stable");
  const auto h = rub::evaluate_metrics(hb, d, false, "ok");
  CHECK(h[0] == 0.9);
  CHECK(h[1] == 1.1);
  CHECK(h[2] == 0.0);
}

TEST_CASE("a study runs every case in-process, records a failing one, resumes and merges shards") {
  const fs::path d = scratch("run");
  write(d / "case.toml", kCase);
  write(d / "study.toml", R"(
case = "case.toml"
output = "out"
[list]
keys = ["element.2.clearance"]
rows = [[5e-5], [-1.0], [3e-4]]
[[metric]]
name = "peak_x"
kind = "max"
channel = "disk.x"
after = 0.02
[[metric]]
name = "max_force"
kind = "max"
channel = "element.2:normal_force"
[[metric]]
name = "failed"
kind = "failed"
)");
  const rub::Study s = rub::read_study(d / "study.toml");
  rub::StudyRunOptions options;
  const rub::StudyRunSummary r = rub::run_study(s, options);
  CHECK(r.ran == 3);
  CHECK(r.failed == 1);
  const std::string csv = read(d / "out" / "study.csv");
  const auto rows = lines(csv);
  REQUIRE(rows.size() == 4);
  CHECK(rows[0] == "case,element.2.clearance,peak_x,max_force,failed,exit_status,status,message,wall_time_s");
  CHECK(rows[2].find("0002,-1.0,,,1,2,bad input,") == 0);
  CHECK(rows[2].find("clearance") != std::string::npos);
  // Each case's folder holds the resolved case with its parameter.
  CHECK(read(d / "out" / "cases" / "0003" / "case.toml").find("clearance = " + rub::toml_float_text(3e-4)) !=
        std::string::npos);
  // The metric is the maximum of |disk.x| over history.csv rows at t >= 0.02.
  {
    std::ifstream h(d / "out" / "cases" / "0001" / "history.csv");
    std::string line;
    std::getline(h, line);
    double peak = 0.0;
    while (std::getline(h, line)) {
      double t = 0, theta, omega, x;
      char c;
      std::istringstream in(line);
      in >> t >> c >> theta >> c >> omega >> c >> x;
      if (t >= 0.02) peak = std::max(peak, std::abs(x));
    }
    std::istringstream row(rows[1]);
    std::string id, clearance, metric;
    std::getline(row, id, ',');
    std::getline(row, clearance, ',');
    std::getline(row, metric, ',');
    CHECK(std::stod(metric) == doctest::Approx(peak).epsilon(1e-12));
    CHECK(peak > 5e-5);  // the ring is touched: the disk runs past the clearance
  }
  // The ring at 5e-5 is hit, the one at 3e-4 is not reached in 0.05 s.
  CHECK(rows[1].find(",0,0,ok,") != std::string::npos);
  CHECK(rows[3].find(",0,0,0,ok,") != std::string::npos);

  // A lost case (its row removed: a worker killed before the rename) is rerun by
  // --resume, and only it; the result is the same.
  fs::remove(d / "out" / "cases" / "0003" / "study_row.csv");
  options.resume = true;
  const rub::StudyRunSummary again = rub::run_study(s, options);
  CHECK(again.ran == 1);
  CHECK(again.skipped == 2);
  CHECK(without_wall_time(read(d / "out" / "study.csv")) == without_wall_time(csv));

  // Two shards into another folder, merged by collect: the same table.
  const rub::Study sharded = rub::read_study(d / "study.toml", d / "sharded");
  rub::StudyRunOptions shard;
  shard.shard = {2, 2};
  CHECK(rub::run_study(sharded, shard).selected == 1);
  CHECK(rub::collect_study(sharded).missing == std::vector<std::string>{"0001", "0003"});
  shard.shard = {1, 2};
  CHECK(rub::run_study(sharded, shard).selected == 2);
  const rub::CollectSummary merged = rub::collect_study(sharded);
  CHECK(merged.rows == 3);
  CHECK(merged.missing.empty());
  CHECK(without_wall_time(read(d / "sharded" / "study.csv")) == without_wall_time(csv));
}

TEST_CASE("a case another worker has claimed is left to it: no row, no overwrite, no collect") {
  const fs::path d = scratch("busy");
  write(d / "case.toml", kCase);
  write(d / "study.toml", R"(
case = "case.toml"
output = "out"
[list]
keys = ["element.2.clearance"]
rows = [[5e-5], [3e-4]]
[[metric]]
name = "failed"
kind = "failed"
)");
  const rub::Study s = rub::read_study(d / "study.toml");
  rub::StudyRunSummary r;
  {
    // "Another worker" holds case 0002 (a second open file description's flock).
    rub::OutputLock other(rub::claim_dir(s, s.cases[1]), "rubstudy");
    r = rub::run_study(s, {});
  }
  CHECK(r.ran == 1);
  CHECK(r.busy == 1);
  CHECK(fs::exists(rub::case_row_file(s.case_dir(s.cases[0]))));
  CHECK_FALSE(fs::exists(rub::case_row_file(s.case_dir(s.cases[1]))));
  CHECK_FALSE(fs::exists(d / "out" / "study.csv"));  // a partial table is not written
  // Once released, --resume runs only that case and merges the whole table.
  rub::StudyRunOptions resume;
  resume.resume = true;
  const rub::StudyRunSummary again = rub::run_study(s, resume);
  CHECK(again.ran == 1);
  CHECK(again.skipped == 1);
  CHECK(again.busy == 0);
  CHECK(lines(read(d / "out" / "study.csv")).size() == 3);
  CHECK_FALSE(fs::exists(d / "out" / "claims"));  // claims are removed when released
}

TEST_CASE("the progress line counts done, running and failed cases and the time left; off: silent") {
  const fs::path d = scratch("progress");
  const fs::path file = d / "progress.txt";
  {
    std::FILE* out = std::fopen(file.c_str(), "w");
    REQUIRE(out);
    rub::StudyProgress p(true, 4, out);
    p.skip_case();
    p.start_case();
    p.end_case(false);
    p.start_case();
    p.end_case(true);
    p.start_case();
    p.finish();
    std::fclose(out);
  }
  const std::string text = read(file);
  CHECK(text.find("\r  rubstudy: 1 of 4 cases done, 1 running, 0 failed   ") != std::string::npos);
  CHECK(text.find("2 of 4 cases done, 0 running, 0 failed, about ") != std::string::npos);
  CHECK(text.find("3 of 4 cases done, 0 running, 1 failed, about ") != std::string::npos);
  CHECK(text.find("3 of 4 cases done, 1 running, 1 failed, about ") != std::string::npos);
  CHECK(text.back() == '\n');
  {
    std::FILE* out = std::fopen(file.c_str(), "w");
    REQUIRE(out);
    rub::StudyProgress p(false, 4, out);
    p.start_case();
    p.end_case(true);
    p.finish();
    std::fclose(out);
  }
  CHECK(read(file).empty());
}

TEST_CASE("the threshold search finds the clearance at which contact starts; designs are ranked") {
  // Contact starts when the clearance is below the largest whirl radius of the
  // rotor without the ring: bisection on the clearance with the criterion "the
  // ring force is > 0" must bracket that radius (from the free run's history).
  const fs::path d = scratch("threshold");
  write(d / "case.toml", kCase);
  const std::string metrics = R"(
[[metric]]
name = "max_force"
kind = "max"
channel = "element.2:normal_force"
[threshold]
range = [2e-5, 3e-4]
tolerance = 1e-6
metric = "max_force"
above = 0.0
better = "lower"
)";
  write(d / "study.toml", "case = \"case.toml\"\noutput = \"out\"\n" + metrics +
                              "[[design]]\nname = \"heavy\"\nset = { element.1.me = 5e-4 }\n"
                              "[[design]]\nname = \"light\"\nset = { element.1.me = 2.5e-4 }\n");
  const rub::Study s = rub::read_study(d / "study.toml");
  const auto results = rub::find_thresholds(s, "element.2.clearance", {});
  REQUIRE(results.size() == 2);
  // The free whirl radius of each design, from a run without the ring.
  auto free_radius = [&](const char* me, const char* name) {
    write(d / (std::string(name) + ".toml"),
          std::string("case = \"case.toml\"\noutput = \"free_") + name +
              "\"\nunset = [\"element.2\"]\nset = { element.1.me = " + me +
              ", output.channels = [\"disk.x\", \"disk.y\"] }\n[list]\nkeys = [\"speed.omega\"]\n"
              "rows = [[280.0]]\n");
    const rub::Study f = rub::read_study(d / (std::string(name) + ".toml"));
    rub::run_study(f, {});
    std::ifstream h(f.case_dir(f.cases[0]) / "history.csv");
    std::string line;
    std::getline(h, line);
    double r = 0.0;
    while (std::getline(h, line)) {
      double t, theta, omega, x, y;
      char c;
      std::istringstream in(line);
      in >> t >> c >> theta >> c >> omega >> c >> x >> c >> y;
      r = std::max(r, std::hypot(x, y));
    }
    return r;
  };
  const double r_heavy = free_radius("5e-4", "heavy"), r_light = free_radius("2.5e-4", "light");
  for (const auto& [res, r] : {std::pair{&results[0], r_heavy}, std::pair{&results[1], r_light}}) {
    INFO(res->design, " ", res->message);
    REQUIRE(res->found);
    CHECK(res->upper - res->lower <= 1e-6);
    // The sampled radius (rows every 1e-4 s) is a hair below the true peak.
    CHECK(res->lower <= r + 1e-8);
    CHECK(res->upper >= r - 1e-8);
    CHECK(res->probes.size() == 2 + 9);  // both ends, then ceil(log2(2.8e-4 / 1e-6)) halvings
  }
  CHECK(r_light < r_heavy);
  CHECK(results[1].rank == 1);  // better = "lower": the light rotor tolerates a tighter ring
  CHECK(results[0].rank == 2);
  const auto table = lines(read(d / "out" / "thresholds.csv"));
  REQUIRE(table.size() == 3);
  CHECK(table[2].find("light,") == 0);
  CHECK(lines(read(d / "out" / "threshold.csv")).size() == 1 + 22);
  CHECK(fs::exists(d / "out" / "threshold" / "light" / "p11" / "case.toml"));
  // --resume reuses every probe: the same thresholds without running anything.
  rub::ThresholdOptions resume;
  resume.resume = true;
  const auto reused = rub::find_thresholds(s, "element.2.clearance", resume);
  CHECK(reused[0].threshold == results[0].threshold);
  CHECK(reused[1].threshold == results[1].threshold);
  CHECK(reused[1].probes[5].result.status == "reused");
}

TEST_CASE("the friction at which the synchronous rub loses stability: Hill, shooting and rubtm agree") {
  // data/examples/studies/jeffcott_friction_stability.toml: the HB point's stability
  // (Hill's method) bisected over the friction. Shooting (Floquet multipliers of the
  // monodromy matrix) must find the same onset within the tolerance, the softer ring
  // must tolerate more friction, and the transient must change its behaviour there:
  // below, the radius ripple of the start-up dies out (the synchronous orbit
  // attracts); above, it does not (the rotor settles on a non-synchronous whirl).
  const fs::path d = scratch("stability_threshold");
  const fs::path example = fs::path(RUB_EXAMPLES_DIR) / "studies" / "jeffcott_friction_stability.toml";
  const rub::Study s = rub::read_study(example, d / "hill");
  const auto hill = rub::find_thresholds(s, "element.2.friction", {});
  REQUIRE(hill.size() == 2);
  REQUIRE(hill[0].found);
  REQUIRE(hill[1].found);
  CHECK(hill[0].upper - hill[0].lower <= 1e-3);
  CHECK(hill[1].threshold > hill[0].threshold + 0.02);  // the ring of 3e6 N/m tolerates more
  CHECK(hill[1].rank == 1);
  // The same study with stability by shooting: the example's text, its base case by
  // an absolute path, one `set` added before its first table.
  std::string text = read(example);
  const std::string base = "case = \"../jeffcott_snub.toml\"";
  REQUIRE(text.find(base) != std::string::npos);
  text.replace(text.find(base), base.size(),
               "case = \"" + (fs::path(RUB_EXAMPLES_DIR) / "jeffcott_snub.toml").string() +
                   "\"\nset = { harmonic.stability = \"shooting\" }");
  write(d / "shooting.toml", text);
  const rub::Study shooting_study = rub::read_study(d / "shooting.toml", d / "shooting");
  const auto shooting = rub::find_thresholds(shooting_study, "element.2.friction", {});
  REQUIRE(shooting.size() == 2);
  REQUIRE(shooting[0].found);
  CHECK(std::abs(shooting[0].threshold - hill[0].threshold) <= 1e-3);
  CHECK(std::abs(shooting[1].threshold - hill[1].threshold) <= 1e-3);

  // rubtm 1 s from rest at the threshold -/+ 0.015 (ring 1e7 N/m): the ripple of the
  // orbit radius, max - min over [0.4, 0.5) s and over [0.9, 1.0) s.
  const double mu0 = hill[0].threshold;
  write(d / "tm.toml", "case = \"" + (fs::path(RUB_EXAMPLES_DIR) / "jeffcott_snub.toml").string() +
                           "\"\noutput = \"" + (d / "tm").string() +
                           "\"\nset = { timedomain.duration = 1.0, output.fft_channels = [], "
                           "output.channels = [\"disk.x\", \"disk.y\"] }\n[list]\nkeys = "
                           "[\"element.2.friction\"]\nrows = [[" +
                           std::to_string(mu0 - 0.015) + "], [" + std::to_string(mu0 + 0.015) + "]]\n");
  const rub::Study tm = rub::read_study(d / "tm.toml");
  REQUIRE(rub::run_study(tm, {}).failed == 0);
  auto ripple_ratio = [&](const rub::StudyCase& c) {
    std::ifstream h(tm.case_dir(c) / "history.csv");
    std::string line;
    std::getline(h, line);
    double lo[2] = {1e9, 1e9}, hi[2] = {0, 0};
    while (std::getline(h, line)) {
      double t, theta, omega, x, y;
      char sep;
      std::istringstream in(line);
      in >> t >> sep >> theta >> sep >> omega >> sep >> x >> sep >> y;
      const int w = t >= 0.4 && t < 0.5 ? 0 : t >= 0.9 && t < 1.0 ? 1 : -1;
      if (w < 0) continue;
      lo[w] = std::min(lo[w], std::hypot(x, y));
      hi[w] = std::max(hi[w], std::hypot(x, y));
    }
    return (hi[1] - lo[1]) / (hi[0] - lo[0]);
  };
  const double below = ripple_ratio(tm.cases[0]), above = ripple_ratio(tm.cases[1]);
  INFO("threshold ", mu0, ": ripple ratio over 0.5 s below ", below, ", above ", above);
  INFO("shooting: ", shooting[0].threshold, " and ", shooting[1].threshold, "; Hill: ", hill[1].threshold);
  CHECK(below < 0.5);   // measured 0.19 (mu 0.054)
  CHECK(above > 0.85);  // measured 0.98 (mu 0.084)
}

TEST_CASE("the threshold search sets several comma-separated keys to each probe's value") {
  // One material on several tracks: KEY1,KEY2 both take the probe value. Here the
  // snubber's clearance and its friction (tiny: the onset stays the free whirl
  // radius); each probe's resolved case holds both, the tables name "KEY1+KEY2".
  const fs::path d = scratch("threshold_keys");
  write(d / "case.toml", kCase);
  write(d / "study.toml", "case = \"case.toml\"\noutput = \"out\"\n[[metric]]\nname = \"max_force\"\n"
                          "kind = \"max\"\nchannel = \"element.2:normal_force\"\n[threshold]\n"
                          "range = [2e-5, 3e-4]\ntolerance = 2e-5\nmetric = \"max_force\"\nabove = 0.0\n");
  const rub::Study s = rub::read_study(d / "study.toml");
  const auto results = rub::find_thresholds(s, "element.2.clearance,element.2.friction", {});
  REQUIRE(results.size() == 1);
  REQUIRE(results[0].found);
  rub::Study one_key = s;  // its own folder: the probes' folders are named alike
  one_key.output = d / "out_single";
  const auto single = rub::find_thresholds(one_key, "element.2.clearance", {});
  REQUIRE(single[0].found);
  CHECK(results[0].lower == single[0].lower);  // the friction of 1e-4 or less moves nothing here
  for (const auto& p : results[0].probes) {
    const std::string c = read(d / "out" / "threshold" / "base" / p.id / "case.toml");
    INFO(p.id, " ", p.value);
    const size_t at = c.find("\nfriction = ");
    REQUIRE(at != std::string::npos);
    CHECK(std::strtod(c.c_str() + at + 12, nullptr) == doctest::Approx(p.value).epsilon(1e-12));
    const size_t gap = c.find("\nclearance = ");
    REQUIRE(gap != std::string::npos);
    CHECK(std::strtod(c.c_str() + gap + 13, nullptr) == doctest::Approx(p.value).epsilon(1e-12));
  }
  // The metric read back from the probes (--resume) with two key columns before it.
  rub::ThresholdOptions resume;
  resume.resume = true;
  const auto reused = rub::find_thresholds(s, "element.2.clearance,element.2.friction", resume);
  REQUIRE(reused[0].found);
  CHECK(reused[0].threshold == results[0].threshold);
  for (size_t i = 0; i < reused[0].probes.size(); ++i)
    CHECK(reused[0].probes[i].metric == results[0].probes[i].metric);
  CHECK(lines(read(d / "out" / "threshold.csv"))[0].find("element.2.clearance+element.2.friction,") !=
        std::string::npos);
  CHECK_THROWS_AS(rub::find_thresholds(s, "element.2.clearance,", {}), rub::InputError);
}
