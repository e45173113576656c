// Scaling benchmark (issue 13 item 7): rubtm's cost per step and rubhb's cost
// per point against the DOF count, and rubhb's against the number of harmonics.
//   model     a spring-mass chain of n DOFs generated here (masses 1/n kg,
//             springs n N/m, fixed at one end: its modes near 1.57, 4.71, ...
//             rad/s for every n), sparse (tridiagonal), n = 100 .. 10,000
//   elements  two non-linear DOFs: cubic springs (2000 N/m^3) at the tip and at
//             the middle DOF, a dashpot (0.05 N s/m) at the tip; a harmonic force of
//             0.1 N (order 1) at the middle (smooth: the cost of the size, not of
//             contact, which bench_marcher_blades measures)
//   rubtm     constant speed 1.2 rad/s, generalised-alpha rho_inf 0.8, fixed
//             steps (adaptive = false) of 0.05 s, 2,000 steps after 100 not
//             counted: CPU per step
//   rubhb     continuation over 0.5 -> 1.4 rad/s (bench_hb's chain case), no
//             stability, at most 12 points after the first, the faster of two
//             runs: CPU per point at H = 5
//             for every n, and at n = 1,000 for H = 1 .. 25
// CPU time of the process (OPENBLAS_NUM_THREADS=1 keeps it one thread), set-up
// (model generation) excluded. Writes OUT/scaling.csv (solver, dofs, harmonics,
// count, cpu_s, per_unit_s, extra) for plot_scaling.py, which fits the exponents.
// Never asserts timings; exits 1 only when a run fails.
// Usage: bench_scaling [OUT (default .)] [--quick: n up to 3,000, H up to 15]

#include <Eigen/SparseCore>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "rub/elements/schedule.hpp"
#include "rub/elements/textbook.hpp"
#include "rub/harmonic/continuation.hpp"
#include "rub/model/linear_model.hpp"
#include "rub/model/stopwatch.hpp"
#include "rub/timedomain/marcher.hpp"

using namespace rub;

namespace {

// The chain of the harmonics scan: above the solvers' dense limit (200 DOFs), so the
// sparse linear part every large model takes is what is measured.
constexpr int kHarmonicsDofs = 1000;

LinearModel chain(int n) {
  const double m = 1.0 / n, k = 1.0 * n;
  std::vector<Eigen::Triplet<double>> mt, kt;
  for (int i = 0; i < n; ++i) {
    mt.emplace_back(i, i, m);
    kt.emplace_back(i, i, i + 1 < n ? 2.0 * k : k);
    if (i + 1 < n) kt.emplace_back(i, i + 1, -k), kt.emplace_back(i + 1, i, -k);
  }
  SparseMatrix ms(n, n), ks(n, n);
  ms.setFromTriplets(mt.begin(), mt.end());
  ks.setFromTriplets(kt.begin(), kt.end());
  std::vector<DofInfo> dofs(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) dofs[size_t(i)].node = std::string("q").append(std::to_string(i + 1));
  return LinearModel(ms, ks, DofMap(dofs), std::nullopt, "chain");
}

struct Elements {
  std::vector<std::unique_ptr<Element>> owned;
  std::vector<const Element*> all;
  explicit Elements(int n) {
    owned.push_back(make_cubic_spring({n - 1, kGround, 2000.0, ""}));
    owned.push_back(make_dashpot({n - 1, kGround, 0.05, ""}));
    owned.push_back(make_cubic_spring({n / 2, kGround, 2000.0, ""}));
    owned.push_back(make_harmonic_force({.dof = n / 2, .amplitude = 0.1, .order = 1.0}));
    for (const auto& e : owned) all.push_back(e.get());
  }
};

struct Row {
  std::string solver;
  int dofs = 0, harmonics = 0;
  long count = 0;  // steps or points
  double cpu_s = 0.0;
  double extra = 0.0;  // Newton iterations per step, corrector iterations per point
  double per_unit() const { return count > 0 ? cpu_s / double(count) : 0.0; }
};

bool rubtm_row(int n, Row* row) {
  const LinearModel model = chain(n);
  const Elements e(n);
  const auto schedule = constant_speed(1.2);
  MarcherOptions o;
  o.scheme = Scheme::generalized_alpha;
  o.rho_inf = 0.8;
  o.adaptive = false;
  o.dt_max = 0.05;
  o.tolerance = 1e-6;
  Marcher marcher(model, e.all, *schedule, o);
  marcher.set_state(0.0, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
  const MarcherSummary w = marcher.advance_to(100 * o.dt_max);  // factorisation, start
  const double start = Stopwatch::cpu_now();
  const MarcherSummary s = marcher.advance_to(2100 * o.dt_max);
  row->solver = "rubtm";
  row->dofs = n;
  row->count = s.steps - w.steps;
  row->cpu_s = Stopwatch::cpu_now() - start;
  row->extra = double(s.newton_iterations - w.newton_iterations) / double(row->count);
  if (!s.ok()) std::printf("rubtm n = %d: %s\n", n, s.brief().c_str());
  return s.ok();
}

bool rubhb_once(int n, int h, Row* row);

// The faster of two runs: the first run of a size pays page faults and allocator
// growth that later ones do not (up to 2x on the 1,000-DOF chain).
bool rubhb_row(int n, int h, Row* row) {
  Row a, b;
  const bool ok = rubhb_once(n, h, &a) && rubhb_once(n, h, &b);
  *row = a.cpu_s <= b.cpu_s ? a : b;
  return ok;
}

bool rubhb_once(int n, int h, Row* row) {
  const LinearModel model = chain(n);
  const Elements e(n);
  HarmonicOptions o;
  o.harmonics = h;
  o.from_omega = 0.5;
  o.to_omega = 1.4;
  o.stability = StabilityMethod::none;
  o.max_points = 13;
  long points = 0;
  double first_cpu = 0.0;
  const double start = Stopwatch::cpu_now();
  // The first point (from the linear solution) is not counted.
  const HarmonicSummary s = run_harmonic(model, e.all, o, [&](const Solution&) {
    if (points++ == 0) first_cpu = Stopwatch::cpu_now();
  });
  row->solver = "rubhb";
  row->dofs = n;
  row->harmonics = h;
  row->count = points - 1;
  row->cpu_s = Stopwatch::cpu_now() - (points > 0 ? first_cpu : start);
  row->extra = s.points > 0 ? double(s.corrector_iterations) / double(s.points) : 0.0;
  if (!s.ok() && s.points < 2) std::printf("rubhb n = %d, H = %d: %s\n", n, h, s.brief().c_str());
  return points >= 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path out = ".";
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0)
      quick = true;
    else
      out = argv[i];
  }
  std::filesystem::create_directories(out);
  std::vector<int> sizes = {100, 200, 300, 1000, 3000, 10000};
  std::vector<int> harmonics = {1, 2, 3, 5, 8, 12, 18, 25};
  if (quick) sizes.pop_back(), harmonics.resize(6);
  std::vector<Row> rows;
  bool ok = true;
  std::printf("bench_scaling: chain of n DOFs, cubic springs at the tip and the middle, a dashpot at "
              "the tip, a force at the middle; process CPU time\n");
  std::printf("rubtm, fixed steps of 0.05 s (2,000 counted):\n%8s %12s %14s\n", "DOFs",
              "us/step", "Newton/step");
  for (int n : sizes) {
    Row r;
    ok = rubtm_row(n, &r) && ok;
    std::printf("%8d %12.2f %14.2f\n", n, 1e6 * r.per_unit(), r.extra);
    std::fflush(stdout);
    rows.push_back(r);
  }
  std::printf("rubhb, H = 5, continuation 0.5 -> 1.4 rad/s, no stability:\n%8s %4s %8s %12s "
              "%14s\n",
              "DOFs", "H", "points", "ms/point", "iterations/pt");
  for (int n : sizes) {
    Row r;
    ok = rubhb_row(n, 5, &r) && ok;
    std::printf("%8d %4d %8ld %12.3f %14.2f\n", n, 5, r.count, 1e3 * r.per_unit(), r.extra);
    std::fflush(stdout);
    rows.push_back(r);
  }
  std::printf("rubhb, n = %d, against H:\n", kHarmonicsDofs);
  for (int h : harmonics) {
    Row r;
    ok = rubhb_row(kHarmonicsDofs, h, &r) && ok;
    r.solver = "rubhb_harmonics";
    std::printf("%8d %4d %8ld %12.3f %14.2f\n", kHarmonicsDofs, h, r.count, 1e3 * r.per_unit(),
                r.extra);
    std::fflush(stdout);
    rows.push_back(r);
  }
  const std::filesystem::path csv = out / "scaling.csv";
  FILE* f = std::fopen(csv.c_str(), "w");
  std::fprintf(f, "solver,dofs,harmonics,count,cpu_s,per_unit_s,extra\n");
  for (const Row& r : rows)
    std::fprintf(f, "%s,%d,%d,%ld,%.6f,%.6e,%.3f\n", r.solver.c_str(), r.dofs, r.harmonics,
                 r.count, r.cpu_s, r.per_unit(), r.extra);
  std::fclose(f);
  std::printf("wrote %s\n", csv.c_str());
  return ok ? 0 : 1;
}
