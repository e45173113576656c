#pragma once
// The two correctors behind correct_point() and correct_arclength()
// (corrector.hpp): the structured dogleg Newton (newton_corrector.cpp, the
// default) and Ceres (ceres_corrector.cpp, the reference). Each iterates and
// reports its iterations and why it stopped; the caller makes the explicit root
// test at the point returned.
//
// Arclength unknowns p = (x, omega); the extra residual row is
//   weight * (tangent . (z - z_pred)),  z = (kappa x, omega).

#include <Eigen/Core>

#include "rub/harmonic/corrector.hpp"

namespace rub::detail {

CorrectorResult newton_point(HarmonicSystem& system, double omega, Eigen::VectorXd* x,
                             const HarmonicOptions& options);
CorrectorResult newton_arclength(HarmonicSystem& system, Eigen::VectorXd* p,
                                 const Eigen::VectorXd& tangent, const Eigen::VectorXd& z_pred,
                                 double kappa, double weight, double zsize, double step,
                                 const HarmonicOptions& options);

CorrectorResult ceres_point(HarmonicSystem& system, double omega, Eigen::VectorXd* x,
                            const HarmonicOptions& options);
CorrectorResult ceres_arclength(HarmonicSystem& system, Eigen::VectorXd* p,
                                const Eigen::VectorXd& tangent, const Eigen::VectorXd& z_pred,
                                double kappa, double weight, const HarmonicOptions& options);

// The arclength equation tangent . (z - z_pred) at p = (x, omega).
double arclength_equation(const Eigen::VectorXd& p, const Eigen::VectorXd& tangent,
                          const Eigen::VectorXd& z_pred, double kappa);
// The root tests shared by both correctors and the final check.
bool is_root(double norm, double scale, double tolerance, const HarmonicOptions& options);
bool on_plane(double g, double zsize, double step, const HarmonicOptions& options);

}  // namespace rub::detail
