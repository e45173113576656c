#pragma once
// SparseCholesky: a sparse Cholesky factorisation A = L L^T of a symmetric
// positive definite matrix (CHOLMOD's supernodal factorisation from
// SuiteSparse), and solves with it. It serves the large sparse problems of the
// model library: the constraint modes K_ii^-1 K_ib of a Craig-Bampton
// reduction and the shift-invert operator (K - sigma M)^-1 of the Lanczos
// eigensolver (sparse_eigen.hpp). CHOLMOD's headers stay inside the one .cpp.
//
// Not copyable (it owns CHOLMOD's workspace); movable.

#include <Eigen/Dense>
#include <memory>

#include "rub/model/linear_model.hpp"

namespace rub {

class SparseCholesky {
 public:
  // Factorises the symmetric matrix `a` (both triangles stored, or either:
  // only the lower triangle is read). ok() tells whether it was positive
  // definite; a matrix that is not (or is singular to working precision)
  // leaves ok() false and solve() unusable.
  explicit SparseCholesky(const SparseMatrix& a);
  ~SparseCholesky();
  SparseCholesky(SparseCholesky&&) noexcept;
  SparseCholesky& operator=(SparseCholesky&&) noexcept;
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  bool ok() const;
  Index rows() const;
  // Non-zeros of the factor L (for reports of the memory it takes).
  double factor_nonzeros() const;

  // x = A^-1 b for every column of b (b.rows() == rows()). Requires ok().
  Eigen::MatrixXd solve(const Eigen::Ref<const Eigen::MatrixXd>& b) const;
  // y = A^-1 x for one vector, into caller storage (the Lanczos hot loop).
  void solve(const double* x, double* y) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rub
