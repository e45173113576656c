#pragma once
// Stability of a periodic harmonic-balance solution, two ways.
//
// Hill's method (default, "hill"): with q = q* + e^{lambda t} p(t) and p
// T-periodic, the linearised equations in the Fourier coefficients of every DOF
// form the quadratic eigenproblem
//   (lambda^2 D2 + lambda D1 + D0) psi = 0,
//   D2 = I (x) M,  D1 = I (x) C + 2 (M (x) Nabla) - Jv,  D0 = dR/dx (full HB Jacobian),
// solved densely through its companion form. Of the 2 n (2H+1) eigenvalues,
// 2n are Floquet exponents (the others are copies shifted by i j w); they are
// picked by the smallest-imaginary-part criterion ("imaginary") or by the
// eigenvector whose harmonic content is most centred on the low harmonics
// ("symmetric"). Cheap and always available; trustworthy for smooth
// non-linearities with enough harmonics. It is unreliable near the folds of
// non-smooth (contact) curves, where the truncated Fourier series of the
// tangent stiffness rings and spurious exponents cross the imaginary axis.
//
// For more unknowns than a dense eigenproblem affords (hill_solver = arnoldi, or
// automatic above 200 unknowns), only the eigenvalues that decide stability are
// found: the shift-invert Arnoldi (Spectra) on the companion form, with one sparse
// LU of D0 + sigma D1 + sigma^2 D2 (sigma = 1e-3 w), returns the eigenvalues
// nearest sigma, their number doubled until they fill a disc of radius w/sqrt(2):
// every exponent of the strip |Im| <= w/2 with Re <= w/2 (|mu| up to e^pi) is then
// among them. The exponents are those in the strip (the "imaginary" criterion).
//
// Shooting ("shooting"): the monodromy matrix of one period, column by column
// by finite differences of the state after one period of the time marcher
// (Newmark average acceleration, fixed step T / shooting_steps) started from
// the HB point and from perturbed states; multipliers are its eigenvalues.
// Costs 2n + 1 marches per point; reliable at non-smooth folds given a fine
// enough step, limited by the marcher's accuracy and the HB point's own
// truncation error (reported as the periodicity error).
//
// Stable when every multiplier has |mu| <= 1 + stability_tolerance.

#include <Eigen/Core>
#include <string>

#include "rub/harmonic/options.hpp"
#include "rub/harmonic/solution.hpp"
#include "rub/harmonic/system.hpp"

namespace rub {

struct StabilityResult {
  bool computed = false;
  bool stable = true;
  std::string method;               // "hill" | "shooting"
  Eigen::VectorXcd multipliers;     // Floquet multipliers (2n)
  Eigen::VectorXcd exponents;       // Floquet exponents (1/s)
  double periodicity_error = 0.0;   // shooting: |state(T) - state(0)| / |state(0)|
  std::string message;              // why it was not computed, or notes
};

// x: the condensed unknowns of the point (as solved), omega its speed.
StabilityResult hill_stability(HarmonicSystem& system, const Eigen::VectorXd& x, double omega,
                               const HarmonicOptions& options);

// s: the point with every DOF's coefficients (full_coefficients()).
StabilityResult shooting_stability(const HarmonicSystem& system, const Solution& s,
                                   const HarmonicOptions& options);

}  // namespace rub
