#pragma once
// GradientChecker-style helper for the Element contract (STYLE.md 3, 7).
//
// check_gradients() evaluates an element once with every output requested
// (outputs poisoned with NaN beforehand), checks that each requested output was
// written and is finite, that the force is identical when no Jacobian is asked
// for, and holds the analytic dfdq and dfdv against central finite differences
// of the force: step h_j = h0 * max(scale_j, |x_j|) with h0 = eps^(1/3), and the
// relative error of an entry
//   max(0, |J_ij - D_ij| - noise_j) / max(|J_ij|, |D_ij|, floor * max_ij max(|J|, |D|), tiny)
// where noise_j = 4 eps max|f| / h_j bounds the round-off of the difference
// quotient (entries below what differences can resolve are not judged) and the
// floor keeps entries many orders below the largest from dominating. The result
// holds the worst relative error of each Jacobian.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <string>

#include "rub/elements/element.hpp"

namespace rub::testing {

struct GradientCheckOptions {
  double relative_step = std::cbrt(std::numeric_limits<double>::epsilon());
  double q_scale = 1.0;  // characteristic displacement: h = h0 * max(q_scale, |q_j|)
  double v_scale = 1.0;  // characteristic velocity
  double floor = 1e-8;   // entries below floor * largest entry are judged against that level
};

struct GradientCheckResult {
  double dfdq_error = 0.0;  // worst relative error of dfdq
  double dfdv_error = 0.0;  // worst relative error of dfdv
  bool outputs_written = true;  // every requested output finite after the call
  bool force_consistent = true; // force identical with and without Jacobians requested
  Status status = Status::ok;
  std::string message;  // what went wrong, empty when all is well
  Eigen::MatrixXd dfdq, dfdv;        // analytic
  Eigen::MatrixXd dfdq_fd, dfdv_fd;  // finite differences
  Eigen::VectorXd force;
  double worst() const { return std::max(dfdq_error, dfdv_error); }
  bool ok(double tolerance) const {
    return status == Status::ok && outputs_written && force_consistent && worst() <= tolerance;
  }
};

namespace detail {

inline double worst_relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& d,
                                   const Eigen::VectorXd& noise, double floor) {
  if (a.size() == 0) return 0.0;
  const double largest = std::max(a.cwiseAbs().maxCoeff(), d.cwiseAbs().maxCoeff());
  const double level = std::max(floor * largest, std::numeric_limits<double>::min());
  double worst = 0.0;
  for (Eigen::Index j = 0; j < a.cols(); ++j)
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      const double denom = std::max({std::abs(a(i, j)), std::abs(d(i, j)), level});
      const double diff = std::max(0.0, std::abs(a(i, j) - d(i, j)) - noise[j]);
      worst = std::max(worst, diff / denom);
    }
  return worst;
}

// Force only; trial history from a fresh clone of committed (if any).
inline Eigen::VectorXd force_at(const Element& e, const Step& step, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& v, const History* committed) {
  Eigen::VectorXd f = Eigen::VectorXd::Constant(q.size(), std::numeric_limits<double>::quiet_NaN());
  std::unique_ptr<History> trial = committed ? committed->clone() : nullptr;
  e.evaluate(step, q, v, committed, f, nullptr, nullptr, trial.get());
  return f;
}

}  // namespace detail

// Checks one state (q, v) of `element` on `step` with the given committed
// history (may be null for a history-free element).
inline GradientCheckResult check_gradients(const Element& element, const Step& step,
                                           const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                           const History* committed = nullptr,
                                           const GradientCheckOptions& options = {}) {
  GradientCheckResult r;
  const Eigen::Index n = static_cast<Eigen::Index>(element.dofs().size());
  std::ostringstream msg;
  if (q.size() != n || v.size() != n) {
    r.status = Status::fatal;
    r.message = "state size differs from dofs()";
    return r;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.force = Eigen::VectorXd::Constant(n, nan);
  r.dfdq = Eigen::MatrixXd::Constant(n, n, nan);
  r.dfdv = Eigen::MatrixXd::Constant(n, n, nan);
  std::unique_ptr<History> trial = committed ? committed->clone() : nullptr;
  {
    Eigen::Ref<Eigen::VectorXd> f(r.force);
    Eigen::Ref<Eigen::MatrixXd> jq(r.dfdq), jv(r.dfdv);
    r.status = element.evaluate(step, q, v, committed, f, &jq, &jv, trial.get());
  }
  if (r.status != Status::ok) msg << "evaluate returned status " << static_cast<int>(r.status) << "; ";
  if (!r.force.allFinite()) r.outputs_written = false, msg << "force not written/finite; ";
  if (!r.dfdq.allFinite()) r.outputs_written = false, msg << "dfdq not written/finite; ";
  if (!r.dfdv.allFinite()) r.outputs_written = false, msg << "dfdv not written/finite; ";

  // Same force without Jacobians (and with no trial history asked for).
  {
    Eigen::VectorXd f2 = Eigen::VectorXd::Constant(n, nan);
    element.evaluate(step, q, v, committed, f2, nullptr, nullptr, nullptr);
    if (!(f2.array() == r.force.array()).all()) {
      r.force_consistent = false;
      msg << "force differs when no Jacobian is requested; ";
    }
  }

  const double h0 = options.relative_step;
  r.dfdq_fd.resize(n, n);
  r.dfdv_fd.resize(n, n);
  Eigen::VectorXd noise_q(n), noise_v(n);
  const double eps = std::numeric_limits<double>::epsilon();
  for (Eigen::Index j = 0; j < n; ++j) {
    {
      const double h = h0 * std::max(options.q_scale, std::abs(q[j]));
      Eigen::VectorXd qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      const double step_taken = qp[j] - qm[j];  // exact representable difference
      const Eigen::VectorXd fp = detail::force_at(element, step, qp, v, committed);
      const Eigen::VectorXd fm = detail::force_at(element, step, qm, v, committed);
      r.dfdq_fd.col(j) = (fp - fm) / step_taken;
      noise_q[j] = 4.0 * eps * std::max(fp.cwiseAbs().maxCoeff(), fm.cwiseAbs().maxCoeff()) /
                   step_taken;
    }
    {
      const double h = h0 * std::max(options.v_scale, std::abs(v[j]));
      Eigen::VectorXd vp = v, vm = v;
      vp[j] += h;
      vm[j] -= h;
      const double step_taken = vp[j] - vm[j];
      const Eigen::VectorXd fp = detail::force_at(element, step, q, vp, committed);
      const Eigen::VectorXd fm = detail::force_at(element, step, q, vm, committed);
      r.dfdv_fd.col(j) = (fp - fm) / step_taken;
      noise_v[j] = 4.0 * eps * std::max(fp.cwiseAbs().maxCoeff(), fm.cwiseAbs().maxCoeff()) /
                   step_taken;
    }
  }
  if (r.outputs_written) {
    r.dfdq_error = detail::worst_relative_error(r.dfdq, r.dfdq_fd, noise_q, options.floor);
    r.dfdv_error = detail::worst_relative_error(r.dfdv, r.dfdv_fd, noise_v, options.floor);
  } else {
    r.dfdq_error = r.dfdv_error = std::numeric_limits<double>::infinity();
  }
  r.message = msg.str();
  return r;
}

}  // namespace rub::testing
