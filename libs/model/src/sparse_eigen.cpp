// Shift-invert Lanczos (Spectra) on a CHOLMOD factorisation of K - sigma M.
#include "rub/model/sparse_eigen.hpp"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "rub/model/error.hpp"
#include "rub/model/sparse_cholesky.hpp"

namespace rub {

void SparseEigenOptions::validate() const {
  if (count < 1) throw InputError("sparse eigensolver: count = " + std::to_string(count) + ": must be >= 1");
  if (!std::isfinite(shift)) throw InputError("sparse eigensolver: the shift must be finite");
  if (!(fallback > 0.0) || !std::isfinite(fallback))
    throw InputError("sparse eigensolver: fallback must be > 0");
  if (!(tolerance > 0.0) || tolerance >= 1.0)
    throw InputError("sparse eigensolver: tolerance must be in (0, 1)");
  if (max_iterations < 1) throw InputError("sparse eigensolver: max_iterations must be >= 1");
}

namespace {

// (K - sigma M)^-1 for Spectra. The factorisation is made before the solver is
// built; Spectra's set_shift only confirms the shift.
class ShiftInvert {
 public:
  using Scalar = double;
  ShiftInvert(const SparseCholesky& factor, double sigma) : factor_(factor), sigma_(sigma) {}
  Index rows() const { return factor_.rows(); }
  Index cols() const { return factor_.rows(); }
  void set_shift(double sigma) {
    RUB_DEMAND(sigma == sigma_, "shift-invert operator asked for another shift");
  }
  void perform_op(const double* x, double* y) const { factor_.solve(x, y); }

 private:
  const SparseCholesky& factor_;
  double sigma_;
};

}  // namespace

SparseEigenResult lowest_eigenpairs(const SparseMatrix& stiffness, const SparseMatrix& mass,
                                    const SparseEigenOptions& options) {
  options.validate();
  const Index n = stiffness.rows();
  if (n == 0 || stiffness.cols() != n || mass.rows() != n || mass.cols() != n)
    throw InputError("sparse eigensolver: stiffness " + std::to_string(stiffness.rows()) + " x " +
                     std::to_string(stiffness.cols()) + " and mass " + std::to_string(mass.rows()) +
                     " x " + std::to_string(mass.cols()) + ": must be square and of one size");
  if (options.count >= n - 1)
    throw InputError("sparse eigensolver: count = " + std::to_string(options.count) +
                     ": at most n - 2 = " + std::to_string(n - 2) + " eigenpairs of a " +
                     std::to_string(n) + "-DOF problem");
  SparseEigenResult result;
  std::optional<SparseCholesky> factor;
  double sigma = options.shift;
  double step = options.fallback;
  for (int attempt = 0; attempt < 8; ++attempt) {
    SparseMatrix shifted = stiffness - sigma * mass;
    shifted.makeCompressed();
    factor.emplace(shifted);
    ++result.factorisations;
    if (factor->ok()) break;
    factor.reset();
    sigma = options.shift - step;
    step *= 100.0;
  }
  if (!factor)
    throw std::runtime_error("sparse eigensolver: K - sigma M is not positive definite down to sigma = " +
                             std::to_string(sigma) + " (is M positive definite?)");
  SparseEigenResult solved = lowest_eigenpairs(stiffness, mass, *factor, sigma, options);
  solved.factorisations = result.factorisations;
  return solved;
}

SparseEigenResult lowest_eigenpairs(const SparseMatrix& stiffness, const SparseMatrix& mass,
                                    const SparseCholesky& factor, double sigma,
                                    const SparseEigenOptions& options) {
  options.validate();
  const Index n = stiffness.rows();
  RUB_DEMAND(factor.ok() && factor.rows() == n && mass.rows() == n,
             "lowest_eigenpairs: the factorisation does not fit the problem");
  if (options.count >= n - 1)
    throw InputError("sparse eigensolver: count = " + std::to_string(options.count) +
                     ": at most n - 2 = " + std::to_string(n - 2) + " eigenpairs of a " +
                     std::to_string(n) + "-DOF problem");
  SparseEigenResult result;
  result.shift = sigma;
  ShiftInvert op(factor, sigma);
  Spectra::SparseSymMatProd<double> mass_op(mass);
  const Index count = options.count;
  const Index ncv = std::min<Index>(
      n, options.subspace > count ? options.subspace : std::max<Index>(2 * count + 1, count + 20));
  Spectra::SymGEigsShiftSolver<ShiftInvert, Spectra::SparseSymMatProd<double>,
                               Spectra::GEigsMode::ShiftInvert>
      solver(op, mass_op, count, ncv, sigma);
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, options.max_iterations, options.tolerance);
  if (solver.info() != Spectra::CompInfo::Successful)
    throw std::runtime_error("sparse eigensolver: the shift-invert Lanczos iteration did not converge for " +
                             std::to_string(count) + " eigenpairs (" + std::to_string(ncv) +
                             " Lanczos vectors, " + std::to_string(options.max_iterations) + " restarts)");
  Eigen::MatrixXd vectors = solver.eigenvectors();
  // Rayleigh quotients: exact to the square of the vectors' error; M-normalised.
  Eigen::VectorXd lambda(vectors.cols());
  for (Index j = 0; j < vectors.cols(); ++j) {
    auto phi = vectors.col(j);
    const double mm = phi.dot(mass * phi);
    phi /= std::sqrt(mm);
    lambda(j) = phi.dot(stiffness * phi);
  }
  std::vector<Index> order(static_cast<size_t>(lambda.size()));
  std::iota(order.begin(), order.end(), Index{0});
  std::sort(order.begin(), order.end(), [&](Index a, Index b) { return lambda(a) < lambda(b); });
  result.lambda.resize(lambda.size());
  result.vectors.resize(n, lambda.size());
  for (size_t j = 0; j < order.size(); ++j) {
    result.lambda(static_cast<Index>(j)) = lambda(order[j]);
    result.vectors.col(static_cast<Index>(j)) = vectors.col(order[j]);
  }
  return result;
}

}  // namespace rub
