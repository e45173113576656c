#pragma once
// The linear part of the marcher's equations and its factorised effective
// matrices (DESIGN.md, "The time marcher").
//
// The elements' roles and the folded C and K come from the shared
// LinearStructure (libs/structure, rub/structure/linear_structure.hpp):
//  - folded: linear elements whose matrices do not depend on the speed (damping):
//    their C and K join the model's, exactly, once and for all;
//  - refreshed: linear elements whose matrices change with omega and that the
//    solvers take at their reference speed (damping built from K(W)): their C, K at
//    omega_ref join the constant ones, rebuilt when omega_ref moves (held between);
//  - speed_linear: linear elements whose matrices change with omega (gyroscopics):
//    their C, K at a reference speed omega_ref join the factorised matrix, and the
//    difference from the exact force (evaluate() at the step's speed) is handled
//    like a non-linear force on their DOFs, so the residual stays exact;
//  - load: state-independent forces p(t), evaluated once per step;
//  - nonlinear: everything else; Newton iterates on the union of their DOFs (and
//    the speed_linear DOFs), selected by B. A nonlinear element that offers the
//    SparseJacobian capability (found once at setup, unless
//    MarcherOptions::sparse_jacobians is off) gives its Jacobians as local
//    triplets; its slot then keeps no dense m x m matrices.
// S(h) = (1-am)/(beta h^2) M + (1-af) gamma/(beta h) C_ref + (1-af) K_ref is
// factorised once per step size (dense LDLT/LU for small models, sparse
// SimplicialLDLT/SparseLU for large ones; LU when S is unsymmetric, as with
// gyroscopics) and kept in a small least-recently-used cache together with
// W = S^-1 B and its rows W_B = B^T W. The cache is emptied when omega_ref moves.

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <memory>
#include <vector>

#include "rub/elements/element.hpp"
#include "rub/elements/sparse_jacobian.hpp"
#include "rub/model/linear_model.hpp"
#include "rub/structure/linear_structure.hpp"
#include "scheme.hpp"

namespace rub::detail {

using SlotKind = ElementRole;

// One element and everything the marcher keeps for it (scratch sized once).
struct ElementSlot {
  const Element* element = nullptr;
  SlotKind kind = SlotKind::nonlinear;
  Traits traits;
  std::vector<Index> dofs;   // global rows
  std::vector<Index> zmap;   // local index -> position in B (nonlinear, speed_linear)
  std::unique_ptr<History> committed, trial;
  Eigen::VectorXd q, v, f;   // local scratch
  Eigen::VectorXd f_committed;  // local force of the last accepted state
  Eigen::MatrixXd dfdq, dfdv, jac;  // jac = d g / d z (see condensed_newton.hpp); empty
                                    // (0 x 0) when sparse
  double jac_cv = 0.0;              // the dfdv factor of jac at the latest evaluation
  // Non-null: the element's SparseJacobian (nonlinear slots only). Its Jacobians
  // are the local triplets dfdq_t, dfdv_t (capacity max_jacobian_entries(), so
  // evaluations do not allocate); jac = dfdq_t + jac_cv dfdv_t, entries with the
  // same (row, column) summed.
  const SparseJacobian* sparse = nullptr;
  std::vector<Triplet> dfdq_t, dfdv_t;
  std::vector<Index> touched;       // scratch: local indices of non-zero entries
  Eigen::MatrixXd c_ref, k_ref;     // speed_linear: local matrices at omega_ref
  bool active = false;              // Jacobian non-zero at the latest evaluation
  bool active_committed = false;    // ... at the last accepted state
  double peak_force = 0.0;          // non-smooth: largest committed |force|_inf so far
  Index size() const { return static_cast<Index>(dofs.size()); }
};

// For messages, why an evaluation of s (status st, force in s.f) was not used:
// "element 3 (x): fatal", "... returned a non-finite force (NaN or Inf)" or
// "... asked for a shorter step".
std::string slot_trouble(const ElementSlot& s, Status st);

class LinearPart {
 public:
  // Classifies the elements (filling slots[i].kind, zmap, by the shared
  // LinearStructure) and folds the speed-independent linear ones.
  // Models up to dense_limit DOFs keep dense copies of the constant matrices for
  // the products of every step.
  LinearPart(const LinearModel& model, std::vector<ElementSlot>& slots, Index dense_limit);

  Index size() const { return n_; }
  Index nb() const { return static_cast<Index>(b_dofs_.size()); }
  const std::vector<Index>& b_dofs() const { return b_dofs_; }
  const SparseMatrix& mass() const { return model_.mass(); }
  bool model_speed_dependent() const { return model_.speed_dependent(); }
  bool speed_dependent() const { return speed_dependent_; }

  // Linear force of the model, the folded elements at speed omega and the
  // refreshed ones at omega_ref:
  // out = C_c v + K_c q + K_model(omega) q (exact).
  void constant_force(const Eigen::VectorXd& q, const Eigen::VectorXd& v, double omega,
                      Eigen::VectorXd& out) const;
  // Adds the reference force of the speed_linear elements, C_ref,e v + K_ref,e q.
  void add_reference_force(const std::vector<ElementSlot>& slots, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& v, Eigen::VectorXd& out) const;

  // Reference speed of the factorised matrices.
  double omega_ref() const { return omega_ref_; }
  long generation() const { return generation_; }
  // True when omega is far enough from omega_ref to refresh (fraction: relative change).
  bool needs_refresh(double omega, double fraction) const;
  // Rebuilds C_ref, K_ref (and the slots' local reference matrices) at omega.
  void set_reference(double omega, std::vector<ElementSlot>& slots);
  // The effective matrix S for the given coefficients at omega_ref.
  SparseMatrix effective(double cm, double cc, double ck) const;
  // The model stiffness defect K_model(omega) - K_model(omega_ref) (zero when the
  // model is not speed dependent).
  SparseMatrix stiffness_defect(double omega) const;
  bool symmetric() const { return symmetric_; }
  // Dense K_c + cv C_c, for updating the constant linear force along x with
  // v = vt + cv (x - qa) by one product (dense models, speed-independent
  // stiffness only; empty otherwise).
  Eigen::MatrixXd force_derivative(double cv) const;
  // Whether a step's linear part may come from a propagator (Factorization::
  // prepare_propagator): a dense model, nothing speed dependent, no speed-dependent
  // linear element, and the forces (loads, non-linear elements) on at most a quarter
  // of the DOFs, force_dofs() (sorted).
  bool propagator_allowed() const { return propagator_allowed_; }
  const std::vector<Index>& force_dofs() const { return force_dofs_; }
  // Whether C_c = alpha M + beta K_c (proportional damping, to 1e-12 of |C_c|, found
  // by least squares on the dense matrices when the propagator is allowed); then the
  // propagator needs S^-1 K_c only (Factorization::propagator).
  bool proportional() const { return proportional_; }
  double alpha() const { return alpha_; }
  double beta() const { return beta_; }
  // The dense C_c, K_c (dense models only).
  const Eigen::MatrixXd& dense_damping() const { return c_dense_; }
  const Eigen::MatrixXd& dense_stiffness() const { return k_dense_; }

 private:
  const LinearModel& model_;
  Index n_ = 0;
  LinearStructure structure_;
  std::vector<Index> b_dofs_;
  // Rebuilds c_const_, k_const_ (and their dense copies) with the refreshed
  // elements at omega.
  void set_constant(double omega);

  SparseMatrix c_base_, k_base_;    // folded elements (+ the model's K when constant)
  SparseMatrix c_const_, k_const_;  // c_base_, k_base_ + the refreshed elements at omega_ref
  double constant_omega_ = 0.0;     // the speed c_const_, k_const_ were built at
  bool dense_ = false;              // small model: the constant matrices also dense
  Eigen::MatrixXd c_dense_, k_dense_;
  SparseMatrix c_ref_, k_ref_;      // everything at omega_ref, for S
  bool speed_dependent_ = false;
  bool symmetric_ = true;
  bool propagator_allowed_ = false;
  bool proportional_ = false;
  double alpha_ = 0.0, beta_ = 0.0;
  std::vector<Index> force_dofs_;
  double omega_ref_ = 0.0;
  long generation_ = 0;
};

// S(h) factorised, with W = S^-1 B.
class Factorization {
 public:
  Factorization(const SparseMatrix& s, bool dense, bool symmetric, const std::vector<Index>& b);
  bool ok() const { return ok_; }
  // out = S^-1 rhs (out may not alias rhs).
  void solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& out) const;
  const Eigen::MatrixXd& w() const { return w_; }    // n x nb
  const Eigen::MatrixXd& wb() const { return wb_; }  // nb x nb
  // d(C_c v + K_c q)/dx along the step (LinearPart::force_derivative); may be empty.
  Eigen::MatrixXd force_derivative;
  // The linear step's propagator P = S^-1 [K_c C_c E_F], n x (2n + |F|), E_F the
  // columns of the identity at LinearPart::force_dofs(): with the residual of the
  // linear part at the predictor qa (condensed_newton.hpp) written as
  //   R_lin(qa) = K_c q_af + C_c v_af + M u - E_F f_F,   u = am a_n,
  //   q_af = (1-af) qa + af q_n, v_af = (1-af) vt + af v_n,
  //   f_F = (1-af) p_{n+1} + af F_n on F (zero elsewhere),
  // and M = (S - cc C_c - ck K_c) / cm (S = cm M + cc C_c + ck K_c),
  //   S^-1 R_lin(qa) = u / cm + P [q_af - (ck/cm) u; v_af - (cc/cm) u; -f_F]:
  // one product per step. Empty unless prepare_propagator() ran (dense kinds only).
  // With proportional damping (LinearPart::proportional: C_c = alpha M + beta K_c) the
  // residual is K_c (q_af + beta v_af) + M w - E_F f_F, w = alpha v_af + u, and
  // S = m' M + k' K_c (m' = cm + cc alpha, k' = ck + cc beta), so P = S^-1 [K_c E_F]
  // (n x (n + |F|)) and S^-1 R_lin(qa) = w / m' + P [q_af + beta v_af - (k'/m') w; -f_F].
  Eigen::MatrixXd propagator;
  double cm = 0.0, cc = 0.0, ck = 0.0;  // S = cm M + cc C_c + ck K_c (FactorCache::get)
  bool proportional = false;            // P = S^-1 [K_c E_F] (the proportional form)
  double alpha = 0.0, beta = 0.0;       // ... with C_c = alpha M + beta K_c
  void prepare_propagator(const LinearPart& linear);

  double h = 0.0;
  long generation = -1;
  long last_used = 0;

 private:
  enum class Kind { dense_ldlt, dense_lu, sparse_ldlt, sparse_lu } kind_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::SimplicialLDLT<SparseMatrix> sldlt_;
  Eigen::SparseLU<SparseMatrix> slu_;
  Eigen::MatrixXd w_, wb_;
  bool ok_ = true;
};

class FactorCache {
 public:
  explicit FactorCache(int capacity) : capacity_(capacity) {}
  // The factorisation of S(h) at the linear part's current reference; builds
  // it (counting one factorisation) when it is not cached. Null when S is singular.
  // keep = false (a step off the ladder, landing on a discontinuity): built in a
  // slot of its own, so that it never evicts the ladder's factorisations.
  // propagator: also prepare the factorisation's propagator where the linear part allows.
  const Factorization* get(double h, const SchemeCoefficients& c, const LinearPart& linear,
                           Index dense_limit, long* factorizations, bool keep = true,
                           bool propagator = false);
  void clear() {
    entries_.clear();
    one_off_.reset();
  }

 private:
  int capacity_;
  long clock_ = 0;
  std::vector<std::unique_ptr<Factorization>> entries_;
  std::unique_ptr<Factorization> one_off_;
};

}  // namespace rub::detail
