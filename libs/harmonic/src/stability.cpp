// Hill's method and shooting for the stability of HB points (see stability.hpp).

#include "rub/harmonic/stability.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <numeric>

#include "dogleg.hpp"
#include "hill.hpp"
#include "rub/elements/schedule.hpp"
#include "rub/timedomain/marcher.hpp"

namespace rub {
namespace {

void classify(StabilityResult* out, double period, double tolerance) {
  out->multipliers.resize(out->exponents.size());
  out->stable = true;
  for (Index i = 0; i < out->exponents.size(); ++i) {
    out->multipliers[i] = std::exp(out->exponents[i] * period);
    if (std::abs(out->multipliers[i]) > 1.0 + tolerance) out->stable = false;
  }
  out->computed = true;
}

}  // namespace

namespace {

// hill_solver = automatic: dense up to this many unknowns n (2H + 1).
constexpr Index kDenseHillSize = 200;

// The strip |Im lambda| <= w/2 holds one copy of each Floquet exponent.
bool in_strip(const std::complex<double>& l, double w) {
  return std::abs(l.imag()) <= 0.5 * w * (1.0 + 1e-9);
}

StabilityResult hill_dense(const detail::HillMatrices& hm, Index n, int h,
                           const HarmonicOptions& options) {
  StabilityResult out;
  out.method = "hill";
  const Index dim = hm.d0.rows();
  const Eigen::MatrixXd d0(hm.d0), d1(hm.d1);
  const Eigen::MatrixXd mm = Eigen::MatrixXd(hm.d2).topLeftCorner(n, n);
  const Index c = 2 * h + 1;
  // Companion form: [0 I; -D2^-1 D0  -D2^-1 D1], D2 = I (x) M.
  Eigen::LLT<Eigen::MatrixXd> mlu(mm);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * dim, 2 * dim);
  a.topRightCorner(dim, dim).setIdentity();
  for (Index ci = 0; ci < c; ++ci) {
    a.block(dim + ci * n, 0, n, dim) = -mlu.solve(d0.middleRows(ci * n, n));
    a.block(dim + ci * n, dim, n, dim) = -mlu.solve(d1.middleRows(ci * n, n));
  }
  Eigen::EigenSolver<Eigen::MatrixXd> es(a, options.hill_sorting == HillSorting::symmetric);
  if (es.info() != Eigen::Success) {
    out.message = "Hill's method: the eigenvalue solver failed";
    return out;
  }
  const Eigen::VectorXcd lambda = es.eigenvalues();
  std::vector<double> key(static_cast<size_t>(2 * dim));
  if (options.hill_sorting == HillSorting::symmetric) {
    const Eigen::MatrixXcd v = es.eigenvectors();
    for (Index e = 0; e < 2 * dim; ++e) {
      double total = 0.0, moment = 0.0;
      for (int k = 0; k <= h; ++k) {
        double wk = v.col(e).segment(cosine_column(k) * n, n).squaredNorm();
        if (k > 0) wk += v.col(e).segment(sine_column(k) * n, n).squaredNorm();
        total += wk;
        moment += k * wk;
      }
      key[static_cast<size_t>(e)] = total > 0.0 ? moment / total : 0.0;
    }
  } else {
    for (Index e = 0; e < 2 * dim; ++e) key[static_cast<size_t>(e)] = std::abs(lambda[e].imag());
  }
  std::vector<Index> order(static_cast<size_t>(2 * dim));
  std::iota(order.begin(), order.end(), Index{0});
  std::stable_sort(order.begin(), order.end(), [&key](Index p, Index q) {
    return key[static_cast<size_t>(p)] < key[static_cast<size_t>(q)];
  });
  out.exponents.resize(2 * n);
  for (Index i = 0; i < 2 * n; ++i) out.exponents[i] = lambda[order[static_cast<size_t>(i)]];
  classify(&out, 2.0 * std::numbers::pi / hm.w, options.stability_tolerance);
  return out;
}

// The eigenvalues nearest a small real shift, nev doubled until they fill a disc
// of radius >= w / sqrt(2) about it: every exponent of the strip with
// Re lambda <= sigma + w/2 is then among them (|multiplier| up to e^pi).
StabilityResult hill_arnoldi(const detail::HillMatrices& hm, Index n,
                             const HarmonicOptions& options) {
  StabilityResult out;
  out.method = "hill";
  const double w = hm.w;
  const double target = w / std::sqrt(2.0);
  const Index size = 2 * hm.d0.rows();
  const int most = static_cast<int>(std::min<Index>(size - 2, 6 * n + 16));
  int nev = std::min(std::max(options.hill_eigenvalues, 2), most);
  double sigma = 1e-3 * w;
  detail::ArnoldiResult r;
  for (;;) {
    r = detail::hill_arnoldi(hm, nev, sigma);
    if (!r.ok && r.message.find("singular") != std::string::npos && sigma > 0.0) {
      sigma = -2.0 * sigma;  // the shift hit an eigenvalue: move it once
      continue;
    }
    if (!r.ok) {
      out.message = "Hill's method (Arnoldi): " + r.message;
      return out;
    }
    if (r.radius >= target + std::abs(sigma) || nev >= most) break;
    nev = std::min(2 * nev, most);
  }
  std::vector<std::complex<double>> ex;
  for (Index i = 0; i < r.eigenvalues.size(); ++i)
    if (in_strip(r.eigenvalues[i], w)) ex.push_back(r.eigenvalues[i]);
  out.exponents = Eigen::Map<const Eigen::VectorXcd>(ex.data(), static_cast<Index>(ex.size()));
  classify(&out, 2.0 * std::numbers::pi / w, options.stability_tolerance);
  out.message = "Hill's method (shift-invert Arnoldi): " + std::to_string(r.eigenvalues.size()) +
                " eigenvalues nearest sigma = " + detail::scientific(sigma) + " 1/s within " +
                detail::scientific(r.radius) + " 1/s (" + std::to_string(ex.size()) +
                " in the strip |Im| <= w/2)";
  if (r.radius < target + std::abs(sigma))
    out.message +=
        "; they do not cover the strip (radius < w/sqrt(2) = " + detail::scientific(target) +
        "): exponents farther from sigma are not checked";
  return out;
}

}  // namespace

StabilityResult hill_stability(HarmonicSystem& system, const Eigen::VectorXd& x, double omega,
                               const HarmonicOptions& options) {
  StabilityResult out;
  out.method = "hill";
  const Index n = system.model().size();
  const int h = system.harmonics();
  const Index dim = n * (2 * h + 1);
  const bool dense = options.hill_solver == HillSolver::dense ||
                     (options.hill_solver == HillSolver::automatic && dim <= kDenseHillSize);
  if (dense && dim > options.hill_max_size) {
    out.message = "Hill's method skipped: n (2H+1) = " + std::to_string(dim) +
                  " > hill_max_size = " + std::to_string(options.hill_max_size) +
                  " (dense; hill_solver = arnoldi has no such limit)";
    return out;
  }
  detail::HillMatrices hm;
  std::string message;
  if (!detail::hill_matrices(system, x, omega, &hm, &message)) {
    out.message = "Hill's method: " + message;
    return out;
  }
  return dense ? hill_dense(hm, n, h, options) : hill_arnoldi(hm, n, options);
}

StabilityResult shooting_stability(const HarmonicSystem& system, const Solution& s,
                                   const HarmonicOptions& options) {
  StabilityResult out;
  out.method = "shooting";
  const Index n = system.model().size();
  const double period = s.period();
  const int steps = options.shooting_steps > 0 ? options.shooting_steps : 16 * system.samples();
  const auto schedule = constant_speed(s.omega);
  MarcherOptions mo;
  mo.scheme = Scheme::newmark;
  mo.rho_inf = 1.0;
  mo.adaptive = false;
  mo.dt_max = period / steps;
  mo.dt_initial = mo.dt_max;
  mo.dt_min = mo.dt_max * 1e-6;
  try {
    Marcher marcher(system.model(), system.elements(), *schedule, mo);
    const Eigen::VectorXd q0 = displacement_at(s, 0.0), v0 = velocity_at(s, 0.0);
    auto shoot = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::VectorXd* end) {
      marcher.set_state(0.0, q, v);
      const MarcherSummary ms = marcher.advance_to(period);
      if (!ms.ok()) {
        out.message = "shooting: the marcher stopped: " + ms.brief();
        return false;
      }
      end->resize(2 * n);
      end->head(n) = marcher.q();
      end->tail(n) = marcher.v();
      return true;
    };
    Eigen::VectorXd base, pert;
    if (!shoot(q0, v0, &base)) return out;
    Eigen::VectorXd start(2 * n);
    start << q0, v0;
    out.periodicity_error = (base - start).norm() / std::max(start.norm(), 1e-300);
    const double qs = std::max(q0.cwiseAbs().maxCoeff(), 1e-12);
    const double vs = std::max(v0.cwiseAbs().maxCoeff(), qs * s.base_frequency());
    Eigen::MatrixXd phi(2 * n, 2 * n);
    for (Index j = 0; j < 2 * n; ++j) {
      Eigen::VectorXd q = q0, v = v0;
      const double hj = 1e-6 * (j < n ? qs : vs);
      if (j < n)
        q[j] += hj;
      else
        v[j - n] += hj;
      if (!shoot(q, v, &pert)) return out;
      phi.col(j) = (pert - base) / hj;
    }
    Eigen::EigenSolver<Eigen::MatrixXd> es(phi, false);
    out.multipliers = es.eigenvalues();
    out.exponents.resize(out.multipliers.size());
    for (Index i = 0; i < out.multipliers.size(); ++i)
      out.exponents[i] = std::log(out.multipliers[i]) / period;
    out.computed = true;
    out.stable = true;
    for (Index i = 0; i < out.multipliers.size(); ++i)
      if (std::abs(out.multipliers[i]) > 1.0 + options.stability_tolerance) out.stable = false;
  } catch (const InputError& e) {
    out.message = std::string("shooting unavailable: ") + e.what();
  }
  return out;
}

}  // namespace rub
