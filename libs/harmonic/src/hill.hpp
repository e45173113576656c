#pragma once
// Hill's quadratic eigenproblem of an HB point, sparse (stability.hpp):
//   (lambda^2 D2 + lambda D1 + D0) psi = 0 on the n (2H+1) coefficients of every
//   DOF (layout: harmonic column c, then DOF: row c n + i),
//   D2 = I (x) M,  D1 = I (x) C + 2 (M (x) Nabla) - Jv,  D0 = dR/dx.
// The linear blocks keep K, C and M's sparsity; the non-linear DOFs add dense
// m (2H+1) blocks. hill_arnoldi() finds the eigenvalues nearest a real shift by
// shift-invert Arnoldi (Spectra) on the companion form, one sparse LU of
// D0 + sigma D1 + sigma^2 D2 of order n (2H+1) per point.

#include <Eigen/SparseCore>
#include <string>

#include "rub/harmonic/options.hpp"
#include "rub/harmonic/system.hpp"

namespace rub::detail {

struct HillMatrices {
  Eigen::SparseMatrix<double> d0, d1, d2;
  double w = 0.0;  // base frequency omega / nu (rad/s)
};

// False with *message when the non-linear Jacobians cannot be evaluated.
bool hill_matrices(HarmonicSystem& system, const Eigen::VectorXd& x, double omega,
                   HillMatrices* out, std::string* message);

struct ArnoldiResult {
  bool ok = false;
  Eigen::VectorXcd eigenvalues;  // the converged ones nearest the shift
  double radius = 0.0;           // |lambda - sigma| of the farthest one returned
  double shift = 0.0;
  int operations = 0;  // shift-invert products
  std::string message;
};

// The nev eigenvalues of the quadratic problem nearest the real shift sigma.
ArnoldiResult hill_arnoldi(const HillMatrices& h, int nev, double sigma);

}  // namespace rub::detail
