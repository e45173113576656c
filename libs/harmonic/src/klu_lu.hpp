#pragma once
// KluLu: a complex sparse LU by KLU (SuiteSparse) that keeps its symbolic
// analysis (block triangular form, AMD ordering) and its pivot sequence from one
// factorisation to the next (private to libs/harmonic; condensation.cpp).
//
// The dynamic stiffness D_k(W) = K - (k w)^2 M + i k w C of one harmonic keeps its
// sparsity pattern as the speed W moves, so the analysis is done once and each
// new speed only refactorises the numbers along the pivot order of the last
// pivoting factorisation (klu_z_refactor). A refactorisation is replaced by a
// fresh pivoting one when its reciprocal condition estimate falls below 1e-3 of
// that factorisation's (the old pivots have gone bad), and the analysis is redone
// when the pattern changes.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <complex>
#include <string>
#include <vector>

namespace rub::detail {

class KluLu {
 public:
  using Matrix = Eigen::SparseMatrix<std::complex<double>, Eigen::ColMajor, int>;
  KluLu();
  ~KluLu();
  KluLu(const KluLu&) = delete;
  KluLu& operator=(const KluLu&) = delete;

  // Factorises a (square, compressed). Returns false when a is singular (message()).
  bool factorize(const Matrix& a);
  // Overwrites b (n x nrhs) with A^{-1} b, or A^{-T} b (plain transpose) when transpose.
  void solve(Eigen::MatrixXcd* b, bool transpose = false) {
    solve(b->data(), b->rows(), b->cols(), transpose);
  }
  void solve(Eigen::VectorXcd* b, bool transpose = false) {
    solve(b->data(), b->rows(), 1, transpose);
  }
  // The same on column-major storage of `rows` x `cols` values.
  void solve(std::complex<double>* b, Eigen::Index rows, Eigen::Index cols, bool transpose);
  const std::string& message() const { return message_; }
  // Counts since construction: analyses, pivoting factorisations, refactorisations.
  long analyses() const { return analyses_; }
  long factorisations() const { return factorisations_; }
  long refactorisations() const { return refactorisations_; }

 private:
  struct Impl;
  Impl* impl_;
  std::vector<int> outer_, inner_;  // the analysed pattern
  double rcond_factor_ = 0.0;       // rcond of the last pivoting factorisation
  long analyses_ = 0, factorisations_ = 0, refactorisations_ = 0;
  std::string message_;
};

}  // namespace rub::detail
