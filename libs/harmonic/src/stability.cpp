// Hill's method and shooting for the stability of HB points (see stability.hpp).

#include "rub/harmonic/stability.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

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

StabilityResult hill_stability(HarmonicSystem& system, const Eigen::VectorXd& x, double omega,
                               const HarmonicOptions& options) {
  StabilityResult out;
  out.method = "hill";
  const Index n = system.model().size(), m = system.nonlinear_size();
  const int h = system.harmonics();
  const Index c = 2 * h + 1, dim = n * c;
  if (dim > options.hill_max_size) {
    out.message = "Hill's method skipped: n (2H+1) = " + std::to_string(dim) +
                  " > hill_max_size = " + std::to_string(options.hill_max_size);
    return out;
  }
  Eigen::MatrixXd jq, jv;
  if (m > 0 && !system.nonlinear_jacobians(x, omega, &jq, &jv)) {
    out.message = "Hill's method: " + system.message();
    return out;
  }
  const double w = omega / system.nu();
  const Eigen::MatrixXd mm = Eigen::MatrixXd(system.model().mass());
  const Eigen::MatrixXd kk = Eigen::MatrixXd(system.linear_part().stiffness(omega));
  const Eigen::MatrixXd cc = Eigen::MatrixXd(system.linear_part().damping(omega));
  Eigen::MatrixXd d0 = Eigen::MatrixXd::Zero(dim, dim), d1 = d0;
  auto blk = [n](Eigen::MatrixXd& a, Index r, Index col) { return a.block(r * n, col * n, n, n); };
  blk(d0, 0, 0) = kk;
  blk(d1, 0, 0) = cc;
  for (int k = 1; k <= h; ++k) {
    const Index a = cosine_column(k), b = sine_column(k);
    const double kw = k * w;
    blk(d0, a, a) = kk - kw * kw * mm;
    blk(d0, b, b) = kk - kw * kw * mm;
    blk(d0, a, b) = kw * cc;
    blk(d0, b, a) = -kw * cc;
    blk(d1, a, a) = cc;
    blk(d1, b, b) = cc;
    blk(d1, a, b) = 2.0 * kw * mm;
    blk(d1, b, a) = -2.0 * kw * mm;
  }
  if (m > 0) {
    // J_nl = Jq + Jv Nabla (Nabla a_l = -l w b_l, Nabla b_l = l w a_l), scattered to the full layout.
    Eigen::MatrixXd jn = jq;
    for (int l = 1; l <= h; ++l) {
      jn.middleCols(cosine_column(l) * m, m) -= (l * w) * jv.middleCols(sine_column(l) * m, m);
      jn.middleCols(sine_column(l) * m, m) += (l * w) * jv.middleCols(cosine_column(l) * m, m);
    }
    const auto& nl = system.nonlinear_dofs();
    for (Index ci = 0; ci < c; ++ci)
      for (Index i = 0; i < m; ++i)
        for (Index cj = 0; cj < c; ++cj)
          for (Index j = 0; j < m; ++j) {
            const Index row = ci * n + nl[static_cast<size_t>(i)];
            const Index col = cj * n + nl[static_cast<size_t>(j)];
            d0(row, col) -= jn(ci * m + i, cj * m + j);
            d1(row, col) -= jv(ci * m + i, cj * m + j);
          }
  }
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
  classify(&out, 2.0 * std::numbers::pi / w, options.stability_tolerance);
  return out;
}

StabilityResult shooting_stability(const HarmonicSystem& system, const Solution& s,
                                   const HarmonicOptions& options) {
  StabilityResult out;
  out.method = "shooting";
  const Index n = system.model().size();
  const double period = s.period();
  const int steps = options.shooting_steps > 0 ? options.shooting_steps
                                               : 16 * system.samples();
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
