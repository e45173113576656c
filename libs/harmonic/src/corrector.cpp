// correct_point and correct_arclength: the chosen corrector, then the explicit
// root test at the point it returns (see corrector.hpp).

#include "rub/harmonic/corrector.hpp"

#include <cmath>

#include "corrector_backends.hpp"
#include "dogleg.hpp"

namespace rub {
namespace {

const char* corrector_name(const HarmonicOptions& o) {
  return o.corrector == CorrectorMethod::ceres ? "Ceres" : "dogleg";
}

}  // namespace

namespace detail {

double arclength_equation(const Eigen::VectorXd& p, const Eigen::VectorXd& tangent,
                          const Eigen::VectorXd& z_pred, double kappa) {
  const Index dim = p.size() - 1;
  double g = tangent[dim] * (p[dim] - z_pred[dim]);
  for (Index i = 0; i < dim; ++i) g += tangent[i] * (kappa * p[i] - z_pred[i]);
  return g;
}

bool is_root(double norm, double scale, double tolerance, const HarmonicOptions& options) {
  return norm <= tolerance * scale || norm <= options.absolute_tolerance;
}

bool on_plane(double g, double zsize, double step, const HarmonicOptions& options) {
  return std::abs(g) <= (options.tolerance + 1e-14) * std::max(zsize, step);
}

}  // namespace detail

CorrectorResult correct_point(HarmonicSystem& system, double omega, Eigen::VectorXd* x,
                              const HarmonicOptions& options) {
  const Index dim = system.unknowns();
  CorrectorResult out;
  if (dim > 0)
    out = options.corrector == CorrectorMethod::ceres
              ? detail::ceres_point(system, omega, x, options)
              : detail::newton_point(system, omega, x, options);
  // The explicit root test at the returned point.
  Eigen::VectorXd r(dim);
  if (!system.evaluate(*x, omega, r, nullptr, nullptr)) {
    out.converged = false;
    out.message = system.message();
    return out;
  }
  out.residual_norm = r.norm();
  out.residual_scale = system.residual_scale();
  out.converged = dim == 0 || detail::is_root(out.residual_norm, out.residual_scale,
                                              options.tolerance, options);
  if (!out.converged)
    out.message = "not a root: |r| = " + detail::scientific(out.residual_norm) + " N > tolerance " +
                  detail::scientific(options.tolerance) + " x scale " +
                  detail::scientific(out.residual_scale) + " N after " +
                  std::to_string(out.iterations) + " iterations (" + corrector_name(options) +
                  ": " + out.message + ")";
  return out;
}

CorrectorResult correct_arclength(HarmonicSystem& system, Eigen::VectorXd* x, double* omega,
                                  const Eigen::VectorXd& tangent, const Eigen::VectorXd& z_pred,
                                  double kappa, double step, double force_scale,
                                  const HarmonicOptions& options) {
  const Index dim = system.unknowns();
  Eigen::VectorXd p(dim + 1);
  p.head(dim) = *x;
  p[dim] = *omega;
  // Weight of the arclength row: force per unit of z, so that its round-off
  // (eps |z|) weighs like the HB rows' own (eps x force scale); a heavier row
  // would hide the HB residual below its round-off on short steps.
  const double zsize = std::max(kappa * x->norm(), std::abs(*omega));
  const double weight = (force_scale > 0.0 ? force_scale : 1.0) / std::max(zsize, 1e-300);
  CorrectorResult out =
      options.corrector == CorrectorMethod::ceres
          ? detail::ceres_arclength(system, &p, tangent, z_pred, kappa, weight, options)
          : detail::newton_arclength(system, &p, tangent, z_pred, kappa, weight, zsize, step,
                                     options);
  *x = p.head(dim);
  *omega = p[dim];
  Eigen::VectorXd r(dim);
  if (!system.evaluate(*x, *omega, r, nullptr, nullptr)) {
    out.converged = false;
    out.message = system.message();
    return out;
  }
  const double g = detail::arclength_equation(p, tangent, z_pred, kappa);
  out.residual_norm = r.norm();
  out.residual_scale = system.residual_scale();
  const bool root = dim == 0 || detail::is_root(out.residual_norm, out.residual_scale,
                                                options.tolerance, options);
  // |weight g| <= tolerance * force scale, as for the HB rows.
  const bool plane = detail::on_plane(g, zsize, step, options);
  out.converged = root && plane;
  if (!out.converged)
    out.message = std::string(root ? "off the arclength plane" : "not a root") +
                  ": |r| = " + detail::scientific(out.residual_norm) + " N (scale " +
                  detail::scientific(out.residual_scale) + " N) after " +
                  std::to_string(out.iterations) + " iterations (" + corrector_name(options) +
                  ": " + out.message + ")";
  return out;
}

}  // namespace rub
