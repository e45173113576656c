#pragma once
// Options in, Summary out for the harmonic-balance solver (DESIGN.md,
// "Harmonic balance"; STYLE.md 6).
//
// HarmonicOptions holds every setting of the [harmonic] table with in-class
// defaults; validate() throws an InputError naming the [harmonic] key. Choices
// are enums here; their names in case files are the case loader's business
// (libs/cases). A
// single point is solved when from_omega == to_omega, a continuation over the
// rotor speed otherwise. HarmonicSummary is what a run returns (and what
// summary.json writes out).

#include <string>
#include <vector>

namespace rub {

// The corrector (corrector.hpp): the structured dogleg Newton, or Ceres.
enum class CorrectorMethod { newton, ceres };
// The Ceres corrector's linear solver (a Ceres LinearSolverType).
enum class CorrectorSolver { automatic, dense_qr, dense_normal_cholesky, sparse_normal_cholesky };
// How the stability of each point is computed (stability.hpp).
enum class StabilityMethod { hill, shooting, both, none };
// Which 2n of Hill's eigenvalues are the Floquet exponents (stability.hpp).
enum class HillSorting { imaginary, symmetric };
// Hill's eigenproblem: dense (every eigenvalue), or the eigenvalues nearest the
// imaginary axis by shift-invert Arnoldi (sparse); automatic: dense up to
// n (2H+1) = 200 unknowns, Arnoldi above (stability.hpp).
enum class HillSolver { automatic, dense, arnoldi };
// How the linear part's receptance is computed at each speed (condensation.hpp):
// modal synthesis (the modes once, no factorisation per speed), a factorisation
// per harmonic and speed (dense LU up to 200 DOFs, KLU with its analysis and pivot
// order kept above), Eigen's SparseLU analysed and factorised afresh at every speed
// (the method before issue 13 item 4, kept as the benchmarks' reference), or
// automatic: modal where it is exact and cheap (speed-independent, symmetric,
// proportional or local damping, 200 < n <= 600 DOFs, |E| <= 64 boundary rows),
// factorised otherwise.
enum class ReceptanceMethod { automatic, modal, factorised, sparse_lu };

struct HarmonicOptions {
  // Discretisation.
  int harmonics = 7;  // H: harmonics of the base frequency w = omega / nu kept per DOF
  int samples = 0;    // N time samples per period for AFT; 0: the smallest power of two
                      // > 4H (exact for cubic non-linearities), or >= 16H when a
                      // non-linear element is not smooth (contact); otherwise N > 2H
  int nu = 1;         // omega / w: 1 for engine orders, > 1 for sub-harmonic solutions
  bool sparse_jacobians = true;  // take SparseJacobian elements' Jacobians as triplets
  ReceptanceMethod receptance = ReceptanceMethod::automatic;  // the linear part (above)

  // Corrector (Ceres trust region on the HB residual).
  double tolerance = 1e-9;           // converged when |r| <= tolerance * (|S q_lin| + |f_nl|)
  double absolute_tolerance = 0.0;   // ... or |r| <= absolute_tolerance (N)
  int max_iterations = 60;           // corrector iterations per point
  CorrectorMethod corrector = CorrectorMethod::newton;
  // sparse_normal_cholesky only if Ceres has a sparse library, else automatic.
  CorrectorSolver linear_solver = CorrectorSolver::automatic;

  // Continuation over the rotor speed (rad/s). Equal values: one point.
  double from_omega = 0.0;
  double to_omega = 0.0;
  double step = 0.0;        // initial arclength step (rad/s); 0: |to - from| / 100
  double min_step = 0.0;    // 0: step / 1000
  double max_step = 0.0;    // 0: |to - from| / 10
  int max_points = 1000;
  int target_iterations = 5;        // the step grows when the corrector needs fewer
  double max_tangent_angle = 0.6;   // rad; a larger turn between two tangents halves the step
  double amplitude_scale = 0.0;     // m, weight of the coefficients in the arclength;
                                    // 0: the largest coefficient of the linear response
                                    // at nine speeds over [from_omega, to_omega]

  // Stability of every point.
  StabilityMethod stability = StabilityMethod::hill;
  HillSorting hill_sorting = HillSorting::imaginary;  // symmetric: eigenvector centroid
  HillSolver hill_solver = HillSolver::automatic;
  int hill_max_size = 1200;             // dense Hill is skipped above n (2H + 1) unknowns
  int hill_eigenvalues = 16;            // Arnoldi: eigenvalues asked for first (doubled as needed)
  int shooting_steps = 0;               // fixed steps per period for shooting; 0: 16 N
  double stability_tolerance = 1e-6;    // stable when every |multiplier| <= 1 + this

  // Throws InputError "[harmonic] key = value: constraint".
  void validate() const;
  // N actually used (resolves samples = 0) for smooth or non-smooth elements.
  int resolved_samples(bool smooth = true) const;
  bool is_continuation() const { return from_omega != to_omega; }
};

struct HarmonicSummary {
  // "ok" | "not converged" (the first or only point) | "continuation lost" |
  // "element failure" | "singular linear part"
  std::string status = "ok";
  std::string message;
  long points = 0;
  int samples = 0;  // N used
  long turning_points = 0;
  std::vector<double> turning_point_omegas;  // rad/s, interpolated where d omega / ds = 0
  std::vector<long> turning_point_indices;   // index of the first point after each fold
  long corners = 0;  // of the turning points, those passed as corners (non-smooth)
  long corrector_iterations = 0;
  long residual_evaluations = 0;
  long jacobian_evaluations = 0;
  double wall_time_s = 0.0;
  double aft_time_s = 0.0;     // element sampling, FFTs and AFT Jacobian assembly
  double linear_time_s = 0.0;  // dynamic-stiffness factorisations and condensation
  double stability_time_s = 0.0;
  std::string receptance;      // the receptance method used (LinearPart::method_name())
  double linear_setup_s = 0.0;  // of linear_time_s: the one-time set-up (modes, analysis)
  bool reached_end = false;    // continuation: to_omega reached
  bool ok() const { return status == "ok"; }
  std::string brief() const;
};

}  // namespace rub
