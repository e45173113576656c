// The Ceres corrector (corrector = ceres; see corrector.hpp). The only
// translation unit of libs/harmonic that includes Ceres (its headers are
// expensive to compile).

#include "corrector_backends.hpp"
#include "rub/harmonic/corrector.hpp"

#include <ceres/ceres.h>
#include <ceres/version.h>
#include <fftw3.h>

#include <cmath>
#include <vector>

#include "rub/harmonic/version.hpp"

namespace rub {

const char* harmonic_backend() {
  static const std::string text = std::string(fftw_version) + " + Ceres " + CERES_VERSION_STRING;
  return text.c_str();
}

namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Residual rows: the HB residual, then (arclength only) the weighted
// arclength equation. One parameter block: x, then (arclength only) omega.
class HbCost final : public ceres::CostFunction {
 public:
  HbCost(HarmonicSystem* system, double omega, const Eigen::VectorXd* tangent,
         const Eigen::VectorXd* z_pred, double kappa, double weight)
      : system_(system),
        omega_(omega),
        tangent_(tangent),
        z_pred_(z_pred),
        kappa_(kappa),
        weight_(weight),
        dim_(system->unknowns()),
        arclength_(tangent != nullptr),
        r_(dim_),
        j_(dim_, dim_),
        dw_(dim_) {
    const int size = static_cast<int>(dim_ + (arclength_ ? 1 : 0));
    set_num_residuals(size);
    mutable_parameter_block_sizes()->push_back(size);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* p = parameters[0];
    const Eigen::Map<const Eigen::VectorXd> x(p, dim_);
    const double omega = arclength_ ? p[dim_] : omega_;
    const bool want_j = jacobians != nullptr && jacobians[0] != nullptr;
    // On the arclength the speed moves: keep the W-derivatives with every update so
    // that the Jacobian at an accepted trial point reuses the same factorisations.
    if (arclength_ && !system_->prepare(omega, true)) return false;
    Eigen::Ref<Eigen::VectorXd> r(r_), dw(dw_);
    Eigen::Ref<Eigen::MatrixXd> jm(j_);
    if (!system_->evaluate(x, omega, r, want_j ? &jm : nullptr,
                           want_j && arclength_ ? &dw : nullptr))
      return false;
    Eigen::Map<Eigen::VectorXd> out(residuals, num_residuals());
    out.head(dim_) = r_;
    if (arclength_) {
      double g = tangent_->coeff(dim_) * (omega - z_pred_->coeff(dim_));
      for (Index i = 0; i < dim_; ++i) g += tangent_->coeff(i) * (kappa_ * x[i] - z_pred_->coeff(i));
      out[dim_] = weight_ * g;
    }
    if (want_j) {
      Eigen::Map<RowMajor> jac(jacobians[0], num_residuals(), num_residuals());
      jac.topLeftCorner(dim_, dim_) = j_;
      if (arclength_) {
        jac.col(dim_).head(dim_) = dw_;
        jac.row(dim_).head(dim_) = (weight_ * kappa_) * tangent_->head(dim_).transpose();
        jac(dim_, dim_) = weight_ * tangent_->coeff(dim_);
      }
    }
    return true;
  }

 private:
  HarmonicSystem* system_;
  double omega_;
  const Eigen::VectorXd* tangent_;
  const Eigen::VectorXd* z_pred_;
  double kappa_, weight_;
  Index dim_;
  bool arclength_;
  // Evaluate() is const in Ceres; the workspace is the cost function's own.
  mutable Eigen::VectorXd r_;
  mutable Eigen::MatrixXd j_;
  mutable Eigen::VectorXd dw_;
};

// Stops Ceres as soon as the residual is a root by our criterion.
class RootReached final : public ceres::IterationCallback {
 public:
  RootReached(const HarmonicSystem* system, const HarmonicOptions& options)
      : system_(system), options_(options) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    const double norm = std::sqrt(2.0 * s.cost);
    if (norm <= options_.absolute_tolerance ||
        norm <= 0.1 * options_.tolerance * system_->residual_scale())
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const HarmonicSystem* system_;
  const HarmonicOptions& options_;
};

ceres::LinearSolverType choose_solver(CorrectorSolver choice, Index size) {
  if (choice == CorrectorSolver::dense_qr) return ceres::DENSE_QR;
  if (choice == CorrectorSolver::dense_normal_cholesky) return ceres::DENSE_NORMAL_CHOLESKY;
  if (choice == CorrectorSolver::sparse_normal_cholesky && sparse_linear_solver_available())
    return ceres::SPARSE_NORMAL_CHOLESKY;
  // auto: the Jacobian is one dense block, so the dense solvers are the right
  // ones; QR is the more robust, normal equations the faster for large blocks.
  return size <= 400 ? ceres::DENSE_QR : ceres::DENSE_NORMAL_CHOLESKY;
}

CorrectorResult run(HarmonicSystem& system, double* parameters, Index size, HbCost* cost,
                    const HarmonicOptions& options) {
  // A start where the residual cannot be evaluated (an element failure) is
  // reported here rather than by Ceres' log.
  {
    std::vector<double> r(static_cast<size_t>(cost->num_residuals()));
    const double* blocks[] = {parameters};
    if (!cost->Evaluate(blocks, r.data(), nullptr)) {
      CorrectorResult out;
      out.message = "the residual cannot be evaluated at the start: " + system.message();
      return out;
    }
  }
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  problem.AddResidualBlock(cost, nullptr, parameters);
  RootReached root(&system, options);
  ceres::Solver::Options so;
  so.linear_solver_type = choose_solver(options.linear_solver, size);
  // Powell's dogleg takes the full Gauss-Newton (here: Newton) step whenever it
  // lies in the trust region, so the corrector converges quadratically near a
  // root; Levenberg-Marquardt's diagonal damping stalls on the arclength system,
  // whose extra row is scaled unlike the HB rows.
  so.trust_region_strategy_type = ceres::DOGLEG;
  so.dogleg_type = ceres::TRADITIONAL_DOGLEG;
  so.initial_trust_region_radius = 1e8;
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = 1e-16;
  so.gradient_tolerance = 1e-20;
  so.parameter_tolerance = 1e-14;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  so.callbacks.push_back(&root);
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  CorrectorResult out;
  out.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
  out.message = summary.message;
  return out;
}

}  // namespace

bool sparse_linear_solver_available() {
  return ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE) ||
         ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::EIGEN_SPARSE);
}

namespace detail {

CorrectorResult ceres_point(HarmonicSystem& system, double omega, Eigen::VectorXd* x,
                            const HarmonicOptions& options) {
  HbCost cost(&system, omega, nullptr, nullptr, 0.0, 0.0);
  return run(system, x->data(), system.unknowns(), &cost, options);
}

CorrectorResult ceres_arclength(HarmonicSystem& system, Eigen::VectorXd* p,
                                const Eigen::VectorXd& tangent, const Eigen::VectorXd& z_pred,
                                double kappa, double weight, const HarmonicOptions& options) {
  HbCost cost(&system, 0.0, &tangent, &z_pred, kappa, weight);
  return run(system, p->data(), p->size(), &cost, options);
}

}  // namespace detail
}  // namespace rub
