#pragma once
// Lowest modes of a large sparse symmetric generalised eigenproblem
// K phi = lambda M phi (K symmetric positive semi-definite, M symmetric positive
// definite): Spectra's shift-invert Lanczos with the operator (K - sigma M)^-1
// applied through a sparse Cholesky factorisation (sparse_cholesky.hpp).
//
// The shift sigma is kept below the lowest eigenvalue, where K - sigma M is
// positive definite: a free-free model (rigid-body modes, singular K) needs a
// negative shift, which is found automatically when the given one does not
// factorise. It serves the Craig-Bampton reduction (fixed-interface modes,
// full-model frequencies) and the sparse path of modal_analysis.

#include <Eigen/Dense>

#include "rub/model/linear_model.hpp"

namespace rub {

struct SparseEigenOptions {
  int count = 1;              // number of lowest eigenpairs wanted, >= 1, < n - 1
  double shift = 0.0;         // sigma, (rad/s)^2; first tried, lowered while K - sigma M fails
  // Lowered shifts when `shift` does not factorise: sigma = shift - fallback (rad/s)^2 times
  // 1, 100, 1e4, ... (default: -(2 pi 50 Hz)^2 at the first retry, as for a free-free model).
  double fallback = 4.0 * 3.14159265358979323846 * 3.14159265358979323846 * 2500.0;
  double tolerance = 1e-11;   // Spectra's relative tolerance on the shifted eigenvalues
  int max_iterations = 1000;  // restarts of the Lanczos iteration
  int subspace = 0;           // Lanczos vectors (0: max(2 count + 1, count + 20), capped at n)
  void validate() const;      // throws InputError
};

struct SparseEigenResult {
  Eigen::VectorXd lambda;   // eigenvalues (Rayleigh quotients), ascending
  Eigen::MatrixXd vectors;  // columns: M-normalised eigenvectors (phi^T M phi = 1)
  double shift = 0.0;       // the shift the Lanczos iteration ran at
  int factorisations = 0;   // Cholesky factorisations tried (1 when `shift` worked)
};

// Throws InputError for mismatched sizes or options, std::runtime_error when no
// shift factorises or the iteration does not converge (with the counts in the message).
SparseEigenResult lowest_eigenpairs(const SparseMatrix& stiffness, const SparseMatrix& mass,
                                    const SparseEigenOptions& options);

class SparseCholesky;
// The same with a factorisation of K - shift M the caller already holds (it must
// be ok()): options.shift and options.fallback are not used.
SparseEigenResult lowest_eigenpairs(const SparseMatrix& stiffness, const SparseMatrix& mass,
                                    const SparseCholesky& factor, double shift,
                                    const SparseEigenOptions& options);

}  // namespace rub
