// rubhb against NLvib (issue 13 item 5; printed, never asserted): NLvib's
// Duffing FRF with its own example parameters (H = 7, Om 0.5 .. 1.6; the case
// data/examples/nlvib_duffing.toml) computed by rubhb and, when Octave and an
// NLvib copy are present (the environment variable NLVIB_DIR naming its folder;
// NLvib is GPL and never vendored: fetch it, and under Octave 7 patch its
// SRC/solve_and_continue.m to optimset("fsolve")), by NLvib through
// bench_nlvib_duffing.m. Prints both in CPU time side by side: the whole curve,
// per point, the ratios, and the peak amplitude of the first harmonic (a
// parabola in arc length through the largest point and its neighbours, the same
// rule on both curves) with their difference.
//
// rubhb is timed two ways, the best (and the median) of `repeats` runs each
// (in-process CPU time; NLvib: one run, Octave's cputime around its curve):
//   job:    the case loaded and run as `rubhb CASE` runs it (run_harmonic_job:
//           frf.csv, case.toml and summary.json written to a scratch folder);
//   solver: run_harmonic on the loaded case (the curve only, as NLvib's time is
//           its solve_and_continue only, Octave's start-up excluded).
// Run: bench_nlvib CASE [OCTAVE_SCRIPT] [repeats]

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "rub/cases/case.hpp"
#include "rub/cases/harmonic_job.hpp"
#include "rub/harmonic/continuation.hpp"
#include "rub/harmonic/solution.hpp"
#include "rub/harmonic/version.hpp"

using namespace rub;

namespace {

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double load_average() {
  double l[1] = {0.0};
  return getloadavg(l, 1) == 1 ? l[0] : -1.0;
}

struct Peak {
  double amplitude = 0.0, omega = 0.0;
};

// The peak of a(s) by a parabola through the largest point and its neighbours,
// s the arc length in (omega, a); omega interpolated the same way.
Peak parabola_peak(const std::vector<double>& om, const std::vector<double>& a) {
  const size_t n = a.size();
  if (n < 3) return {};
  size_t i = static_cast<size_t>(std::max_element(a.begin(), a.end()) - a.begin());
  i = std::clamp<size_t>(i, 1, n - 2);
  std::vector<double> s(n, 0.0);
  for (size_t k = 1; k < n; ++k) s[k] = s[k - 1] + std::hypot(om[k] - om[k - 1], a[k] - a[k - 1]);
  // Lagrange parabola through (s_j - s_i, y_j), j = i-1, i, i+1.
  const double x0 = s[i - 1] - s[i], x2 = s[i + 1] - s[i];
  auto fit = [&](const std::vector<double>& y, double* c2, double* c1, double* c0) {
    const double y0 = y[i - 1], y1 = y[i], y2 = y[i + 1];
    // y = c2 x^2 + c1 x + c0 through (x0, y0), (0, y1), (x2, y2).
    *c0 = y1;
    const double d0 = (y0 - y1) / x0, d2 = (y2 - y1) / x2;
    *c2 = (d2 - d0) / (x2 - x0);
    *c1 = d0 - *c2 * x0;
  };
  double a2, a1, a0, o2, o1, o0;
  fit(a, &a2, &a1, &a0);
  fit(om, &o2, &o1, &o0);
  // The vertex, when it lies between the neighbours (else the largest point).
  double x = a2 < 0.0 ? -a1 / (2.0 * a2) : 0.0;
  if (!(x >= x0 && x <= x2)) x = 0.0;
  return {a2 * x * x + a1 * x + a0, o2 * x * x + o1 * x + o0};
}

struct NlvibRun {
  bool ran = false;
  std::string why;
  long points = 0;
  double cpu_s = 0.0, wall_s = 0.0;
  Peak peak;
};

NlvibRun run_nlvib(const std::string& script) {
  NlvibRun out;
  const char* dir = std::getenv("NLVIB_DIR");
  if (!dir || !*dir) {
    out.why = "NLVIB_DIR is not set";
    return out;
  }
  if (!std::filesystem::exists(std::filesystem::path(dir) / "SRC" / "solve_and_continue.m")) {
    out.why = std::string("NLVIB_DIR = ") + dir + " holds no SRC/solve_and_continue.m";
    return out;
  }
  if (std::system("command -v octave > /dev/null 2>&1") != 0) {
    out.why = "octave is not installed";
    return out;
  }
  const std::string cmd = "octave --no-gui --norc -q '" + script + "' 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) {
    out.why = "cannot run octave";
    return out;
  }
  std::array<char, 512> line{};
  while (std::fgets(line.data(), line.size(), p)) {
    std::istringstream in(line.data());
    std::string tag, what;
    in >> tag >> what;
    if (tag != "nlvib") continue;
    if (what == "points") {
      std::string k;
      in >> out.points >> k >> out.cpu_s >> k >> out.wall_s;
      out.ran = out.points > 0;
    } else if (what == "peak") {
      std::string at;
      in >> out.peak.amplitude >> at >> out.peak.omega;
    }
  }
  const int rc = pclose(p);
  if (!out.ran) out.why = "octave ended (status " + std::to_string(rc) + ") without NLvib's figures";
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_nlvib CASE [OCTAVE_SCRIPT] [repeats]\n");
    return 2;
  }
  const std::filesystem::path case_file = argv[1];
  const std::string script = argc > 2 ? argv[2] : "";
  const int repeats = argc > 3 ? std::max(1, std::atoi(argv[3])) : 20;
  char tmpl[] = "/tmp/bench_nlvib.XXXXXX";
  const char* scratch = mkdtemp(tmpl);
  if (!scratch) {
    std::perror("mkdtemp");
    return 1;
  }
  std::printf("rubhb against NLvib, Duffing FRF (%s; %s), load %.1f\n", case_file.c_str(),
              harmonic_backend(), load_average());

  // rubhb, the solver: the curve and its peak.
  LoadOptions lo;
  lo.purpose = CasePurpose::harmonic;
  lo.output_dir = scratch;
  const Case c = load_case(case_file, lo);
  std::vector<double> om, a, solver_runs, job_runs;
  HarmonicSummary summary;
  for (int r = 0; r < repeats; ++r) {
    om.clear(), a.clear();
    const double c0 = cpu_seconds();
    summary = run_harmonic(*c.model, c.all_elements(), c.harmonic, [&](const Solution& s) {
      om.push_back(s.omega);
      a.push_back(std::hypot(s.coefficients(0, cosine_column(1)), s.coefficients(0, sine_column(1))));
    });
    solver_runs.push_back(cpu_seconds() - c0);
  }
  // rubhb, the job: as `rubhb CASE` (load, run, write frf.csv / summary.json).
  int job_status = 0;
  for (int r = 0; r < repeats; ++r) {
    const double c0 = cpu_seconds();
    const Case cj = load_case(case_file, lo);
    HarmonicJobOptions jo;
    jo.quiet = true;
    job_status = run_harmonic_job(cj, jo).exit_code;
    job_runs.push_back(cpu_seconds() - c0);
  }
  std::sort(solver_runs.begin(), solver_runs.end());
  std::sort(job_runs.begin(), job_runs.end());
  const double solver_cpu = solver_runs.front(), job_cpu = job_runs.front();
  const double solver_median = solver_runs[solver_runs.size() / 2];
  const double job_median = job_runs[job_runs.size() / 2];
  std::filesystem::remove_all(scratch);
  const Peak rp = parabola_peak(om, a);
  const long rpoints = static_cast<long>(om.size());
  std::printf("rubhb: %ld points, %ld turning points, %.2f corrector iterations/point, status %s "
              "(job exit %d), best of %d\n",
              rpoints, summary.turning_points,
              rpoints > 0 ? double(summary.corrector_iterations) / rpoints : 0.0,
              summary.status.c_str(), job_status, repeats);

  NlvibRun nl;
  if (script.empty())
    nl.why = "no Octave script given";
  else
    nl = run_nlvib(script);
  std::printf("\n    %-30s %8s %12s %14s %14s %16s\n", "", "points", "curve CPU s", "per point ms",
              "peak |h1|", "at omega rad/s");
  auto row = [](const char* name, long points, double cpu, const Peak& p) {
    std::printf("    %-30s %8ld %12.5f %14.4f %14.9f %16.9f\n", name, points, cpu,
                points > 0 ? 1e3 * cpu / points : 0.0, p.amplitude, p.omega);
  };
  row("rubhb solver (run_harmonic)", rpoints, solver_cpu, rp);
  row("rubhb job (rubhb CASE)", rpoints, job_cpu, rp);
  std::printf("    (rubhb medians of the %d runs: solver %.5f s, job %.5f s)\n", repeats, solver_median,
              job_median);
  if (!nl.ran) {
    std::printf("    NLvib not run: %s\n", nl.why.c_str());
    return 0;
  }
  row("NLvib (Octave, fsolve)", nl.points, nl.cpu_s, nl.peak);
  std::printf("    (NLvib's curve wall time %.3f s)\n", nl.wall_s);
  const double per_nl = nl.cpu_s / nl.points;
  std::printf("\n    ratio NLvib / rubhb:   whole curve  solver %.1fx, job %.1fx;   per point  "
              "solver %.1fx, job %.1fx\n",
              nl.cpu_s / solver_cpu, nl.cpu_s / job_cpu, per_nl / (solver_cpu / rpoints),
              per_nl / (job_cpu / rpoints));
  std::printf("    with rubhb's medians: whole curve  solver %.1fx, job %.1fx\n",
              nl.cpu_s / solver_median, nl.cpu_s / job_median);
  std::printf("    peak difference |rubhb - NLvib| / NLvib: amplitude %.2e, omega %.2e\n",
              std::abs(rp.amplitude - nl.peak.amplitude) / nl.peak.amplitude,
              std::abs(rp.omega - nl.peak.omega) / nl.peak.omega);
  return 0;
}
