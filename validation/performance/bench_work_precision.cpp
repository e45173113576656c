// Work-precision benchmark of rubtm's marcher (issue 13 item 1) on the issue's
// stiff rub case, data/models/paper_rotor/centreline_snub.toml: the 100-DOF
// rotor with Rayleigh damping, an unbalance at the disk and a centreline snub
// disk-to-ground, run up 40 -> 68 Hz. The case's marcher settings (the
// defaults, dt_max 1e-4 s) with tolerance 1e-3 ... 1e-9, against a reference
// of fixed small steps (Richardson-extrapolated); prints per tolerance the steps, the
// rejections, the CPU time and the errors of disk.x (peak and whole history,
// relative to the reference peak, sampled every 1e-4 s), and the error ratio
// per decade of tolerance. Never asserts timings; exits non-zero when a run
// fails.
// Usage: bench_work_precision [ramp duration_s (default 2)] [case file] [key=value ...]
// (BENCH_TIGHTEST=k: tolerances down to 1e-k only)

#include <cstdio>
#include <cstdlib>
#include <string>

#include "work_precision.hpp"

using namespace rub;

int main(int argc, char** argv) {
  const double duration = argc > 1 ? std::atof(argv[1]) : 2.0;
  const std::string file =
      argc > 2 ? argv[2] : std::string(RUB_PAPER_ROTOR_DIR) + "/centreline_snub.toml";
  // A shorter run is the same ramp 40 -> 68 Hz, faster.
  LoadOptions lo;
  lo.overrides = {"speed.duration=" + std::to_string(duration),
                  "timedomain.duration=" + std::to_string(duration)};
  for (int i = 3; i < argc; ++i) lo.overrides.push_back(argv[i]);
  Case c = load_case(file, lo);
  const std::string dof = "disk.x";
  const double interval = 1e-4;
  std::printf("bench_work_precision: %s, %.3g s simulated, output %s every %.0e s\n",
              file.c_str(), duration, dof.c_str(), interval);

  // The reference: fixed steps of 5e-7 and 2.5e-7 s, Richardson-extrapolated
  // (the scheme is second order); their difference / 3 estimates its own error.
  MarcherOptions fine = c.timedomain;
  fine.adaptive = false;
  fine.dt_max = 5e-7;
  const bench::SampledRun ref_a = bench::sampled_run(c, fine, duration, dof, interval);
  fine.dt_max = 2.5e-7;
  bench::SampledRun ref = bench::sampled_run(c, fine, duration, dof, interval);
  if (!ref_a.summary.ok() || !ref.summary.ok()) {
    std::fprintf(stderr, "reference failed: %s\n", ref.summary.brief().c_str());
    return 1;
  }
  for (size_t k = 0; k < ref.x.size(); ++k) ref.x[k] = (4.0 * ref.x[k] - ref_a.x[k]) / 3.0;
  const bench::RunError ref_error = bench::run_error(ref_a, ref);
  std::printf("reference: fixed steps 5e-7 and 2.5e-7 s extrapolated, %ld + %ld steps, "
              "%.1f s CPU, peak %.6e m, its error about %.1e (history) %.1e (peak)\n",
              ref_a.summary.steps, ref.summary.steps, ref_a.cpu_s + ref.cpu_s, ref.peak(),
              ref_error.history / 4.0, ref_error.peak / 4.0);
  const int tightest = std::getenv("BENCH_TIGHTEST") ? std::atoi(std::getenv("BENCH_TIGHTEST")) : 9;
  std::printf("%10s %9s %8s %9s %10s %12s %12s %8s\n", "tolerance", "steps", "rejected",
              "contacts", "CPU s", "peak err", "history err", "ratio");
  double last = 0.0;
  int failures = 0;
  for (int k = 3; k <= tightest; ++k) {
    MarcherOptions o = c.timedomain;
    o.tolerance = std::pow(10.0, -k);
    const bench::SampledRun run = bench::sampled_run(c, o, duration, dof, interval);
    if (!run.summary.ok()) {
      std::printf("%10.0e failed: %s\n", o.tolerance, run.summary.brief().c_str());
      ++failures;
      continue;
    }
    const bench::RunError e = bench::run_error(run, ref);
    std::printf("%10.0e %9ld %8ld %9ld %10.3f %12.3e %12.3e %8.2f\n", o.tolerance,
                run.summary.steps, run.summary.rejected_steps, run.summary.contact_events,
                run.cpu_s, e.peak, e.history, last > 0.0 ? last / e.history : 0.0);
    last = e.history;
  }
  return failures == 0 ? 0 : 1;
}
