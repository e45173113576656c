#pragma once
// The steady-state job of rubhb: runs harmonic balance on a Case (one point at
// a constant speed, or a continuation over [harmonic] from/to) and writes the
// results v1 of DESIGN.md into [output] dir, flushing as each point arrives:
//   case.toml       the resolved case;
//   frf.csv         one row per solution point: omega (rad/s), stable (1/0),
//                   then per displacement channel <label>:h0 .. <label>:h<H>
//                   (h0 the mean, hk = sqrt(a_k^2 + b_k^2)) and <label>:max
//                   (largest |q| over the period); without [output] channels,
//                   every DOF of the model is a channel;
//   points/NNNN.toml  with [output] points = true: one point file per row of
//                   frf.csv in the same order (rub/cases/point_file.hpp), which
//                   `rubtm CASE --seed` reads;
//   summary.json    status, message, wall_time_s, points, turning_points,
//                   turning_point_omegas, corrector_iterations, timings, version.
// A first point that does not converge or a lost branch ends with status and
// exit 1, keeping every point found so far.

#include "rub/cases/case.hpp"
#include "rub/harmonic/options.hpp"

namespace rub {

struct HarmonicJobOptions {
  bool quiet = false;     // no per-point progress
  bool progress = false;  // a progress line on stdout (the CLI sets it on a terminal)
};

struct HarmonicJobResult {
  HarmonicSummary summary;
  int exit_code = 0;  // 0 ok, 1 failed
};

HarmonicJobResult run_harmonic_job(const Case& c, const HarmonicJobOptions& options);

}  // namespace rub
