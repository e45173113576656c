#pragma once
// One implicit step of the marcher: the exact residual and two Newton solvers.
//
// With x = q_{n+1}, a(x) = (x - qa)/(beta h^2), v(x) = vt + gamma/(beta h) (x - qa),
// qa = q_n + h v_n + h^2 (1/2 - beta) a_n and vt = v_n + h (1 - gamma) a_n, the
// step solves R(x) = 0 with
//   R(x) = M [(1-am) a + am a_n] + (1-af) L(x, v) + af L_n
//          - (1-af) [p_{n+1} + B g(B^T x)] - af F_n
// where L is the exact linear force of the model and the folded elements at the
// step's speed (plus the reference force of the speed-dependent linear
// elements), g the forces of the non-linear elements (and the speed-dependent
// linear elements' defect from their reference matrices) on the DOFs B, and
// L_n, F_n the committed linear and element forces of the last accepted state.
//
// Condensed Newton: x_lin = x - S^-1 R_lin(x) solves the linear part exactly
// (R_lin: R without the g term); then on z = B^T x only
//   r(z) = z - B^T x_lin - (1-af) W_B g(z) = 0,  W = S^-1 B,
// each iteration a dense solve on the DOFs A of the elements whose Jacobian is
// non-zero now: with G = dg/dz (non-zero on A only) and u = G_AA dz_A,
//   (I - (1-af) W_AA G_AA) dz_A = -r_A,   dz = -r + (1-af) W_B[:, A] u,
// and the full state is recovered once, x = x_lin + (1-af) W g. The condensed
// matrix is dense by nature (W_AA is a block of the inverse of the sparse S), so
// its solve costs ~|A|^3; when the contacts touch more than sparse_above DOFs the
// same Newton correction comes instead from the full sparse tangent,
//   (S - (1-af) B G B^T) X = -S B r,   dz = B^T X
// (X = -B r + (1-af) S^-1 B G B^T X, so B^T X solves the condensed equation), one
// sparse LU of S plus the element triplets, whose cost follows the contacts. r is the exact
// residual; when the speed moved the model stiffness off the factorised one,
// further passes from the new x correct the linear part (a stale S costs passes,
// never accuracy).
// With a propagator (Factorization::propagator: dense, nothing speed dependent)
// S^-1 R_lin(qa) is one product with P = S^-1 [K C E_F] instead of the residual's
// products and the triangular solves; the committed linear force L_n is then not
// needed (uses_propagator(): the marcher skips it and computes it where another path
// needs it).
// Full Newton (the reference): the complete tangent assembled and factorised at
// every iteration.
// Elements with the SparseJacobian capability (ElementSlot::sparse) give G as
// local triplets: the active DOFs, G_AA and the full tangent are built from
// them, so their cost follows the entries in contact, not the element's size.

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "linear_part.hpp"

namespace rub::detail {

struct StepInput {
  SchemeCoefficients c;
  double h = 0.0;
  Step step;
  const Eigen::VectorXd* q = nullptr;  // state n
  const Eigen::VectorXd* v = nullptr;
  const Eigen::VectorXd* a = nullptr;
  const Eigen::VectorXd* l_committed = nullptr;  // L_n
  const Eigen::VectorXd* f_committed = nullptr;  // F_n (loads + element forces)
  const Eigen::VectorXd* p = nullptr;            // loads at t_{n+1}
  const Eigen::VectorXd* g_guess = nullptr;      // B-space forces to start Newton from
  double q_ref = 0.0;           // floor of the convergence weights
  double tolerance = 1e-10;     // Newton: |correction_i| <= tolerance (|x_i| + q_ref)
  int max_iterations = 25;
  int max_passes = 12;          // linear-part passes (speed-dependent model stiffness)
  // Touched DOFs above which the condensed correction solves the full sparse
  // tangent (the dense |A|^3 solve below); MarcherOptions::condensed_sparse_above.
  Index sparse_above = 120;
};

enum class StepOutcome { converged, retry, no_convergence, fatal };

struct StepResult {
  StepOutcome outcome = StepOutcome::converged;
  int iterations = 0;  // Newton iterations (condensed: z-space; full: factorised)
  long factorizations = 0;
  std::string message;
};

class StepSolver {
 public:
  StepSolver(const LinearPart& linear, std::vector<ElementSlot>& slots);

  StepResult solve_condensed(const StepInput& in, const Factorization& s);
  // Whether solve_condensed with s takes the linear part from s's propagator (and
  // so reads neither in.l_committed nor sets linear_force_at_solution's shortcut).
  static bool uses_propagator(const Factorization& s) { return s.propagator.size() > 0; }
  StepResult solve_full(const StepInput& in, Index dense_limit);

  // After a converged solve: the step end x, and the B-space forces g at x.
  const Eigen::VectorXd& x() const { return x_; }
  const Eigen::VectorXd& g() const { return g_; }
  // The step's qa = q_n + h v_n + h^2 (1/2 - beta) a_n, so a_{n+1} = (x - qa) / (beta h^2).
  const Eigen::VectorXd& qa() const { return qa_; }
  // The constant linear force C_c v + K_c q (+ the model's speed-dependent
  // stiffness) at the solution of solve_condensed: one product with the
  // factorisation's force_derivative when it has one, else computed afresh.
  void linear_force_at_solution(const StepInput& in, const Factorization& s, Eigen::VectorXd& out);
  // The exact residual R(x) at the solution (for tests), in force units.
  const Eigen::VectorXd& residual_at_solution(const StepInput& in);

  // Evaluates the non-linear and speed-dependent linear elements at B-space
  // displacement z and velocity vb, filling g and (jacobians) the slots' jac
  // with cv = gamma/(beta h). Public for the marcher's initial acceleration.
  Status evaluate_b(const Step& step, const Eigen::VectorXd& z, const Eigen::VectorXd& vb,
                    bool jacobians, double cv, Eigen::VectorXd& g, std::string* message);

 private:
  void predict(const StepInput& in);
  void velocity(const StepInput& in, const Eigen::VectorXd& x, Eigen::VectorXd& v) const;
  void residual_linear(const StepInput& in, const Eigen::VectorXd& x, Eigen::VectorXd& out);
  double weighted_max(const Eigen::VectorXd& d, const Eigen::VectorXd& x, double q_ref) const;
  // Small dense solve on the active DOFs: dz from r (see above).
  // False when the correction is not finite.
  bool condensed_correction(const StepInput& in, const Factorization& s);
  // The same correction from the full sparse tangent (many active DOFs).
  bool sparse_correction(const StepInput& in, const Factorization& s);
  // slot.jac = dfdq + cv dfdv (+ the reference part); false when not finite.
  bool form_jacobian(ElementSlot& s) const;

  const LinearPart& linear_;
  std::vector<ElementSlot>& slots_;
  Index n_, nb_;
  Eigen::VectorXd qa_, vt_, x_, xl_, r_full_, y_, vel_, acc_, tmp_;
  Eigen::VectorXd stack_;  // the propagator's right-hand side (Factorization::propagator)
  Eigen::VectorXd lc_qa_;  // C_c vt + K_c qa (the first pass's linear force at x = qa)
  bool lc_qa_valid_ = false;
  Eigen::VectorXd z_, zl_, vb_, g_, r_, dz_, xb_;
  std::vector<Index> active_, apos_;
  Eigen::MatrixXd gaa_, taa_;
  Eigen::VectorXd u_, rhs_a_, dza_;
  Eigen::PartialPivLU<Eigen::MatrixXd> small_lu_;
  // The sparse correction: S at the factorisation's (h, generation), the tangent's
  // triplets and LU, and full-size scratch.
  SparseMatrix s_matrix_;
  double s_h_ = -1.0;
  long s_generation_ = -2;
  std::vector<Triplet> tangent_triplets_;
  Eigen::SparseLU<SparseMatrix> tangent_lu_;
  Eigen::VectorXd br_, rhs_full_, x_full_;
  // Full Newton (the reference): tangent triplets and the dense tangent's storage.
  std::vector<Triplet> full_triplets_;
  Eigen::MatrixXd full_dense_;
  Eigen::PartialPivLU<Eigen::MatrixXd> full_lu_;
};

}  // namespace rub::detail
