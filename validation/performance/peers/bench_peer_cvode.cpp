// Peer harness (issue 13 item 2): the same case integrated by rubtm's marcher
// and by SUNDIALS CVODE (BDF, Newton, dense and KLU direct linear solvers), for
// a work-precision comparison measured side by side in one process.
//   case      validation/performance/peers/paper_rotor_snub.toml, read by the
//             case loader (libs/cases): the 100-DOF paper rotor, Rayleigh
//             damping (alpha 2, beta 2e-5), an unbalance of 2e-4 kg m at
//             `disk`, a centreline_snub disk-to-ground (clearance 0.15 mm,
//             1e7 N/m, friction 0.1), a speed ramp 40 -> 68 Hz over 2 s
//   CVODE     the first-order system y = (q, v), y' = (v, M^-1 (p(t) + f(q, v, t)
//             - C v - K q)), C and K from LinearStructure (the assembly both
//             solvers use), f and its Jacobians from the element library's
//             evaluate(); the exact Jacobian of y' given to CVODE; rtol 1e-2 ..
//             1e-7 (a decade past the goal's 1e-6, so that the curves span it),
//             atol rtol x 1e-4 m on q and rtol x 0.05 m/s on v (the peak
//             displacement and velocity's orders)
//   rubtm     the marcher with the case's options (generalised-alpha rho_inf
//             0.8, the default dt_max 1e-4 s) at tolerance 1e-2 .. 1e-7;
//             rubtm_solve: the same without the linear propagator
//             (MarcherOptions::linear_propagator = false: the residual's products
//             and the triangular solves per step, as before session 6), printed
//             with the ratio, not written to the CSV
//   reference CVODE (dense) at rtol 1e-11; a tight rubtm run (tolerance 1e-9,
//             dt_max 2e-6 s, dt_event 2.5e-7 s) is held against it (printed)
// Errors, from disk.x and disk.y sampled every 0.1 ms by each solver's own
// interpolant (rubtm: cubic Hermite on q, v at the step ends; CVODE: CV_NORMAL):
//   peak     |max_k r_k - max_k r_ref,k| / max r_ref, r = |(disk.x, disk.y)|
//   history  max_k |(x, y)_k - (x, y)_ref,k| / max r_ref
// CPU time: the thread's CPU clock around each run (set-up excluded).
// Writes OUT/work_precision_cvode.csv (solver, tolerance, cpu_s, steps, rhs,
// jacobians, err_peak, err_history) and OUT/reference.csv (t, x, y: the
// reference samples, read by peer_scipy.py). Never asserts timings; exits 1
// when a run fails.
// The time span is shortened to the ramp's first second (40 -> 54 Hz: the first
// contacts, light rubbing past the critical speed, peak 1.07 clearances): over the
// whole 2 s the rub is heavy (peak 8.6 clearances) and so sensitive that the
// histories of every solver part from the reference by the order of the peak
// (bench_peer_cvode OUT 2 shows it).
// Usage: bench_peer_cvode [OUT (default .)] [duration_s (default 1)]

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>
#include <time.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "rub/cases/case.hpp"
#include "rub/structure/linear_structure.hpp"
#include "rub/timedomain/marcher.hpp"

using namespace rub;

namespace {

constexpr double kSample = 1e-4;  // s between samples

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// disk.x, disk.y at t = k kSample, k = 0 .. n.
struct Samples {
  std::vector<double> x, y;
  double peak() const {
    double p = 0.0;
    for (size_t k = 0; k < x.size(); ++k) p = std::max(p, std::hypot(x[k], y[k]));
    return p;
  }
  // max_k |(x, y)_k - (o.x, o.y)_k| / peak() (1 when the sample counts differ).
  double max_difference(const Samples& o) const {
    if (o.x.size() != x.size()) return 1.0;
    double worst = 0.0;
    for (size_t k = 0; k < x.size(); ++k)
      worst = std::max(worst, std::hypot(x[k] - o.x[k], y[k] - o.y[k]));
    return worst / peak();
  }
};

struct Result {
  std::string solver;
  double tolerance = 0.0, cpu_s = 0.0;
  long steps = 0, rhs = 0, jacobians = 0;
  bool ok = true;
  Samples s;
  double err_peak = 0.0, err_history = 0.0;
};

void compare(Result* r, const Samples& ref) {
  const double peak = ref.peak();
  r->err_peak = std::abs(r->s.peak() - peak) / peak;
  double worst = 0.0;
  const size_t n = std::min(r->s.x.size(), ref.x.size());
  for (size_t k = 0; k < n; ++k)
    worst = std::max(worst, std::hypot(r->s.x[k] - ref.x[k], r->s.y[k] - ref.y[k]));
  r->err_history = n == ref.x.size() ? worst / peak : 1.0;
}

// ---------------------------------------------------------------- the first-order system

// y' = F(t, y) and its Jacobian, from the case's model and elements.
class FirstOrder {
 public:
  explicit FirstOrder(const Case& c) : c_(c), ls_(*c.model, c.all_elements()) {
    if (ls_.speed_dependent() || !ls_.elements_with({ElementRole::speed_linear}).empty()) {
      std::fprintf(stderr, "bench_peer_cvode: speed-dependent linear parts are not supported\n");
      std::exit(2);
    }
    n_ = c.model->size();
    const Eigen::MatrixXd m = Eigen::MatrixXd(c.model->mass());
    minv_ = m.llt().solve(Eigen::MatrixXd::Identity(n_, n_));
    c_mat_ = ls_.damping(0.0);
    k_mat_ = ls_.stiffness(0.0);
    j_lin_ = Eigen::MatrixXd::Zero(2 * n_, 2 * n_);
    j_lin_.topRightCorner(n_, n_).setIdentity();
    j_lin_.bottomLeftCorner(n_, n_) = -minv_ * Eigen::MatrixXd(k_mat_);
    j_lin_.bottomRightCorner(n_, n_) = -minv_ * Eigen::MatrixXd(c_mat_);
    for (const Element* e : ls_.elements_with({ElementRole::nonlinear, ElementRole::load})) {
      if (e->traits().has_history) {
        std::fprintf(stderr, "bench_peer_cvode: %s has a history (not supported)\n",
                     e->describe().c_str());
        std::exit(2);
      }
      Slot s;
      s.e = e;
      s.rows.assign(e->dofs().begin(), e->dofs().end());
      const Index k = static_cast<Index>(s.rows.size());
      s.q.resize(k), s.v.resize(k), s.f.resize(k), s.jq.resize(k, k), s.jv.resize(k, k);
      slots_.push_back(std::move(s));
    }
    r_.resize(n_);
  }
  Index size() const { return 2 * n_; }
  long failures = 0;

  // ydot = F(t, y); false when an element fails (CVODE retries a shorter step).
  bool rhs(double t, const double* y, double* ydot) {
    const Eigen::Map<const Eigen::VectorXd> q(y, n_), v(y + n_, n_);
    r_.noalias() = -(c_mat_ * v);
    r_.noalias() -= k_mat_ * q;
    if (!add_elements(t, q, v, false)) return false;
    Eigen::Map<Eigen::VectorXd>(ydot, n_) = v;
    Eigen::Map<Eigen::VectorXd>(ydot + n_, n_).noalias() = minv_ * r_;
    return true;
  }
  // The 2n x 2n Jacobian dF/dy into jac (column-major).
  bool jacobian(double t, const double* y, Eigen::Map<Eigen::MatrixXd> jac) {
    const Eigen::Map<const Eigen::VectorXd> q(y, n_), v(y + n_, n_);
    jac = j_lin_;
    if (!add_elements(t, q, v, true)) return false;
    // Rows n.. get M^-1 (df/dq, df/dv) on the elements' columns.
    for (const Slot& s : slots_) {
      if (s.e->traits().state_independent) continue;
      const Index k = static_cast<Index>(s.rows.size());
      for (Index j = 0; j < k; ++j)
        for (Index i = 0; i < k; ++i) {
          const double a = s.jq(i, j), b = s.jv(i, j);
          if (a != 0.0) jac.block(n_, s.rows[j], n_, 1) += a * minv_.col(s.rows[i]);
          if (b != 0.0) jac.block(n_, n_ + s.rows[j], n_, 1) += b * minv_.col(s.rows[i]);
        }
    }
    return true;
  }
  // The structural non-zeros of every Jacobian (for the sparse solver).
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> pattern() const {
    Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> p = j_lin_.array() != 0.0;
    for (const Slot& s : slots_) {
      if (s.e->traits().state_independent) continue;
      for (Index col : s.rows)
        for (Index row : s.rows)
          for (Index i = 0; i < n_; ++i)
            if (minv_(i, row) != 0.0) p(n_ + i, col) = p(n_ + i, n_ + col) = true;
    }
    return p;
  }

 private:
  struct Slot {
    const Element* e = nullptr;
    std::vector<Index> rows;
    Eigen::VectorXd q, v, f;
    Eigen::MatrixXd jq, jv;
  };
  bool add_elements(double t, const Eigen::Map<const Eigen::VectorXd>& q,
                    const Eigen::Map<const Eigen::VectorXd>& v, bool jacobians) {
    const Instant at = c_.schedule->at(t);
    const Step step{at, at};
    for (Slot& s : slots_) {
      for (size_t i = 0; i < s.rows.size(); ++i)
        s.q[Index(i)] = q[s.rows[i]], s.v[Index(i)] = v[s.rows[i]];
      Mat jq(s.jq), jv(s.jv);
      const bool want = jacobians && !s.e->traits().state_independent;
      const Status st = s.e->evaluate(step, s.q, s.v, nullptr, s.f, want ? &jq : nullptr,
                                      want ? &jv : nullptr, nullptr);
      if (st != Status::ok) {
        ++failures;
        return false;
      }
      for (size_t i = 0; i < s.rows.size(); ++i) r_[s.rows[i]] += s.f[Index(i)];
    }
    return true;
  }

  const Case& c_;
  LinearStructure ls_;
  Index n_ = 0;
  Eigen::MatrixXd minv_, j_lin_;
  SparseMatrix c_mat_, k_mat_;
  Eigen::VectorXd r_;
  std::vector<Slot> slots_;
};

// ---------------------------------------------------------------- CVODE

struct CvodeUser {
  FirstOrder* system;
  std::vector<int> col_ptr, row_idx;  // the sparse pattern (KLU)
  Eigen::MatrixXd dense;              // scratch for the sparse Jacobian
};

int cv_rhs(double t, N_Vector y, N_Vector ydot, void* user) {
  auto* u = static_cast<CvodeUser*>(user);
  return u->system->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)) ? 0 : 1;
}

int cv_jac_dense(double t, N_Vector y, N_Vector, SUNMatrix jac, void* user, N_Vector, N_Vector,
                 N_Vector) {
  auto* u = static_cast<CvodeUser*>(user);
  const Index n = u->system->size();
  return u->system->jacobian(t, N_VGetArrayPointer(y),
                             Eigen::Map<Eigen::MatrixXd>(SUNDenseMatrix_Data(jac), n, n))
             ? 0
             : 1;
}

int cv_jac_sparse(double t, N_Vector y, N_Vector, SUNMatrix jac, void* user, N_Vector, N_Vector,
                  N_Vector) {
  auto* u = static_cast<CvodeUser*>(user);
  const Index n = u->system->size();
  if (!u->system->jacobian(t, N_VGetArrayPointer(y),
                           Eigen::Map<Eigen::MatrixXd>(u->dense.data(), n, n)))
    return 1;
  sunindextype* cp = SUNSparseMatrix_IndexPointers(jac);
  sunindextype* ri = SUNSparseMatrix_IndexValues(jac);
  double* data = SUNSparseMatrix_Data(jac);
  for (Index c = 0; c <= n; ++c) cp[c] = u->col_ptr[size_t(c)];
  for (Index c = 0; c < n; ++c)
    for (int k = u->col_ptr[size_t(c)]; k < u->col_ptr[size_t(c) + 1]; ++k) {
      ri[k] = u->row_idx[size_t(k)];
      data[k] = u->dense(u->row_idx[size_t(k)], c);
    }
  return 0;
}

Result run_cvode(FirstOrder& sys, double rtol, bool klu, double duration, Index dx, Index dy) {
  Result r;
  r.solver = klu ? "cvode_klu" : "cvode_dense";
  r.tolerance = rtol;
  SUNContext ctx = nullptr;
  SUNContext_Create(nullptr, &ctx);
  const Index n = sys.size(), half = n / 2;
  N_Vector y = N_VNew_Serial(n, ctx), atol = N_VNew_Serial(n, ctx);
  for (Index i = 0; i < n; ++i) {
    NV_Ith_S(y, i) = 0.0;
    NV_Ith_S(atol, i) = rtol * (i < half ? 1e-4 : 0.05);
  }
  CvodeUser user{&sys, {}, {}, {}};
  SUNMatrix a = nullptr;
  if (klu) {
    const auto p = sys.pattern();
    user.col_ptr.push_back(0);
    for (Index c = 0; c < n; ++c) {
      for (Index i = 0; i < n; ++i)
        if (p(i, c)) user.row_idx.push_back(int(i));
      user.col_ptr.push_back(int(user.row_idx.size()));
    }
    user.dense.resize(n, n);
    a = SUNSparseMatrix(n, n, sunindextype(user.row_idx.size()), CSC_MAT, ctx);
  } else {
    a = SUNDenseMatrix(n, n, ctx);
  }
  SUNLinearSolver ls = klu ? SUNLinSol_KLU(y, a, ctx) : SUNLinSol_Dense(y, a, ctx);
  void* mem = CVodeCreate(CV_BDF, ctx);
  CVodeInit(mem, cv_rhs, 0.0, y);
  CVodeSVtolerances(mem, rtol, atol);
  CVodeSetUserData(mem, &user);
  CVodeSetLinearSolver(mem, ls, a);
  CVodeSetJacFn(mem, klu ? cv_jac_sparse : cv_jac_dense);
  CVodeSetMaxNumSteps(mem, 50000000);
  CVodeSetMaxErrTestFails(mem, 50);
  CVodeSetMaxConvFails(mem, 50);
  const long samples = std::lround(duration / kSample);
  const double start = thread_cpu_s();
  r.s.x.push_back(0.0), r.s.y.push_back(0.0);
  for (long k = 1; k <= samples; ++k) {
    double t = 0.0;
    const int flag = CVode(mem, double(k) * kSample, y, &t, CV_NORMAL);
    if (flag < 0) {
      std::printf("  %s rtol %.0e: CVode failed (flag %d) at t = %.6f s\n", r.solver.c_str(), rtol,
                  flag, t);
      r.ok = false;
      break;
    }
    r.s.x.push_back(NV_Ith_S(y, dx)), r.s.y.push_back(NV_Ith_S(y, dy));
  }
  r.cpu_s = thread_cpu_s() - start;
  long steps = 0, rhs = 0, jacs = 0;
  CVodeGetNumSteps(mem, &steps);
  CVodeGetNumRhsEvals(mem, &rhs);
  CVodeGetNumJacEvals(mem, &jacs);
  r.steps = steps, r.rhs = rhs, r.jacobians = jacs;
  CVodeFree(&mem);
  SUNLinSolFree(ls);
  SUNMatDestroy(a);
  N_VDestroy(y);
  N_VDestroy(atol);
  SUNContext_Free(&ctx);
  return r;
}

// ---------------------------------------------------------------- rubtm

Result run_rubtm(const Case& c, const MarcherOptions& o, const char* name, double duration,
                 Index dx, Index dy) {
  Result r;
  r.solver = name;
  r.tolerance = o.tolerance;
  Marcher marcher(*c.model, c.all_elements(), *c.schedule, o);
  marcher.set_state(0.0, Eigen::VectorXd::Zero(c.model->size()),
                    Eigen::VectorXd::Zero(c.model->size()));
  r.s.x.push_back(0.0), r.s.y.push_back(0.0);
  long next = 1;
  // Cubic Hermite on (q, v) at the step's ends at every sample inside the step.
  const auto observe = [&](const MarchPoint& from, const MarchPoint& to) {
    const double t0 = from.instant.t, h = to.instant.t - t0;
    while (double(next) * kSample <= to.instant.t + 1e-15) {
      const double s = (double(next) * kSample - t0) / h;
      const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
      const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
      const auto at = [&](Index i) {
        return h00 * (*from.q)[i] + h10 * h * (*from.v)[i] + h01 * (*to.q)[i] +
               h11 * h * (*to.v)[i];
      };
      r.s.x.push_back(at(dx)), r.s.y.push_back(at(dy));
      ++next;
    }
  };
  const double start = thread_cpu_s();
  const MarcherSummary s = marcher.advance_to(duration, observe);
  r.cpu_s = thread_cpu_s() - start;
  r.steps = s.steps;
  r.rhs = s.newton_iterations;
  r.jacobians = s.factorizations;
  r.ok = s.ok();
  if (!s.ok()) std::printf("  %s tolerance %.0e: %s\n", name, o.tolerance, s.brief().c_str());
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path out = argc > 1 ? argv[1] : ".";
  const double duration = argc > 2 ? std::atof(argv[2]) : 1.0;
  std::filesystem::create_directories(out);
  const Case c = load_case(RUB_PEER_CASE);
  const Index dx = *c.model->dofs().find("disk.x"), dy = *c.model->dofs().find("disk.y");
  FirstOrder sys(c);
  std::printf("bench_peer_cvode: %s\n  %ld DOFs (%ld first-order states), %.3f s simulated, "
              "samples every %.1e s; thread CPU time\n",
              c.title.c_str(), long(c.model->size()), long(sys.size()), duration, kSample);

  // The reference: CVODE at rtol 1e-11 (BDF up to order 5); rubtm's tight run, a
  // second-order scheme, is held against it (a rubtm reference good to 1e-7 over 2 s
  // would take about 1e7 steps).
  const Result ref = run_cvode(sys, 1e-11, false, duration, dx, dy);
  std::printf("reference (CVODE dense, rtol 1e-11): %ld steps, %.2f s CPU, peak disk radial "
              "%.6e m\n",
              ref.steps, ref.cpu_s, ref.s.peak());
  MarcherOptions tight = c.timedomain;
  tight.tolerance = 1e-9;
  tight.dt_max = 2e-6;
  tight.dt_event = 2.5e-7;
  Result check = run_rubtm(c, tight, "rubtm_tight", duration, dx, dy);
  compare(&check, ref.s);
  std::printf("tight rubtm (tolerance %.0e, dt_max %.0e s, dt_event %.1e s): %ld steps, %.2f s "
              "CPU; against the reference: peak %.2e, history %.2e\n",
              tight.tolerance, tight.dt_max, tight.dt_event, check.steps, check.cpu_s,
              check.err_peak, check.err_history);
  {
    FILE* f = std::fopen((out / "reference.csv").c_str(), "w");
    std::fprintf(f, "t,x,y\n");
    for (size_t k = 0; k < ref.s.x.size(); ++k)
      std::fprintf(f, "%.6f,%.12e,%.12e\n", double(k) * kSample, ref.s.x[k], ref.s.y[k]);
    std::fclose(f);
  }

  std::vector<Result> results;
  bool ok = ref.ok && check.ok;
  std::printf("%-12s %8s %10s %9s %9s %8s %10s %10s\n", "solver", "tol", "cpu_s", "steps",
              "rhs/Newt", "jac/fact", "err_peak", "err_hist");
  for (double tol : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7}) {
    MarcherOptions o = c.timedomain;
    o.tolerance = tol;
    std::vector<Result> row;
    row.push_back(run_rubtm(c, o, "rubtm", duration, dx, dy));
    row.push_back(run_cvode(sys, tol, false, duration, dx, dy));
    row.push_back(run_cvode(sys, tol, true, duration, dx, dy));
    MarcherOptions o_solve = o;
    o_solve.linear_propagator = false;
    row.push_back(run_rubtm(c, o_solve, "rubtm_solve", duration, dx, dy));
    const double solve_difference = row[3].s.max_difference(row[0].s);
    for (Result& r : row) {
      compare(&r, ref.s);
      ok = ok && r.ok;
      std::printf("%-12s %8.0e %10.4f %9ld %9ld %8ld %10.2e %10.2e\n", r.solver.c_str(),
                  r.tolerance, r.cpu_s, r.steps, r.rhs, r.jacobians, r.err_peak, r.err_history);
      std::fflush(stdout);
      results.push_back(std::move(r));
    }
    std::printf("  CPU ratio at this tolerance: CVODE dense / rubtm %.2f, CVODE KLU / rubtm %.2f, "
                "rubtm_solve / rubtm %.2f (history difference %.1e of the peak)\n",
                row[1].cpu_s / row[0].cpu_s, row[2].cpu_s / row[0].cpu_s,
                row[3].cpu_s / row[0].cpu_s, solve_difference);
  }
  FILE* f = std::fopen((out / "work_precision_cvode.csv").c_str(), "w");
  std::fprintf(f, "solver,tolerance,cpu_s,steps,rhs,jacobians,err_peak,err_history\n");
  for (const Result& r : results) {
    if (r.solver == "rubtm_solve") continue;  // printed only (the comparison before/after)
    std::fprintf(f, "%s,%.0e,%.6f,%ld,%ld,%ld,%.6e,%.6e\n", r.solver.c_str(), r.tolerance, r.cpu_s,
                 r.steps, r.rhs, r.jacobians, r.err_peak, r.err_history);
  }
  std::fclose(f);
  std::printf("wrote %s and %s\n", (out / "work_precision_cvode.csv").c_str(),
              (out / "reference.csv").c_str());
  return ok ? 0 : 1;
}
