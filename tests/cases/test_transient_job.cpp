// The transient job of rubtm: history.csv rows at the output interval that do
// not depend on the steps taken, against closed forms; summary.json; restart
// after an interruption equal to the uninterrupted run; a seed point on the
// forced steady state; fft.csv amplitudes; SIGINT through the executable.
#include <doctest/doctest.h>

#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "gap_oscillator_case.hpp"
#include "history_writer.hpp"
#include "rub/cases/case.hpp"
#include "rub/cases/point_file.hpp"
#include "rub/cases/transient_job.hpp"
#include "scratch.hpp"
#include "spawn.hpp"

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  return rub::test::scratch_dir("rub_test_job_", name);
}

rub::Case load(const std::string& text, const fs::path& dir,
               const std::vector<std::string>& sets = {}) {
  rub::LoadOptions o;
  o.purpose = rub::CasePurpose::transient;
  o.output_dir = dir / "out";
  o.overrides = sets;
  std::ofstream(dir / "case.toml") << text;
  return rub::load_case(dir / "case.toml", o);
}

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  size_t column(const std::string& name) const {
    for (size_t k = 0; k < header.size(); ++k)
      if (header[k] == name) return k;
    FAIL("no column " << name);
    return 0;
  }
};

Table read_csv(const fs::path& p) {
  Table t;
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  std::istringstream h(line);
  std::string col;
  while (std::getline(h, col, ',')) t.header.push_back(col);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream s(line);
    while (std::getline(s, col, ',')) row.push_back(std::stod(col));
    t.rows.push_back(row);
  }
  return t;
}

using rub::test::slurp;

// The number written after `key` in `text` (NaN when the key is absent).
double number_after(const std::string& text, const std::string& key) {
  const size_t at = text.find(key);
  if (at == std::string::npos) return std::nan("");
  return std::stod(text.substr(at + key.size()));
}

// m = 2 kg, k = 800 N/m: omega_n = 20 rad/s.
const std::string kOscillator = R"(title = "linear oscillator"
[model]
mass = [[2.0]]
stiffness = [[800.0]]
dofs = ["q1"]
[speed]
omega = 0.0
[initial]
displacement = { q1 = 1.0e-3 }
[timedomain]
duration = 1.0
dt_max = 1.0e-3
tolerance = 1.0e-9
[output]
interval = 0.01
)";

// Forced, damped, with a unilateral stop: non-linear and non-smooth.
const std::string kGap = rub::test::gap_oscillator_case(
    "duration = 60.0\ndt_max = 0.02\ntolerance = 1.0e-7\n",
    "interval = 0.05\nchannels = [\"q1\", \"q1:v\"]\nprobes = true\ncheckpoint_interval = 7.0\n");

}  // namespace

TEST_CASE("Hermite interpolation is exact for cubic motion") {
  // q(t) = 1 + 2t - t^2 + 0.5 t^3 on [0.3, 0.8].
  auto q = [](double t) { return 1 + 2 * t - t * t + 0.5 * t * t * t; };
  auto v = [](double t) { return 2 - 2 * t + 1.5 * t * t; };
  Eigen::VectorXd q0(1), v0(1), q1(1), v1(1), qi, vi;
  q0 << q(0.3);
  v0 << v(0.3);
  q1 << q(0.8);
  v1 << v(0.8);
  for (double t : {0.3, 0.41, 0.55, 0.8}) {
    rub::detail::hermite(0.3, q0, v0, 0.8, q1, v1, t, &qi, &vi);
    CHECK(qi(0) == doctest::Approx(q(t)).epsilon(1e-14));
    CHECK(vi(0) == doctest::Approx(v(t)).epsilon(1e-13));
  }
}

TEST_CASE("history.csv: rows at k * interval, against the closed form, independent of the steps") {
  const fs::path d = scratch("free");
  const rub::Case c = load(kOscillator, d);
  const rub::TransientJobResult r = rub::run_transient_job(c, {});
  REQUIRE(r.exit_code == 0);
  CHECK(r.summary.steps > 0);
  const Table h = read_csv(d / "out/history.csv");
  REQUIRE(h.header == std::vector<std::string>{"t", "theta", "omega", "q1"});
  REQUIRE(h.rows.size() == 101);
  double worst = 0.0;
  for (size_t k = 0; k < h.rows.size(); ++k) {
    const double t = static_cast<double>(k) * 0.01;
    CHECK(h.rows[k][0] == t);  // exactly k * interval
    worst = std::max(worst, std::abs(h.rows[k][3] - 1e-3 * std::cos(20.0 * t)));
  }
  // The marcher's global error at tolerance 1e-9 (the Hermite rows add ~1e-13 here).
  CHECK(worst < 3e-5 * 1e-3);

  // Another step ladder gives the same rows to the marcher's accuracy.
  const fs::path d2 = scratch("free_fine");
  const rub::Case c2 = load(kOscillator, d2, {"timedomain.dt_max=2.7e-4"});
  const rub::TransientJobResult r2 = rub::run_transient_job(c2, {});
  REQUIRE(r2.exit_code == 0);
  CHECK(r2.summary.steps != r.summary.steps);
  const Table h2 = read_csv(d2 / "out/history.csv");
  REQUIRE(h2.rows.size() == h.rows.size());
  for (size_t k = 0; k < h.rows.size(); ++k)
    CHECK(h2.rows[k][3] == doctest::Approx(h.rows[k][3]).epsilon(1e-5).scale(1e-3));

  // summary.json and case.toml.
  const std::string s = slurp(d / "out/summary.json");
  CHECK(s.find("\"status\": \"ok\"") != std::string::npos);
  CHECK(s.find("\"steps\": " + std::to_string(r.summary.steps)) != std::string::npos);
  for (const char* key : {"wall_time_s", "rejected_steps", "newton_iterations", "factorizations",
                          "\"title\": \"linear oscillator\"", "case_file", "version"})
    CHECK(s.find(key) != std::string::npos);
  // The step control used: error_time defaults to the run's duration (1 s), in seconds here
  // and as "duration" in case.toml.
  CHECK(s.find("\"error_control\": {\"adaptive\": true, \"tolerance\": 1e-09, \"error_time\": 1,") !=
        std::string::npos);
  CHECK(slurp(d / "out/case.toml") == c.resolved);
  CHECK(c.resolved.find("error_time = \"duration\"") != std::string::npos);
}

TEST_CASE("an interrupted run restarts to the same result as an uninterrupted one") {
  const fs::path a = scratch("whole");
  const rub::Case ca = load(kGap, a);
  REQUIRE(rub::run_transient_job(ca, {}).exit_code == 0);

  const fs::path b = scratch("interrupted");
  const rub::Case cb = load(kGap, b);
  std::atomic<bool> stop{false};
  rub::TransientJobOptions o;
  o.stop = &stop;
  o.on_step = [&](double t) {
    if (t > 23.3) stop = true;  // between checkpoints (every 7 s)
  };
  const rub::TransientJobResult r1 = rub::run_transient_job(cb, o);
  CHECK(r1.exit_code == 130);
  CHECK(r1.summary.status == "interrupted");
  CHECK(r1.summary.t_end < 24.0);
  CHECK(slurp(b / "out/summary.json").find("\"status\": \"interrupted\"") != std::string::npos);
  REQUIRE(fs::exists(b / "out/checkpoint.bin"));

  rub::TransientJobOptions again;
  again.restart = true;
  const rub::TransientJobResult r2 = rub::run_transient_job(cb, again);
  REQUIRE(r2.exit_code == 0);
  const Table ha = read_csv(a / "out/history.csv"), hb = read_csv(b / "out/history.csv");
  REQUIRE(ha.header == hb.header);
  REQUIRE(ha.header.size() == 7);  // t theta omega q1 q1:v element.1:force element.1:contact
  REQUIRE(ha.rows.size() == 1201);
  REQUIRE(hb.rows.size() == ha.rows.size());
  double worst = 0.0, peak = 0.0;
  for (size_t k = 0; k < ha.rows.size(); ++k)
    for (size_t j = 0; j < ha.header.size(); ++j) {
      worst = std::max(worst, std::abs(ha.rows[k][j] - hb.rows[k][j]));
      peak = std::max(peak, std::abs(ha.rows[k][j]));
    }
  CHECK(worst <= 1e-9 * peak);
  CHECK(r2.summary.steps == rub::run_transient_job(ca, {}).summary.steps);
  // Restarting a finished run changes nothing and reports the same counts.
  const rub::TransientJobResult r3 = rub::run_transient_job(cb, again);
  CHECK(r3.exit_code == 0);
  CHECK(r3.summary.steps == r2.summary.steps);
  CHECK(read_csv(b / "out/history.csv").rows.size() == ha.rows.size());
  // The stop really made contact: the probe saw the gap closed.
  double contacts = 0.0;
  for (const auto& row : ha.rows) contacts += row[ha.column("element.1:contact")];
  CHECK(contacts > 10.0);
  // summary.json counts the gap spring's contact events as one point of element 1,
  // the same after the restart as in the uninterrupted run.
  const std::string per_point = "\"contact_events_per_point\": {\"element.1\": {\"contact\": " +
                                std::to_string(r2.summary.contact_events) + "}}";
  CHECK(r2.summary.contact_events > 10);
  CHECK(slurp(a / "out/summary.json").find(per_point) != std::string::npos);
  CHECK(slurp(b / "out/summary.json").find(per_point) != std::string::npos);
}

TEST_CASE("a seed point on the forced steady state stays on it; fft.csv gives its amplitude") {
  // m q'' + c q' + k q = F cos(w t): steady state a cos + b sin.
  const double m = 2.0, k = 800.0, c = 4.0, F = 3.0, w = 2 * M_PI * 2.0;
  const double D = (k - m * w * w) * (k - m * w * w) + (c * w) * (c * w);
  const double a = F * (k - m * w * w) / D, b = F * c * w / D;
  const std::string text = R"(title = "forced oscillator"
[model]
mass = [[2.0]]
stiffness = [[800.0]]
dofs = ["q1"]
[speed]
hz = 2.0
[[element]]
type = "dashpot"
dof = "q1"
c = 4.0
[[element]]
type = "harmonic_force"
dof = "q1"
amplitude = 3.0
[timedomain]
duration = 5.0
dt_max = 1.0e-3
tolerance = 1.0e-9
[output]
interval = 1.0e-3
fft_channels = ["q1"]
fft_end = 4.999
)";
  rub::HarmonicPoint p;
  p.omega = w;
  p.harmonics = 1;
  p.labels = {"q1"};
  p.coefficients.resize(1, 3);
  p.coefficients << 0.0, a, b;
  const fs::path d = scratch("seed");
  rub::write_point_file(d / "0001.toml", p);
  const rub::Case cs = load(text, d);
  rub::TransientJobOptions o;
  o.seed = d / "0001.toml";
  REQUIRE(rub::run_transient_job(cs, o).exit_code == 0);
  const Table h = read_csv(d / "out/history.csv");
  const double amplitude = std::hypot(a, b);
  double worst = 0.0;
  for (const auto& row : h.rows)
    worst = std::max(worst, std::abs(row[3] - (a * std::cos(w * row[0]) + b * std::sin(w * row[0]))));
  CHECK(worst < 1e-5 * amplitude);
  // From rest instead, the free transient (decay time m / c * 2 = 1 s) is visible.
  const fs::path r = scratch("rest");
  REQUIRE(rub::run_transient_job(load(text, r), {}).exit_code == 0);
  const Table hr = read_csv(r / "out/history.csv");
  double early = 0.0;
  for (size_t i = 0; i < 500; ++i)
    early = std::max(early, std::abs(hr.rows[i][3] - (a * std::cos(w * hr.rows[i][0]) +
                                                       b * std::sin(w * hr.rows[i][0]))));
  CHECK(early > 0.1 * amplitude);

  // fft.csv over [0, 4.999]: 5000 rows, bins of 0.2 Hz, the forcing on bin 10.
  const Table f = read_csv(d / "out/fft.csv");
  REQUIRE(f.header == std::vector<std::string>{"frequency_hz", "q1"});
  REQUIRE(f.rows.size() == 2501);
  CHECK(f.rows[10][0] == doctest::Approx(2.0).epsilon(1e-12));
  CHECK(f.rows[10][1] == doctest::Approx(amplitude).epsilon(1e-5));
  CHECK(f.rows[20][1] < 1e-4 * amplitude);
}

TEST_CASE("the Jeffcott example without contact reaches the closed-form unbalance response") {
  // Clearance out of reach: m x'' + c x' + k x = m e W^2 (cos W t, sin W t),
  // c = beta k = 300 N s/m; |x| = m e W^2 / sqrt((k - m W^2)^2 + (c W)^2) = 1.6914e-4 m.
  const fs::path d = scratch("jeffcott");
  rub::LoadOptions o;
  o.purpose = rub::CasePurpose::transient;
  o.output_dir = d;
  o.overrides = {"element.2.clearance=1.0", "timedomain.duration=1.0", "timedomain.tolerance=1e-8",
                 "output.fft_start=0.5"};
  const rub::Case c = rub::load_case(fs::path(RUB_EXAMPLES_DIR) / "jeffcott_snub.toml", o);
  REQUIRE(rub::run_transient_job(c, {}).exit_code == 0);
  const Table h = read_csv(d / "history.csv");
  const double W = 280.0, expected = 5e-4 * W * W / std::hypot(1e6 - 10.0 * W * W, 300.0 * W);
  double lo = 1.0, hi = 0.0;
  for (const auto& row : h.rows) {
    CHECK(row[1] == doctest::Approx(W * row[0]).epsilon(1e-14));  // theta
    CHECK(row[2] == W);                                           // omega
    if (row[0] < 0.6) continue;  // the free transient decays as exp(-15 t)
    const double r = std::hypot(row[h.column("disk.x")], row[h.column("disk.y")]);
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  CHECK(lo == doctest::Approx(expected).epsilon(1e-3));  // a circular orbit ...
  CHECK(hi == doctest::Approx(expected).epsilon(1e-3));  // ... of the closed-form radius
  for (const auto& row : h.rows) CHECK(row[h.column("element.2:normal_force")] == 0.0);
}

TEST_CASE("a sweep normalised to a mode: the reference in case.toml and summary.json") {
  // The oscillator's mode is at 20 rad/s; rate 0.5 of it per second: 18 -> 22 rad/s
  // at 10 rad/s^2 over 0.4 s.
  const fs::path d = scratch("sweep_mode");
  std::string text = kOscillator;
  text.replace(text.find("omega = 0.0"), 11,
               "schedule = \"sweep\"\nrate = 0.5\nfrom_omega = 18.0\nto_omega = 22.0\n"
               "reference_mode = 1");
  text.replace(text.find("duration = 1.0"), 14, "duration = 0.4");
  const rub::Case c = load(text, d);
  REQUIRE(rub::run_transient_job(c, {}).exit_code == 0);
  const Table h = read_csv(d / "out/history.csv");
  CHECK(h.rows.back()[2] == doctest::Approx(22.0).epsilon(1e-12));
  CHECK(h.rows[20][2] == doctest::Approx(18.0 + 10.0 * h.rows[20][0]).epsilon(1e-12));
  const std::string s = slurp(d / "out/summary.json");
  CHECK(s.find("\"sweep_rate\": 0.5,") != std::string::npos);
  CHECK(number_after(s, "\"sweep_reference_omega\": ") == doctest::Approx(20.0).epsilon(1e-12));
  CHECK(s.find("\"sweep_reference\": \"mode 1 (3.18") != std::string::npos);
  CHECK(s.find("\"notes\": [],") != std::string::npos);
  // The resolved case records the speed beside the mode and reloads to the same sweep.
  const std::string resolved = slurp(d / "out/case.toml");
  CHECK(number_after(resolved, "reference_omega = ") == doctest::Approx(20.0).epsilon(1e-12));
  CHECK(resolved.find("reference_mode = 1") != std::string::npos);
  rub::LoadOptions o;
  o.purpose = rub::CasePurpose::transient;
  const rub::Case again = rub::load_case(d / "out/case.toml", o);
  CHECK(again.schedule->at(0.3).omega == doctest::Approx(21.0).epsilon(1e-12));
  // With a stiffer model the recorded speed no longer holds: said, not silently re-derived.
  o.overrides = {"model.stiffness=[[1800.0]]"};
  CHECK_THROWS_WITH_AS(rub::load_case(d / "out/case.toml", o),
                       doctest::Contains("disagrees with reference_mode = 1"), rub::InputError);
}

TEST_CASE("notes: a run says what it approximates, in summary.json and once on stderr") {
  // A blade DOF coupled to a rotor DOF in K, with a modulus table on the blade:
  // the coupling entries scale by sqrt(f_E), which the run notes.
  const fs::path d = scratch("notes");
  const std::string text = R"(title = "coupled blade"
[model]
mass = [[1.0, 0.0], [0.0, 1.0]]
stiffness = [[2.0e4, -1.0e3], [-1.0e3, 1.0e4]]
dofs = ["disk.x", "tip.x"]
partitions = ["rotor", "blade1"]
modulus = { omega = [0.0, 100.0], factor = [1.0, 0.9] }
[speed]
omega = 50.0
[initial]
displacement = { "tip.x" = 1.0e-3 }
[timedomain]
duration = 0.05
)";
  const rub::Case c = load(text, d);
  REQUIRE(c.notes.size() == 1);
  CHECK(c.notes[0].find("those coupling entries are scaled by sqrt(E(W)/E0)") != std::string::npos);
  std::ostringstream err;
  auto* old = std::cerr.rdbuf(err.rdbuf());
  const int code = rub::run_transient_job(c, {}).exit_code;
  std::cerr.rdbuf(old);
  REQUIRE(code == 0);
  const std::string said = err.str();
  CHECK(said.find("rubtm: note: [model] modulus:") == 0);
  CHECK(said.find("rubtm: note:", 1) == std::string::npos);  // once
  const std::string s = slurp(d / "out/summary.json");
  CHECK(s.find("\"notes\": [\"[model] modulus: the stiffness couples the 1 DOFs") !=
        std::string::npos);
  // The default partitions the factor scales are in the resolved case.
  CHECK(slurp(d / "out/case.toml").find("partitions = [\"blade\"] }") != std::string::npos);
}

TEST_CASE("a step collapse stops the run with exit 1; what was written stays valid") {
  const fs::path d = scratch("collapse");
  // The error tolerance cannot be met with steps of at least dt_min = dt_max / 2.
  const rub::Case c = load(kGap, d, {"timedomain.tolerance=1e-14", "timedomain.dt_min=0.01"});
  const rub::TransientJobResult r = rub::run_transient_job(c, {});
  CHECK(r.exit_code == 1);
  CHECK(r.summary.status == "step collapse");
  CHECK(slurp(d / "out/summary.json").find("\"status\": \"step collapse\"") != std::string::npos);
  const Table h = read_csv(d / "out/history.csv");
  REQUIRE_FALSE(h.rows.empty());
  for (size_t k = 0; k < h.rows.size(); ++k) {
    CHECK(h.rows[k].size() == h.header.size());
    CHECK(h.rows[k][0] == doctest::Approx(0.05 * static_cast<double>(k)));
  }
  CHECK(h.rows.back()[0] <= r.summary.t_end + 1e-12);
}

namespace {

pid_t spawn_rubtm(const std::vector<std::string>& args, const fs::path& out_file) {
  return rub::test::spawn(RUB_RUBTM, args, out_file);
}

}  // namespace

TEST_CASE("rubtm: SIGINT stops at the end of a step with exit 130; --restart continues") {
  const fs::path d = scratch("signal");
  // A long run: 20000 s of simulated time with steps of at most 1 ms.
  std::ofstream(d / "case.toml") << kGap;
  const std::vector<std::string> sets = {"--set", "timedomain.duration=20000", "--set",
                                         "timedomain.dt_max=1e-3", "--set",
                                         "output.checkpoint_interval=10000"};
  std::vector<std::string> args = {(d / "case.toml").string(), "-o", (d / "out").string()};
  args.insert(args.end(), sets.begin(), sets.end());
  const pid_t pid = spawn_rubtm(args, d / "stdout.txt");
  // Wait until it has written some rows, then interrupt.
  for (int i = 0; i < 400 && (!fs::exists(d / "out/history.csv") ||
                              fs::file_size(d / "out/history.csv") < 20000);
       ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  REQUIRE(kill(pid, SIGINT) == 0);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 130);
  CHECK(slurp(d / "out/summary.json").find("\"status\": \"interrupted\"") != std::string::npos);
  CHECK(fs::exists(d / "out/checkpoint.bin"));
  const std::string out = slurp(d / "stdout.txt");
  CHECK(out.find("interrupted") != std::string::npos);
  CHECK(out.find('\r') == std::string::npos);  // no progress line when stdout is not a terminal

  // A restart with another case is refused (exit 2) ...
  std::vector<std::string> bad = {(d / "case.toml").string(), "--restart", (d / "out").string(),
                                  "--set", "timedomain.duration=10"};
  const pid_t p2 = spawn_rubtm(bad, d / "stdout2.txt");
  REQUIRE(waitpid(p2, &status, 0) == p2);
  CHECK(WEXITSTATUS(status) == 2);
  CHECK(slurp(d / "stdout2.txt").find("differs") != std::string::npos);
  // ... the same case continues (interrupted again so the test stays short).
  std::vector<std::string> good = {(d / "case.toml").string(), "--restart", (d / "out").string()};
  good.insert(good.end(), sets.begin(), sets.end());
  const auto rows_before = fs::file_size(d / "out/history.csv");
  const pid_t p3 = spawn_rubtm(good, d / "stdout3.txt");
  for (int i = 0; i < 400 && fs::file_size(d / "out/history.csv") < rows_before + 20000; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  REQUIRE(kill(p3, SIGTERM) == 0);
  REQUIRE(waitpid(p3, &status, 0) == p3);
  CHECK(WEXITSTATUS(status) == 130);
  const Table h = read_csv(d / "out/history.csv");
  for (size_t k = 1; k < h.rows.size(); ++k) CHECK(h.rows[k][0] == doctest::Approx(k * 0.05));
}

TEST_CASE("rubtm shows progress on a terminal, and not with --quiet") {
  const fs::path d = scratch("tty");
  std::ofstream(d / "case.toml") << kGap;
  for (bool quiet : {false, true}) {
    CAPTURE(quiet);
    int master = -1;
    const pid_t pid = forkpty(&master, nullptr, nullptr, nullptr);
    REQUIRE(pid >= 0);
    if (pid == 0) {
      // A run of a few seconds, long enough for the progress line: the error per 0.1 s
      // (over the default error_time, the whole 3000 s, it takes ten times as long).
      std::vector<std::string> args = {RUB_RUBTM, (d / "case.toml").string(), "-o",
                                        (d / "out").string(), "--set", "timedomain.duration=3000",
                                        "--set", "timedomain.error_time=0.1"};
      if (quiet) args.push_back("--quiet");
      std::vector<char*> argv;
      for (auto& x : args) argv.push_back(x.data());
      argv.push_back(nullptr);
      execv(RUB_RUBTM, argv.data());
      _exit(127);
    }
    std::string text;
    char buf[4096];
    for (;;) {
      const ssize_t n = read(master, buf, sizeof(buf));
      if (n <= 0) break;
      text.append(buf, static_cast<size_t>(n));
    }
    int status = 0;
    REQUIRE(waitpid(pid, &status, 0) == pid);
    close(master);
    CHECK(WEXITSTATUS(status) == 0);
    if (quiet) {
      CHECK(text.empty());
    } else {
      CHECK(text.find("steps/s") != std::string::npos);
      CHECK(text.find("s left") != std::string::npos);
      CHECK(text.find("of 3000 s") != std::string::npos);
    }
  }
}
