#pragma once
// Craig-Bampton reduction of a large sparse FE model (M, K) onto a chosen set
// of boundary DOFs b (the master nodes: blade-tip contact nodes) and the m
// lowest fixed-interface modes of the interior i (every other DOF):
//
//   Psi = -K_ii^-1 K_ib            constraint modes (static shapes of unit boundary motion)
//   Phi = lowest m modes of (K_ii, M_ii), Phi^T M_ii Phi = I, Phi^T K_ii Phi = Lambda
//   T   = [[I, 0], [Psi, Phi]],    u = T [u_b; q]
//   K_r = diag(K_bb + K_bi Psi, Lambda),   M_r = T^T M T
//
// The reduced model keeps the boundary DOFs as physical DOFs (their labels stay)
// and adds m generalised coordinates q1..qm. By Rayleigh-Ritz its frequencies
// are never below the full model's, and its static boundary flexibility equals
// the full model's exactly (constraint modes are the exact static response).
// Sparse throughout: one sparse Cholesky of K_ii (CHOLMOD) serves the
// constraint modes and the shift-invert Lanczos of the interface modes.
// A cut of the spectrum inside a (near-)degenerate pair of fixed-interface
// modes is warned about (a cyclic structure would lose its symmetry).

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "rub/model/dof_map.hpp"
#include "rub/model/linear_model.hpp"

namespace rub {

struct CraigBamptonOptions {
  int modes = 0;                  // m, fixed-interface modes kept (0: Guyan reduction)
  double shift = 0.0;             // first shift of the interface eigenproblem, (rad/s)^2
  // A cut with (f_m+1 - f_m) / f_m+1 below this is inside a (near-)degenerate pair: a warning.
  double degenerate_gap = 1e-4;
  int lookahead = 6;              // interface modes computed beyond m to find the nearest clean cuts
  void validate() const;          // throws InputError
};

// Wall and CPU (this process, all threads) seconds of each phase.
struct CraigBamptonTimings {
  double constraint_modes_s = 0.0, constraint_modes_cpu_s = 0.0;  // K_ii factorisation, n_b solves
  double interface_modes_s = 0.0, interface_modes_cpu_s = 0.0;    // the Lanczos iteration
  double projection_s = 0.0, projection_cpu_s = 0.0;              // T^T M T and K_r
};

struct CraigBamptonReduction {
  std::vector<Index> boundary;        // full-model rows of the boundary DOFs, in reduced order
  std::vector<Index> interior;        // the other rows, ascending
  Eigen::MatrixXd constraint_modes;   // Psi, n_i x n_b
  Eigen::MatrixXd interface_modes;    // Phi, n_i x m, M_ii-normalised
  Eigen::VectorXd interface_lambda;   // eigenvalues of the interface modes computed (>= m; the
                                      // ones past m are the lookahead), (rad/s)^2, ascending
  Eigen::MatrixXd mass;               // M_r, (n_b + m) square
  Eigen::MatrixXd stiffness;          // K_r
  std::vector<std::string> warnings;  // the degenerate cut, with the nearest clean cuts
  CraigBamptonTimings timings;
  Index size() const { return mass.rows(); }
  int modes() const { return static_cast<int>(interface_modes.cols()); }
};

// Reduces (M, K) onto the boundary rows `boundary` (each once, in range). Throws
// InputError when the boundary is empty, repeats or leaves no interior, when m
// is too large for the interior, or when K_ii is not positive definite (the
// boundary does not hold the structure: a free-free model needs boundary nodes
// that fix its six rigid-body motions).
CraigBamptonReduction craig_bampton(const SparseMatrix& mass, const SparseMatrix& stiffness,
                                    const std::vector<Index>& boundary,
                                    const CraigBamptonOptions& options);

// T^T A T for another symmetric matrix of the full model (a stiffness at
// another speed, projected onto the same basis so that the reduced speed
// interpolation stays in one set of coordinates).
Eigen::MatrixXd project(const CraigBamptonReduction& reduction, const SparseMatrix& a);

// Full-model vectors u = T [u_b; q] of reduced vectors (columns of `reduced`).
Eigen::MatrixXd expand(const CraigBamptonReduction& reduction, const Eigen::MatrixXd& reduced);

// The reduced DOF map: the boundary DOFs as in `full` (node, component,
// partition), then q1..qm in `mode_partition` (blade number `mode_blade` for
// Partition::blade).
DofMap reduced_dof_map(const DofMap& full, const CraigBamptonReduction& reduction,
                       Partition mode_partition = Partition::other, int mode_blade = -1);

// Largest |F_r - F| / max |F| of the static boundary flexibility: F = (K^-1)_bb
// of the full model against F_r = ((K_r)_bb)^-1 of the reduced one (equal in
// exact arithmetic). nullopt when K is singular (a free-free model: the
// flexibility does not exist) -- never inverted then.
class SparseCholesky;
std::optional<double> static_flexibility_error(const SparseCholesky& full_stiffness_factor,
                                               const CraigBamptonReduction& reduction);

}  // namespace rub
