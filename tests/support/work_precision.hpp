#pragma once
// Work-precision runs of rubtm's marcher on a case file (issue 13 item 1): the
// case's marcher settings with `tolerance` varied, one output DOF sampled on a
// uniform grid by cubic Hermite interpolation of each accepted step, and the
// errors of a run against a reference run:
//   peak error     | max|x| - max|x_ref| | / max|x_ref|
//   history error  max_k |x(t_k) - x_ref(t_k)| / max|x_ref|
// Used by bench_work_precision (the diagram) and test_tolerance_proportionality
// (the factor per decade of tolerance).

#include <algorithm>
#include <cmath>
#include <ctime>
#include <string>
#include <vector>

#include "rub/cases/case.hpp"
#include "rub/model/error.hpp"
#include "rub/timedomain/marcher.hpp"

namespace rub::bench {

struct SampledRun {
  std::vector<double> x;  // the DOF at t = k * interval, k = 0 .. n
  double cpu_s = 0.0;
  MarcherSummary summary;
  double peak() const {
    double p = 0.0;
    for (double v : x) p = std::max(p, std::abs(v));
    return p;
  }
};

// Marches c (its [timedomain] options as given in `options`) to `duration` from
// rest, sampling DOF `label` every `interval` seconds.
inline SampledRun sampled_run(const Case& c, const MarcherOptions& options, double duration,
                              const std::string& label, double interval) {
  const auto found = c.model->dofs().find(label);
  if (!found) throw InputError("work precision: no DOF " + label);
  const Index d = *found;
  const long n = std::lround(duration / interval);
  SampledRun run;
  run.x.assign(static_cast<size_t>(n + 1), 0.0);
  long next = 1;
  const std::clock_t c0 = std::clock();
  Marcher marcher(*c.model, c.all_elements(), *c.schedule, options);
  const Index size = c.model->size();
  marcher.set_state(0.0, Eigen::VectorXd::Zero(size), Eigen::VectorXd::Zero(size));
  run.summary = marcher.advance_to(duration, [&](const MarchPoint& from, const MarchPoint& to) {
    const double t0 = from.instant.t, t1 = to.instant.t, h = t1 - t0;
    const double q0 = (*from.q)[d], v0 = (*from.v)[d], q1 = (*to.q)[d], v1 = (*to.v)[d];
    while (next <= n && next * interval <= t1 + 1e-12 * interval) {
      const double s = (next * interval - t0) / h;
      const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
      const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
      run.x[static_cast<size_t>(next)] = h00 * q0 + h10 * h * v0 + h01 * q1 + h11 * h * v1;
      ++next;
    }
  });
  run.cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  return run;
}

struct RunError {
  double peak = 0.0;
  double history = 0.0;
};

inline RunError run_error(const SampledRun& run, const SampledRun& ref) {
  const double p = ref.peak();
  RunError e;
  e.peak = std::abs(run.peak() - p) / p;
  for (size_t k = 0; k < ref.x.size() && k < run.x.size(); ++k)
    e.history = std::max(e.history, std::abs(run.x[k] - ref.x[k]) / p);
  return e;
}

}  // namespace rub::bench
