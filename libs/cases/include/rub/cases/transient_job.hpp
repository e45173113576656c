#pragma once
// The transient job of rubtm: builds the Marcher from a Case, marches to
// [timedomain] duration and writes the results v1 of DESIGN.md into
// [output] dir:
//   case.toml     the resolved case;
//   history.csv   columns t, theta, omega, then one per channel (its label), SI,
//                 one row per [output] interval at t = k * interval, found by
//                 cubic Hermite interpolation from q, v at the ends of the step
//                 that contains t -- so the rows do not depend on the steps
//                 taken; probe channels are evaluated at the interpolated state;
//   summary.json  status, wall_time_s, steps, rejected_steps, newton_iterations,
//                 factorizations, t_end, title, case file, version;
//   fft.csv       when [output] fft_channels is not empty: frequency_hz, then the
//                 single-sided amplitude of each chosen channel over
//                 [fft_start, fft_end] (FFTW; Hann window unless fft_window = "none");
//   checkpoint.bin  the marcher state and the writer's position, every
//                 [output] checkpoint_interval of simulated time and when stopped.
// Output is flushed as it goes. A stop request (SIGINT/SIGTERM through `stop`)
// ends the run at the end of the current step with status "interrupted" (exit
// 130); restart = true continues from checkpoint.bin to the same result as an
// uninterrupted run.

#include <atomic>
#include <filesystem>
#include <functional>

#include "rub/cases/case.hpp"
#include "rub/timedomain/marcher.hpp"

namespace rub {

struct TransientJobOptions {
  std::filesystem::path seed;   // a point file (rub/cases/point_file.hpp); empty: [initial]
  bool restart = false;         // continue from <output dir>/checkpoint.bin
  bool quiet = false;           // no messages on success
  bool progress = false;        // progress line on stdout (the CLI sets it on a terminal)
  const std::atomic<bool>* stop = nullptr;  // may be null: when set, stop after the current step
  // Called after every accepted step with the simulated time (may be empty).
  std::function<void(double t)> on_step;
};

struct TransientJobResult {
  MarcherSummary summary;
  int exit_code = 0;  // 0 ok, 1 failed (step collapse, diverged, ...), 130 interrupted
};

// Runs the job. Throws InputError for bad input found only now (a bad seed file,
// a checkpoint that does not match the case).
TransientJobResult run_transient_job(const Case& c, const TransientJobOptions& options);

}  // namespace rub
