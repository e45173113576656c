#pragma once
// Powell's dogleg trust region on a square system r(z) = 0 whose Jacobian is
// applied and solved through a callback object (the structured HB Jacobian,
// jacobian.hpp), never formed: the corrector's own minimiser, without the dense
// normal equations and per-call set-up of a general least-squares library.
//
// Each iteration: the Newton step dn = -J^{-1} r; if |dn| <= Delta it is taken,
// else the dogleg path through the Cauchy point -(|g|^2 / |J g|^2) g (g = J^T r)
// is cut at Delta. A trial is accepted when it lowers |r|^2 by at least 1e-4 of
// what the linear model predicts; Delta starts unbounded (full Newton steps near
// a root: quadratic convergence), quarters on a rejection and grows after a good
// step that reached the boundary. Stops when the problem says converged, after
// max_iterations trials, or when Delta falls below 1e-15 of |z| (stagnation);
// with stall_window > 0 also when |r| has not halved over the last stall_window
// trials (a corrector crawling along a valley of |r| that holds no root near it:
// the arclength plane of too long a continuation step past a fold, which used to
// run to max_iterations before the step was halved; issue 13 item 4).

#include <Eigen/Core>
#include <string>

namespace rub::detail {

class DoglegProblem {
 public:
  virtual ~DoglegProblem() = default;
  // r at z; with `jacobian`, the Jacobian at z is kept for the calls below (until
  // the next evaluate()). Returns false when r cannot be evaluated there.
  virtual bool evaluate(const Eigen::VectorXd& z, Eigen::VectorXd* r, bool jacobian) = 0;
  // d = -J^{-1} r with the kept Jacobian; false when J is singular.
  virtual bool newton_step(const Eigen::VectorXd& r, Eigen::VectorXd* d) = 0;
  virtual void apply(const Eigen::VectorXd& v, Eigen::VectorXd* jv) const = 0;
  virtual void apply_transpose(const Eigen::VectorXd& v, Eigen::VectorXd* jtv) const = 0;
  // Whether (z, r) is a root by the caller's criterion.
  virtual bool converged(const Eigen::VectorXd& z, const Eigen::VectorXd& r) const = 0;
  // Why evaluate() failed.
  virtual std::string failure() const = 0;
};

struct DoglegResult {
  bool converged = false;
  int iterations = 0;  // trial points evaluated
  std::string message;
};

// Starts from and overwrites z.
DoglegResult dogleg(DoglegProblem& problem, Eigen::VectorXd* z, int max_iterations,
                    int stall_window = 0);

// x in scientific notation with 4 significant digits ("2.670e+00"), for messages.
std::string scientific(double x);

}  // namespace rub::detail
