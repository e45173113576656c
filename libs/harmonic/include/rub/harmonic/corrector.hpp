#pragma once
// The harmonic-balance corrector: the root of the condensed HB residual at a
// fixed speed, or on the arclength hyperplane of continuation, by one of
//  - newton (default): Powell's dogleg trust region on the structured Jacobian
//    (jacobian.hpp): each Newton step is one small dense solve on the unknowns
//    that contact touches, exact and regular at turning points (the arclength
//    row is a border of that solve);
//  - ceres: Ceres Solver's dogleg on the dense Jacobian, one CostFunction with
//    one parameter block (the reference; Ceres is included by
//    ceres_corrector.cpp only).
//
// A least-squares minimum that is not a root is a failure, never a point: the
// final residual is re-evaluated and accepted only when
//   |r| <= tolerance * residual_scale   or   |r| <= absolute_tolerance
// (and, on the arclength, |t . (z - z_pred)| <= tolerance * |z|).

#include <Eigen/Core>
#include <string>

#include "rub/harmonic/system.hpp"

namespace rub {

struct CorrectorResult {
  bool converged = false;
  int iterations = 0;          // Ceres steps taken (successful + unsuccessful)
  double residual_norm = 0.0;  // |r| at the returned x (HB rows only), N
  double residual_scale = 0.0;
  std::string message;         // why it stopped
};

// Fixed speed: solves r(x, omega) = 0 for x, starting from and overwriting x.
CorrectorResult correct_point(HarmonicSystem& system, double omega, Eigen::VectorXd* x,
                              const HarmonicOptions& options);

// Pseudo-arclength: unknowns (x, omega), with the extra equation
//   tangent . (z - z_pred) = 0,  z = (kappa x, omega),
// i.e. the corrected point lies on the hyperplane through the predicted point
// z_pred orthogonal to the (unit) tangent. x and omega start at the predictor
// and are overwritten. `step` is the arclength step (for the tolerance and the
// weight of the extra row).
CorrectorResult correct_arclength(HarmonicSystem& system, Eigen::VectorXd* x, double* omega,
                                  const Eigen::VectorXd& tangent, const Eigen::VectorXd& z_pred,
                                  double kappa, double step, double force_scale,
                                  const HarmonicOptions& options);

// Whether this Ceres build has a sparse linear algebra library (SuiteSparse or
// Eigen sparse), needed by linear_solver = "sparse_normal_cholesky"; without
// one that choice falls back to "auto".
bool sparse_linear_solver_available();

}  // namespace rub
