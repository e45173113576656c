// Harmonic-balance benchmark (printed, never asserted): points per second and
// corrector iterations per point of continuation over speed, and the share of
// the time spent in AFT (element sampling, FFTs, AFT Jacobian assembly), in the
// linear part (dynamic-stiffness factorisations and condensation) and in
// stability (Hill's method), for
//   1. a Duffing curve, H = 7 (N = 32), through both folds;
//   2. a forced gap-oscillator curve, H = 21, N = 512, with Hill's multipliers
//      held against shooting (the time marcher's monodromy matrix) per point;
//   3. a 400-DOF spring-mass chain with a cubic spring at its tip, H = 7
//   4. the same chain at 1,000 DOFs, H = 5 (issue 13 item 4: >= 200 points/s)
//      (condensation onto one DOF; the linear part dominates);
// for 3 and 4 a table of the receptance methods side by side (sparse_lu, the
// method before issue 13 item 4; factorised, KLU; modal; automatic) in CPU time;
// and, as a side-by-side reference, the AFT Jacobian block by FFT of the
// sampled Jacobian against the dense product P diag(J) T it replaces.
// Run: OPENBLAS_NUM_THREADS=1 ./bench_hb [duffing gap chain400 chain1000 chain1000-quick aft]
// (default: all but chain1000-quick)

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "rub/elements/textbook.hpp"
#include "rub/harmonic/aft.hpp"
#include "rub/harmonic/continuation.hpp"
#include "rub/harmonic/stability.hpp"
#include "rub/harmonic/version.hpp"
#include "rub/model/linear_model.hpp"

using namespace rub;

namespace {

LinearModel chain(int n, double m, double k) {
  std::vector<Eigen::Triplet<double>> mt, kt;
  for (int i = 0; i < n; ++i) {
    mt.emplace_back(i, i, m);
    kt.emplace_back(i, i, i + 1 < n ? 2.0 * k : k);
    if (i + 1 < n) kt.emplace_back(i, i + 1, -k), kt.emplace_back(i + 1, i, -k);
  }
  Eigen::SparseMatrix<double> ms(n, n), ks(n, n);
  ms.setFromTriplets(mt.begin(), mt.end());
  ks.setFromTriplets(kt.begin(), kt.end());
  std::vector<DofInfo> dofs(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) dofs[static_cast<size_t>(i)].node = std::string("q").append(std::to_string(i + 1));
  return LinearModel(ms, ks, DofMap(dofs), std::nullopt, "chain");
}

void report(const char* name, const HarmonicOptions& o, const HarmonicSummary& s) {
  const double it_per_point = s.points > 0 ? double(s.corrector_iterations) / s.points : 0.0;
  std::printf("%-34s H=%-3d N=%-4d %s [%s]\n", name, o.harmonics, o.resolved_samples(),
              s.brief().c_str(), s.receptance.c_str());
  std::printf("    %6ld points  %8.1f points/s  %5.2f corrector iterations/point  "
              "%ld residuals, %ld Jacobians\n",
              s.points, s.points / s.wall_time_s, it_per_point, s.residual_evaluations,
              s.jacobian_evaluations);
  std::printf("    time %.3f s: AFT %4.1f %%, linear part %4.1f %%, stability %4.1f %%, "
              "rest (Ceres, tangents, recovery) %4.1f %%\n",
              s.wall_time_s, 100 * s.aft_time_s / s.wall_time_s, 100 * s.linear_time_s / s.wall_time_s,
              100 * s.stability_time_s / s.wall_time_s,
              100 * (s.wall_time_s - s.aft_time_s - s.linear_time_s - s.stability_time_s) / s.wall_time_s);
  for (size_t i = 0; i < s.turning_point_omegas.size(); ++i)
    std::printf("    turning point %zu at omega = %.5f rad/s\n", i + 1, s.turning_point_omegas[i]);
}

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

double load_average() {
  double l[1] = {0.0};
  return getloadavg(l, 1) == 1 ? l[0] : -1.0;
}

const char* receptance_key(ReceptanceMethod m) {
  switch (m) {
    case ReceptanceMethod::automatic: return "automatic";
    case ReceptanceMethod::modal: return "modal";
    case ReceptanceMethod::factorised: return "factorised";
    case ReceptanceMethod::sparse_lu: return "sparse_lu";
  }
  return "?";
}

// One curve per receptance method, side by side: points/s in CPU time (the whole
// run, set-up included), the one-time set-up (wall), and the largest difference
// of every point's coefficients from the first method's (same points expected).
void receptance_table(const char* name, const LinearModel& model,
                      const std::vector<const Element*>& elements, HarmonicOptions o) {
  std::printf("%s: receptance methods side by side (load %.1f)\n", name, load_average());
  std::printf("    %-11s %-36s %6s %9s %10s %14s %10s\n", "receptance", "used", "points",
              "CPU s", "points/s", "set-up wall s", "max diff");
  std::vector<Eigen::MatrixXd> reference;
  for (ReceptanceMethod m : {ReceptanceMethod::sparse_lu, ReceptanceMethod::factorised,
                             ReceptanceMethod::modal, ReceptanceMethod::automatic}) {
    o.receptance = m;
    std::vector<Eigen::MatrixXd> coefficients;
    const double c0 = cpu_seconds();
    const auto s = run_harmonic(model, elements, o, [&coefficients](const Solution& p) {
      coefficients.push_back(p.coefficients);
    });
    const double cpu = cpu_seconds() - c0;
    double diff = 0.0;
    if (reference.empty()) {
      reference = coefficients;
    } else if (coefficients.size() != reference.size()) {
      diff = -1.0;  // a different number of points (-1): not compared
    } else {
      for (size_t i = 0; i < coefficients.size(); ++i)
        diff = std::max(diff, (coefficients[i] - reference[i]).cwiseAbs().maxCoeff() /
                                  reference[i].cwiseAbs().maxCoeff());
    }
    std::printf("    %-11s %-36s %6ld %9.3f %10.1f %14.3f %10.2e%s\n", receptance_key(m),
                s.receptance.c_str(), s.points, cpu, s.points / cpu, s.linear_setup_s, diff,
                s.ok() ? "" : "  (not ok)");
  }
}

void aft_reference(int h, int n) {
  Aft aft(h, n);
  const int c = 2 * h + 1;
  Eigen::VectorXd jn = Eigen::VectorXd::Random(n);
  Eigen::MatrixXd t(n, c), p(c, n);
  for (int col = 0; col < c; ++col) {
    Eigen::MatrixXd e = Eigen::MatrixXd::Zero(1, c), s(n, 1);
    e(0, col) = 1.0;
    aft.inverse(e, s);
    t.col(col) = s.col(0);
  }
  for (int s = 0; s < n; ++s) {
    Eigen::MatrixXd e = Eigen::MatrixXd::Zero(n, 1), f(1, c);
    e(s, 0) = 1.0;
    aft.forward(e, f);
    p.col(s) = f.row(0).transpose();
  }
  std::vector<std::complex<double>> spec(static_cast<size_t>(n / 2 + 1));
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(c, c), dense(c, c), pj(c, n);
  const int reps = 2000;
  auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < reps; ++r) {
    aft.spectrum(jn.data(), spec.data());
    aft.add_jacobian_block(spec.data(), 0, 0, 1, 1.0, jac);
  }
  auto t1 = std::chrono::steady_clock::now();
  for (int r = 0; r < reps; ++r) {
    pj.noalias() = p * jn.asDiagonal();
    dense.noalias() = pj * t;
  }
  auto t2 = std::chrono::steady_clock::now();
  const double fft_us = std::chrono::duration<double, std::micro>(t1 - t0).count() / reps;
  const double dense_us = std::chrono::duration<double, std::micro>(t2 - t1).count() / reps;
  std::printf("AFT Jacobian block H=%d N=%d: FFT + convolution %.2f us, dense P diag(J) T %.2f us "
              "(x%.1f); max difference %.2e\n",
              h, n, fft_us, dense_us, dense_us / fft_us,
              (jac / reps - dense).cwiseAbs().maxCoeff());
}

// n masses of 1/n kg on springs of n N/m, a cubic spring and a dashpot at the
// tip (the non-linear DOFs), a load at the middle; the curve over 0.5 .. 1.4 rad/s
// (superharmonic resonances of the first mode, 1.57 rad/s) at H harmonics.
void chain_with_tip_spring(int n, int harmonics, std::vector<StabilityMethod> stabilities) {
  const LinearModel model = chain(n, 1.0 / n, 1.0 * n);
  auto cubic = make_cubic_spring({n - 1, kGround, 2000.0, ""});
  auto damper = make_dashpot({n - 1, kGround, 0.05, ""});
  auto load = make_harmonic_force({n / 2, 0.1, 1.0, 0.0, ""});
  HarmonicOptions o;
  o.harmonics = harmonics;
  o.from_omega = 0.5;
  o.to_omega = 1.4;
  for (StabilityMethod stability : stabilities) {
    o.stability = stability;
    const auto s = run_harmonic(model, {cubic.get(), damper.get(), load.get()}, o, {});
    const std::string name = std::to_string(n) + "-DOF chain + tip cubic spring, H = " +
                             std::to_string(harmonics) +
                             (stability == StabilityMethod::hill ? ", Hill" : "");
    report(name.c_str(), o, s);
  }
  o.stability = StabilityMethod::none;
  const std::string name = std::to_string(n) + "-DOF chain, H = " + std::to_string(harmonics);
  receptance_table(name.c_str(), model, {cubic.get(), damper.get(), load.get()}, o);
}

}  // namespace

int main(int argc, char** argv) {
  // Sections to run (all by default): duffing gap chain400 chain1000 aft.
  auto want = [argc, argv](const char* name) {
    if (argc < 2) return std::string(name) != "chain1000-quick";
    for (int i = 1; i < argc; ++i)
      if (std::string(argv[i]) == name) return true;
    return false;
  };
  std::printf("harmonic-balance benchmark (%s)\n", harmonic_backend());
  if (want("duffing")) {
    const LinearModel model = chain(1, 1.0, 1.0);
    auto cubic = make_cubic_spring({0, kGround, 0.1, ""});
    auto damper = make_dashpot({0, kGround, 0.05, ""});
    auto load = make_harmonic_force({0, 0.18, 1.0, 0.0, ""});
    HarmonicOptions o;
    o.harmonics = 7;
    o.from_omega = 0.5;
    o.to_omega = 2.0;
    for (StabilityMethod stability : {StabilityMethod::hill, StabilityMethod::none}) {
      o.stability = stability;
      const auto s = run_harmonic(model, {cubic.get(), damper.get(), load.get()}, o, {});
      report(o.stability == StabilityMethod::hill ? "Duffing, Hill stability" : "Duffing, no stability", o, s);
    }
  }
  if (want("gap")) {
    const LinearModel model = chain(1, 1.0, 1.0);
    auto gap = make_gap_spring({0, kGround, 0.5, 4.0, ""});
    auto damper = make_dashpot({0, kGround, 0.1, ""});
    auto load = make_harmonic_force({0, 0.5, 1.0, 0.0, ""});
    HarmonicOptions o;
    o.harmonics = 21;
    o.samples = 512;
    o.from_omega = 0.5;
    o.to_omega = 2.0;
    for (StabilityMethod stability : {StabilityMethod::hill, StabilityMethod::none}) {
      o.stability = stability;
      const auto s = run_harmonic(model, {gap.get(), damper.get(), load.get()}, o, {});
      report(o.stability == StabilityMethod::hill ? "gap oscillator, Hill stability"
                                                  : "gap oscillator, no stability",
             o, s);
    }
    // Hill against shooting (the marcher's monodromy matrix) along the same curve.
    o.stability = StabilityMethod::hill;
    HarmonicSystem sys(model, {gap.get(), damper.get(), load.get()}, o);
    std::vector<Solution> points;
    continuation(sys, o, [&points](const Solution& p) { points.push_back(p); });
    HarmonicOptions so = o;
    so.shooting_steps = 4096;
    int disagree = 0;
    double worst = 0.0, worst_w = 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    for (const Solution& p : points) {
      const StabilityResult sh = shooting_stability(sys, p, so);
      if (!sh.computed) {
        std::printf("    shooting unavailable: %s\n", sh.message.c_str());
        break;
      }
      if (sh.stable != p.stable) ++disagree;
      const double d = std::abs(sh.multipliers.cwiseAbs().maxCoeff() -
                                p.floquet_multipliers.cwiseAbs().maxCoeff());
      if (d > worst) worst = d, worst_w = p.omega;
    }
    const double shoot_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("    Hill vs shooting (4096 steps/period) on %zu points: %d disagree on stability, "
                "max | |mu|max difference | = %.2e at omega = %.4f; shooting %.3f s (%.1f ms/point)\n",
                points.size(), disagree, worst, worst_w, shoot_s, 1e3 * shoot_s / points.size());
  }
  // 400 masses of 1/400 kg, springs 400 N/m: modes near 1.57, 4.71 rad/s, ...
  if (want("chain400")) chain_with_tip_spring(400, 7, {StabilityMethod::none});
  // Issue 13 item 4: 1,000 DOFs at H = 5 with two non-linear DOFs; goal >= 200 points/s.
  // "chain1000-quick": the same without the Hill curve (tens of seconds).
  if (want("chain1000"))
    chain_with_tip_spring(1000, 5, {StabilityMethod::none, StabilityMethod::hill});
  if (want("chain1000-quick")) chain_with_tip_spring(1000, 5, {StabilityMethod::none});
  if (want("aft")) {
    aft_reference(7, 32);
    aft_reference(21, 512);
  }
  return 0;
}
