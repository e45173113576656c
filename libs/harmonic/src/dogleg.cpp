// Powell's dogleg trust region (see dogleg.hpp).

#include "dogleg.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace rub::detail {

std::string scientific(double x) {
  std::ostringstream s;
  s.precision(3);
  s << std::scientific << x;
  return s.str();
}

DoglegResult dogleg(DoglegProblem& problem, Eigen::VectorXd* z, int max_iterations,
                    int stall_window) {
  DoglegResult out;
  Eigen::VectorXd r, rt, dn, g, jg, d, zt;
  if (!problem.evaluate(*z, &r, true)) {
    out.message = "the residual cannot be evaluated at the start: " + problem.failure();
    return out;
  }
  // |r| at the iterate after i trials (size: iterations + 1).
  std::vector<double> norm_at{r.norm()};
  double delta = std::numeric_limits<double>::infinity();
  while (true) {
    if (problem.converged(*z, r)) {
      out.converged = true;
      out.message = "converged";
      return out;
    }
    if (out.iterations >= max_iterations) {
      out.message = "no root after " + std::to_string(out.iterations) +
                    " iterations (|r| = " + scientific(r.norm()) + ")";
      return out;
    }
    if (stall_window > 0 && out.iterations >= stall_window &&
        norm_at.back() > 0.5 * norm_at[static_cast<size_t>(out.iterations - stall_window)]) {
      out.message = "stalled: |r| = " + scientific(norm_at.back()) + " after " +
                    std::to_string(out.iterations) + " iterations, " +
                    scientific(norm_at[static_cast<size_t>(out.iterations - stall_window)]) +
                    " " + std::to_string(stall_window) + " iterations before";
      return out;
    }
    const bool newton = problem.newton_step(r, &dn) && dn.allFinite();
    const double nn = newton ? dn.norm() : std::numeric_limits<double>::infinity();
    problem.apply_transpose(r, &g);
    problem.apply(g, &jg);
    const double gg = g.squaredNorm(), jgg = jg.squaredNorm();
    const double r2 = r.squaredNorm();
    bool accepted = false;
    while (!accepted) {
      // The dogleg step d and J d (J dn = -r, J dc = -alpha J g).
      Eigen::VectorXd jd;
      if (newton && nn <= delta) {
        d = dn;
        jd = -r;
      } else {
        const double alpha = jgg > 0.0 ? gg / jgg : 0.0;
        const double gn = std::sqrt(gg);
        if (!(gn > 0.0)) {
          out.message = "the gradient of |r|^2 vanishes away from a root (|r| = " +
                        scientific(std::sqrt(r2)) + ")";
          return out;
        }
        if (!newton || alpha * gn >= delta) {
          // The Cauchy point, or its cut at delta.
          const double s = std::min(alpha * gn, delta) / gn;
          d = -s * g;
          jd = -s * jg;
        } else {
          // dc + beta (dn - dc) with |.| = delta.
          const Eigen::VectorXd dc = -alpha * g;
          const Eigen::VectorXd e = dn - dc;
          const double a2 = e.squaredNorm(), b = dc.dot(e), c = dc.squaredNorm() - delta * delta;
          const double beta = (-b + std::sqrt(std::max(b * b - a2 * c, 0.0))) / a2;
          d = dc + beta * e;
          jd = -(1.0 - beta) * alpha * jg - beta * r;
        }
      }
      const double dnorm = d.norm();
      const double predicted = r2 - (r + jd).squaredNorm();
      zt = *z + d;
      ++out.iterations;
      const bool ok = problem.evaluate(zt, &rt, true);
      const double actual = ok ? r2 - rt.squaredNorm() : -1.0;
      const double rho = predicted > 0.0 ? actual / predicted : (actual > 0.0 ? 1.0 : -1.0);
      if (ok && rho > 1e-4) {
        accepted = true;
        *z = zt;
        r = rt;
        norm_at.push_back(r.norm());
        if (rho > 0.75 && dnorm >= 0.99 * delta)
          delta = 3.0 * dnorm;
        else if (rho < 0.25)
          delta = 0.25 * dnorm;
        else if (!std::isfinite(delta))
          delta = std::max(dnorm, 1e-300);
        continue;
      }
      // Rejected: the kept Jacobian now belongs to zt, but dn, g and J g are z's.
      norm_at.push_back(std::sqrt(r2));
      delta = 0.25 * dnorm;
      if (!(delta > 1e-15 * std::max(z->norm(), 1e-300)) || out.iterations >= max_iterations) {
        // Leave the problem's Jacobian and state at z.
        problem.evaluate(*z, &r, true);
        out.message = (ok ? "the trust region collapsed"
                          : "the residual cannot be evaluated "
                            "near the iterate: " +
                                problem.failure()) +
                      std::string(" after ") + std::to_string(out.iterations) +
                      " iterations (|r| = " + scientific(std::sqrt(r2)) + ")";
        return out;
      }
    }
  }
}

}  // namespace rub::detail
