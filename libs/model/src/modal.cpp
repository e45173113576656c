// Modal analysis: K phi = lambda M phi, omega = sqrt(lambda). Dense through
// Eigen's generalised self-adjoint solver (Cholesky of M), sparse through
// Spectra's shift-invert Lanczos with a sparse LDLT of K - sigma M.
#include "rub/model/modal.hpp"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

#include "rub/model/error.hpp"

namespace rub {

void ModalOptions::validate() const {
  if (modes < 0)
    throw InputError("modal options: modes = " + std::to_string(modes) + ": must be >= 0");
  if (dense_limit < 0)
    throw InputError("modal options: dense_limit = " + std::to_string(dense_limit) +
                     ": must be >= 0");
  if (!std::isfinite(shift)) throw InputError("modal options: shift must be finite");
}

namespace {

// (K - sigma M)^-1 x for Spectra, factorised by a sparse LDLT. The factorisation
// is done by factor(); Spectra's set_shift then only checks the shift agrees.
class ShiftInvertOperator {
 public:
  using Scalar = double;
  ShiftInvertOperator(const SparseMatrix& k, const SparseMatrix& m) : k_(k), m_(m) {}
  Index rows() const { return k_.rows(); }
  Index cols() const { return k_.cols(); }

  // True when K - sigma M factorises with no (near-)zero pivot.
  bool factor(double sigma) {
    sigma_ = sigma;
    const SparseMatrix a = k_ - sigma * m_;
    solver_.compute(a);
    if (solver_.info() != Eigen::Success) return false;
    const Eigen::VectorXd d = solver_.vectorD().cwiseAbs();
    return d.size() > 0 && std::isfinite(d.maxCoeff()) && d.minCoeff() > 1e-13 * d.maxCoeff();
  }
  void set_shift(double sigma) {
    if (sigma != sigma_ && !factor(sigma))
      throw std::runtime_error("modal analysis: K - sigma M is singular at the shift");
  }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, rows());
    y.noalias() = solver_.solve(x);
  }

 private:
  const SparseMatrix& k_;
  const SparseMatrix& m_;
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>> solver_;
  double sigma_ = std::numeric_limits<double>::quiet_NaN();
};

// Largest K_ii / M_ii: the scale of the spectrum's top, for tolerances and shifts.
double spectrum_scale(const SparseMatrix& mass, const SparseMatrix& stiffness) {
  double scale = 0.0;
  for (Index i = 0; i < mass.rows(); ++i) {
    const double m = mass.coeff(i, i);
    if (m > 0.0) scale = std::max(scale, std::abs(stiffness.coeff(i, i)) / m);
  }
  return scale > 0.0 ? scale : 1.0;
}

// Fills omega, frequency, modal masses; normalises and signs the shapes. lambda
// ascending on entry.
Modes finish(const Eigen::VectorXd& lambda, Eigen::MatrixXd shapes, const SparseMatrix& mass,
             double scale, bool sparse) {
  Modes modes;
  const Index count = lambda.size();
  modes.omega.resize(count);
  modes.modal_mass.resize(count);
  for (Index j = 0; j < count; ++j) {
    double l = lambda(j);
    if (std::abs(l) <= 1e-12 * scale) l = 0.0;  // rigid-body mode: rounding noise
    modes.omega(j) = l >= 0.0 ? std::sqrt(l) : -std::sqrt(-l);
    auto phi = shapes.col(j);
    const double generalised = phi.dot(mass * phi);
    phi /= std::sqrt(generalised);
    Index imax = 0;
    phi.cwiseAbs().maxCoeff(&imax);
    if (phi(imax) < 0.0) phi = -phi;
    modes.modal_mass(j) = 1.0 / (phi(imax) * phi(imax));
  }
  modes.frequency_hz = modes.omega / (2.0 * std::numbers::pi);
  modes.shapes = std::move(shapes);
  modes.used_sparse = sparse;
  return modes;
}

Modes dense_modes(const SparseMatrix& mass, const SparseMatrix& stiffness, Index count) {
  const Eigen::MatrixXd k = Eigen::MatrixXd(stiffness);
  const Eigen::MatrixXd m = Eigen::MatrixXd(mass);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(
      k, m, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  if (solver.info() != Eigen::Success)
    throw InputError("modal analysis: the mass matrix is not positive definite");
  return finish(solver.eigenvalues().head(count), solver.eigenvectors().leftCols(count), mass,
                spectrum_scale(mass, stiffness), false);
}

Modes sparse_modes(const SparseMatrix& mass, const SparseMatrix& stiffness, Index count,
                   double shift) {
  const Index n = mass.rows();
  const double scale = spectrum_scale(mass, stiffness);
  ShiftInvertOperator op(stiffness, mass);
  // A singular K - sigma M (a free-free rotor at sigma = 0) moves the shift
  // below the spectrum's bottom, where K - sigma M is positive definite.
  double sigma = shift;
  bool ok = op.factor(sigma);
  for (double step = 1e-8 * scale; !ok && step <= 1e-2 * scale; step *= 100.0) {
    sigma = shift - step;
    ok = op.factor(sigma);
  }
  if (!ok)
    throw std::runtime_error("modal analysis: K - sigma M could not be factorised near sigma = " +
                             std::to_string(shift));
  Spectra::SparseSymMatProd<double> mass_op(mass);
  const Index ncv = std::min(n, std::max<Index>(2 * count + 1, count + 20));
  Spectra::SymGEigsShiftSolver<ShiftInvertOperator, Spectra::SparseSymMatProd<double>,
                               Spectra::GEigsMode::ShiftInvert>
      solver(op, mass_op, count, ncv, sigma);
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12);
  if (solver.info() != Spectra::CompInfo::Successful)
    throw std::runtime_error(
        "modal analysis: the shift-invert Lanczos iteration did not "
        "converge for " +
        std::to_string(count) + " modes");
  Eigen::MatrixXd vectors = solver.eigenvectors();
  // Rayleigh quotients: exact to the square of the vectors' error.
  Eigen::VectorXd lambda(vectors.cols());
  for (Index j = 0; j < vectors.cols(); ++j) {
    const auto phi = vectors.col(j);
    lambda(j) = phi.dot(stiffness * phi) / phi.dot(mass * phi);
  }
  std::vector<Index> order(static_cast<size_t>(lambda.size()));
  std::iota(order.begin(), order.end(), Index{0});
  std::sort(order.begin(), order.end(), [&](Index a, Index b) { return lambda(a) < lambda(b); });
  Eigen::VectorXd sorted(lambda.size());
  Eigen::MatrixXd shapes(n, lambda.size());
  for (size_t j = 0; j < order.size(); ++j) {
    sorted(static_cast<Index>(j)) = lambda(order[j]);
    shapes.col(static_cast<Index>(j)) = vectors.col(order[j]);
  }
  return finish(sorted, std::move(shapes), mass, scale, true);
}

}  // namespace

Modes modal_analysis(const SparseMatrix& mass, const SparseMatrix& stiffness,
                     const ModalOptions& options) {
  options.validate();
  const Index n = mass.rows();
  if (n == 0 || mass.cols() != n || stiffness.rows() != n || stiffness.cols() != n)
    throw InputError("modal analysis: mass " + std::to_string(mass.rows()) + " x " +
                     std::to_string(mass.cols()) + " and stiffness " +
                     std::to_string(stiffness.rows()) + " x " + std::to_string(stiffness.cols()) +
                     ": must be square, non-empty and of the same size");
  const Index wanted = options.modes == 0 ? n : std::min<Index>(options.modes, n);
  if (n <= options.dense_limit) return dense_modes(mass, stiffness, wanted);
  if (options.modes == 0)
    throw InputError("modal analysis: a model of " + std::to_string(n) +
                     " DOFs (above dense_limit = " + std::to_string(options.dense_limit) +
                     ") needs a number of modes (modes > 0)");
  if (wanted >= n - 1)
    throw InputError("modal analysis: modes = " + std::to_string(options.modes) +
                     ": the sparse solver finds at most n - 2 = " + std::to_string(n - 2) +
                     " modes; raise dense_limit for all of them");
  return sparse_modes(mass, stiffness, wanted, options.shift);
}

double mode_crossing_speed(const LinearModel& model, int mode, double order,
                           const std::string& where, double* frequency_hz) {
  if (mode < 1 || mode > model.size())
    throw InputError(where + ": mode " + std::to_string(mode) + ": the model has " +
                     std::to_string(model.size()) + " modes (counted from 1)");
  if (!(order > 0.0) || !std::isfinite(order))
    throw InputError(where + ": engine order must be > 0");
  ModalOptions options;
  options.modes = model.size() <= options.dense_limit ? 0 : mode;
  auto frequency = [&](double omega) {
    const Modes m = modal_analysis(model.mass(), model.stiffness_at(omega), options);
    if (m.omega.size() < mode)
      throw InputError(where + ": the modal analysis found fewer than " + std::to_string(mode) +
                       " modes");
    return m.omega(mode - 1);
  };
  double w = frequency(0.0);
  double omega = w / order;
  if (model.speed_dependent()) {
    bool converged = false;
    for (int i = 0; i < 100 && !converged; ++i) {
      w = frequency(omega);
      const double next = w / order;
      converged = std::abs(next - omega) <= 1e-12 * std::max(std::abs(next), 1e-300);
      omega = next;
    }
    if (!converged)
      throw InputError(where + ": mode " + std::to_string(mode) + " and engine order " +
                       std::to_string(order) +
                       ": no crossing found (the fixed-point iteration Omega = w_k(Omega) / "
                       "order did not converge in 100 steps)");
  }
  if (!(omega > 0.0))
    throw InputError(where + ": mode " + std::to_string(mode) +
                     " is a rigid-body mode (zero frequency): it has no resonance speed");
  if (frequency_hz) *frequency_hz = w / (2.0 * std::numbers::pi);
  return omega;
}

}  // namespace rub
