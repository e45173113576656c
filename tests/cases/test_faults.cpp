// Faults a long unattended run meets (issue 15, items 2 and 6):
//  - an element that returns NaN or Inf from some time on: the marcher retries
//    with shorter steps, then stops with a message naming the element and the
//    time, exit code 1, and every file written so far is valid;
//  - SIGINT and SIGTERM at random moments (5 each; test_faults_long: 20):
//    valid outputs (whole CSV rows, summary.json "interrupted"), and --restart
//    reproduces the uninterrupted run bit for bit;
//  - SIGKILL at random moments (3; long: 10): the last checkpoint restarts (the
//    dead run's lock is taken over with a note), again bit for bit;
//  - a second rubtm or rubhb into the folder of a running one: exit 2.
// The moments come from a seeded generator (RUB_FAULT_SEED overrides the seed);
// each is printed, so a failure can be replayed.
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <thread>

#include "gap_oscillator_case.hpp"
#include "rub/cases/case.hpp"
#include "rub/cases/output_folder.hpp"
#include "rub/cases/transient_job.hpp"
#include "scratch.hpp"
#include "spawn.hpp"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

fs::path scratch(const std::string& name) {
  return rub::test::scratch_dir("rub_test_faults_", name);
}

using rub::test::slurp;

// history.csv as a reader sees it: a header, then whole rows of as many numbers,
// at t = k * interval. Returns the number of rows; fails the test otherwise.
long check_history(const fs::path& p, double interval) {
  std::istringstream in(slurp(p));
  std::string line;
  REQUIRE(std::getline(in, line));
  REQUIRE(line.rfind("t,theta,omega", 0) == 0);
  const auto columns = std::count(line.begin(), line.end(), ',') + 1;
  long rows = 0;
  while (std::getline(in, line)) {
    REQUIRE(std::count(line.begin(), line.end(), ',') + 1 == columns);
    std::istringstream fields(line);
    std::string f;
    std::vector<double> row;
    while (std::getline(fields, f, ',')) {
      size_t used = 0;
      row.push_back(std::stod(f, &used));
      REQUIRE(used == f.size());
    }
    REQUIRE(std::abs(row[0] - static_cast<double>(rows) * interval) <= 1e-9 * (1.0 + row[0]));
    ++rows;
  }
  const std::string all = slurp(p);
  REQUIRE(!all.empty());
  REQUIRE(all.back() == '\n');
  return rows;
}

// summary.json is whole (an object from "{" to "}") and gives this status.
void check_summary(const fs::path& p, const std::string& status) {
  const std::string s = slurp(p);
  REQUIRE(s.size() > 4);
  CHECK(s.front() == '{');
  CHECK(s.substr(s.size() - 2) == "}\n");
  CHECK(s.find("\"status\": \"" + status + "\"") != std::string::npos);
}

// A count from summary.json ("steps": 123).
long summary_count(const fs::path& p, const std::string& key) {
  const std::string s = slurp(p);
  const auto at = s.find("\"" + key + "\": ");
  REQUIRE(at != std::string::npos);
  return std::stol(s.substr(at + key.size() + 4));
}

using rub::test::spawn;
using rub::test::wait_for;

int run(const std::vector<std::string>& args, const fs::path& out_file) {
  return rub::test::run(RUB_RUBTM, args, out_file);
}

// The Jeffcott example (unbalance, snubber ring with friction: contact events
// and a non-smooth force), 0.6 s with checkpoints every 0.1 s.
std::vector<std::string> jeffcott_args(const fs::path& out) {
  return {RUB_EXAMPLES_DIR "/jeffcott_snub.toml",
          "-o",
          out.string(),
          "--quiet",
          "--set",
          "timedomain.duration=0.6",
          "--set",
          "output.checkpoint_interval=0.1"};
}

std::vector<std::string> restart_args(const fs::path& out) {
  std::vector<std::string> a = jeffcott_args(out);
  a[1] = "--restart";
  return a;
}

// Moments per signal: RUB_FAULT_MOMENTS (test_faults_long: 20), else 5; SIGKILLs: half as many.
int fault_moments() {
  const char* env = std::getenv("RUB_FAULT_MOMENTS");
  const int n = env ? std::atoi(env) : 5;
  return n > 0 ? n : 5;
}

// Runs the uninterrupted reference into `out`; returns the wall time from the
// spawn to the first checkpoint (the run has begun) and to the end.
std::pair<double, double> reference_run(const fs::path& out, const fs::path& said) {
  const auto t0 = Clock::now();
  const pid_t pid = spawn(RUB_RUBTM, jeffcott_args(out), said);
  double begun = 0.0;
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (begun == 0.0 && fs::exists(out / "checkpoint.bin"))
      begun = std::chrono::duration<double>(Clock::now() - t0).count();
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  return {begun > 0.0 ? begun : 0.5 * wall, wall};
}

// Sends `sig` to a run at a random moment drawn by `random`: one time in five
// during its start-up (from the spawn up to when the reference run had begun,
// so the signal may come before main()), the others once the run has begun
// (its first checkpoint, at t = 0, exists), anywhere in the reference run's
// remaining time. Timing from the run's own start rather than from the spawn
// keeps the moments inside the run on a loaded machine, where starting a
// process can take longer than the whole reference run. Returns the moment
// drawn, in [0, 1): below 0.2 the start-up, above it the run.
double signal_at_random_moment(pid_t pid, const fs::path& out, int sig, std::mt19937& random,
                               double begun, double wall) {
  const double u = std::uniform_real_distribution<double>(0.0, 1.0)(random);
  constexpr double kStartUp = 0.2;
  if (u < kStartUp) {
    std::this_thread::sleep_for(std::chrono::duration<double>(u / kStartUp * begun));
  } else {
    // Until the first checkpoint, or the process has ended (looked at, not reaped).
    const auto give_up = Clock::now() + std::chrono::seconds(120);
    siginfo_t info{};
    while (!fs::exists(out / "checkpoint.bin") && Clock::now() < give_up) {
      info.si_pid = 0;
      if (waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
          info.si_pid == pid)
        break;
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
    std::this_thread::sleep_for(
        std::chrono::duration<double>((u - kStartUp) / (1.0 - kStartUp) * (wall - begun)));
  }
  kill(pid, sig);
  return u;
}

unsigned fault_seed() {
  const char* env = std::getenv("RUB_FAULT_SEED");
  return env ? static_cast<unsigned>(std::strtoul(env, nullptr, 10)) : 20240515u;
}

// A spring to ground on one DOF that returns NaN (or Inf) from t_bad on.
class PoisonAfter final : public rub::Element {
 public:
  PoisonAfter(rub::Index dof, double t_bad, double bad) : dof_{dof}, t_bad_(t_bad), bad_(bad) {}
  std::span<const rub::Index> dofs() const override { return dof_; }
  rub::Traits traits() const override { return {}; }
  rub::Status evaluate(const rub::Step& step, rub::ConstVec q, rub::ConstVec, const rub::History*,
                       rub::Vec force, rub::Mat* dfdq, rub::Mat* dfdv,
                       rub::History*) const override {
    const bool poisoned = step.to.t >= t_bad_;
    force(0) = poisoned ? bad_ : -10.0 * q(0);
    if (dfdq) (*dfdq)(0, 0) = -10.0;
    if (dfdv) (*dfdv)(0, 0) = 0.0;
    return rub::Status::ok;
  }
  std::string describe() const override { return "element 4 (poison_test)"; }

 private:
  rub::Index dof_[1];
  double t_bad_, bad_;
};

const std::string kGap = rub::test::gap_oscillator_case(
    "duration = 20.0\ndt_max = 0.02\ntolerance = 1.0e-7\n",
    "interval = 0.05\nchannels = [\"q1\", \"q1:v\"]\nfft_channels = [\"q1\"]\ncheckpoint_interval = 3.0\n");

}  // namespace

TEST_CASE("an element returning NaN or Inf: retried, then a failure naming it and the time") {
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    CAPTURE(bad);
    const fs::path d = scratch(std::isnan(bad) ? "nan" : "inf");
    std::ofstream(d / "case.toml") << kGap;
    rub::LoadOptions o;
    o.purpose = rub::CasePurpose::transient;
    o.output_dir = d / "out";
    rub::Case c = rub::load_case(d / "case.toml", o);
    const double t_bad = 7.3;
    c.elements.push_back(std::make_unique<PoisonAfter>(0, t_bad, bad));
    c.element_types.push_back("poison_test");
    const rub::TransientJobResult r = rub::run_transient_job(c, {});
    CHECK(r.exit_code == 1);
    CHECK(r.summary.status == "step collapse");
    MESSAGE(r.summary.message);
    CHECK(r.summary.message.find("element 4 (poison_test)") != std::string::npos);
    CHECK(r.summary.message.find("non-finite") != std::string::npos);
    // It retried: steps were rejected, down to dt_min, before giving up.
    CHECK(r.summary.rejected_steps >= 20);
    // The time named is the last accepted time, just before t_bad.
    CHECK(r.summary.t_end <= t_bad);
    CHECK(r.summary.t_end >= t_bad - 0.02);
    const auto at = r.summary.message.find("at t = ");
    REQUIRE(at != std::string::npos);
    CHECK(std::stod(r.summary.message.substr(at + 7)) == doctest::Approx(r.summary.t_end));
    // Every output so far is valid: whole rows up to the failure, the summary, the case.
    check_summary(d / "out/summary.json", "step collapse");
    const long rows = check_history(d / "out/history.csv", 0.05);
    // Rows up to t_end, and one within the history writer's slack (1e-12 of t) past it:
    // the step may end a few 1e-12 s short of the row at t_bad.
    const double reached = r.summary.t_end + 1e-12 * std::max(1.0, r.summary.t_end);
    CHECK(rows == static_cast<long>(std::floor(reached / 0.05)) + 1);
    CHECK(fs::exists(d / "out/case.toml"));
    CHECK_FALSE(fs::exists(d / "out" / rub::OutputLock::kFileName));  // released
    // The last checkpoint (t = 6 s) still restarts, to the same failure.
    rub::TransientJobOptions again;
    again.restart = true;
    const rub::TransientJobResult r2 = rub::run_transient_job(c, again);
    CHECK(r2.exit_code == 1);
    CHECK(r2.summary.t_end == r.summary.t_end);
    CHECK(check_history(d / "out/history.csv", 0.05) == rows);
  }
}

TEST_CASE("a second rubtm or rubhb into the folder of a running rubtm is refused with exit 2") {
  const fs::path d = scratch("second");
  std::ofstream(d / "case.toml") << kGap;
  const std::vector<std::string> long_run = {
      (d / "case.toml").string(), "-o", (d / "out").string(), "--quiet", "--set",
      "timedomain.duration=1e6"};
  const pid_t first = spawn(RUB_RUBTM, long_run, d / "first.txt");
  for (int i = 0; i < 1000 && !fs::exists(d / "out/history.csv"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  REQUIRE(fs::exists(d / "out" / rub::OutputLock::kFileName));
  for (const char* program : {RUB_RUBTM, RUB_RUBHB}) {
    CAPTURE(program);
    const int code = wait_for(
        spawn(program, {(d / "case.toml").string(), "-o", (d / "out").string()}, d / "second.txt"));
    CHECK(code == 2);
    const std::string said = slurp(d / "second.txt");
    MESSAGE(said);
    CHECK(said.find("in use by rubtm (pid " + std::to_string(first)) != std::string::npos);
  }
  // The refused runs changed nothing: the first still runs and stops cleanly.
  REQUIRE(kill(first, SIGINT) == 0);
  CHECK(wait_for(first) == 130);
  check_summary(d / "out/summary.json", "interrupted");
  check_history(d / "out/history.csv", 0.05);
}

TEST_CASE("SIGINT and SIGTERM at random moments; --restart reproduces the run bit for bit") {
  const int moments = fault_moments();
  const fs::path d = scratch("signals");
  const auto [begun, wall] = reference_run(d / "reference", d / "reference.txt");
  const std::string reference = slurp(d / "reference/history.csv");
  const std::string reference_fft = slurp(d / "reference/fft.csv");
  const long steps = summary_count(d / "reference/summary.json", "steps");
  std::mt19937 random(fault_seed());
  int interrupted = 0, finished = 0, early = 0;
  for (const int sig : {SIGINT, SIGTERM}) {
    // Until `moments` signals have hit the run itself (one can also come before
    // main() installs its handlers, or after the run has finished).
    int hits = 0;
    for (int k = 0; hits < moments && k < 10 * moments; ++k) {
      CAPTURE(sig);
      CAPTURE(k);
      const fs::path out = d / ("run" + std::to_string(sig) + "_" + std::to_string(k));
      const pid_t pid = spawn(RUB_RUBTM, jeffcott_args(out), out.string() + ".txt");
      const double at = signal_at_random_moment(pid, out, sig, random, begun, wall);
      CAPTURE(at);
      const int code = wait_for(pid);
      // Before main() installs its handlers the signal ends the process, which
      // has then written nothing; after the run has finished and the handlers
      // are restored it ends the process too, with the results whole (checked
      // below); in between the run ends cleanly.
      if (code == -sig && !fs::exists(out)) {
        ++early;
        continue;
      }
      REQUIRE((code == 130 || code == 0 || code == -sig));
      if (code != 130) {  // it had finished
        ++finished;
      } else {
        ++interrupted;
        ++hits;
        check_summary(out / "summary.json", "interrupted");
        check_history(out / "history.csv", 1e-4);
        REQUIRE(run(restart_args(out), out.string() + "_restart.txt") == 0);
      }
      check_summary(out / "summary.json", "ok");
      CHECK(slurp(out / "history.csv") == reference);  // bit for bit
      CHECK(slurp(out / "fft.csv") == reference_fft);
      CHECK(summary_count(out / "summary.json", "steps") == steps);
      fs::remove_all(out);
    }
    CHECK(hits == moments);
  }
  MESSAGE("reference run " << wall << " s (begun after " << begun << " s); " << interrupted
                           << " interrupted and restarted, " << finished
                           << " finished before the signal, " << early << " stopped before main()");
}

TEST_CASE("SIGKILL at random moments: the last checkpoint restarts, bit for bit") {
  const fs::path d = scratch("kill");
  const auto [begun, wall] = reference_run(d / "reference", d / "reference.txt");
  const std::string reference = slurp(d / "reference/history.csv");
  std::mt19937 random(fault_seed() + 1);
  const int kills = (fault_moments() + 1) / 2;
  int killed = 0;
  for (int k = 0; killed < kills && k < 10 * kills; ++k) {
    CAPTURE(k);
    const fs::path out = d / ("run" + std::to_string(k));
    const pid_t pid = spawn(RUB_RUBTM, jeffcott_args(out), out.string() + ".txt");
    const double at = signal_at_random_moment(pid, out, SIGKILL, random, begun, wall);
    CAPTURE(at);
    const int code = wait_for(pid);
    REQUIRE((code == -SIGKILL || code == 0));
    if (code == 0 || !fs::exists(out / "checkpoint.bin")) continue;  // done, or not begun
    ++killed;
    // Killed while it held the folder (not in its last instants, after the release):
    // the restart takes the dead run's lock over and says so.
    const bool held = fs::exists(out / rub::OutputLock::kFileName);
    const fs::path said = out.string() + "_restart.txt";
    REQUIRE(run(restart_args(out), said) == 0);
    if (held)
      CHECK(slurp(said).find("took over the stale lock of rubtm (pid " + std::to_string(pid)) !=
            std::string::npos);
    check_summary(out / "summary.json", "ok");
    CHECK(slurp(out / "history.csv") == reference);
    fs::remove_all(out);
  }
  MESSAGE(killed << " runs killed and restarted");
  CHECK(killed == kills);
}
