#pragma once
// HarmonicSystem: the condensed harmonic-balance residual and its exact
// Jacobians, for M q'' + C(W) q' + K(W) q = sum of element forces at a constant
// rotor speed W (theta = W t).
//
// The elements are sorted once, by the LinearStructure both solvers share
// (libs/structure): linear ones (folded and speed_linear) go into C(W) and K(W);
// loads into the right-hand side; every other element is non-linear and its
// dofs() form the non-linear DOF set N (m DOFs, sorted). The unknowns are the Fourier coefficients of those m DOFs,
// harmonic-major: x[c * m + j] for coefficient column c (a0, a1, b1, ...) of
// non-linear DOF j, so x has m (2H + 1) entries. The residual per harmonic is
//   r_k = S_k(W) (Q_k - qlin_k(W)) - F_k(x, W)          (condensation.hpp)
// with F_k the AFT of the element forces at the N samples t_n = n T / N,
// evaluated with Instant{t_n, W t_n, W, 0}. History-free elements are evaluated
// sample by sample; an element with history is marched over the samples from
// its initial history for two periods, and the second is kept.
//
// dr/dx = blocks of S_k - (Jq + Jv * Nabla), with Jq, Jv the AFT images of the
// element Jacobians dfdq and dfdv and Nabla the time-derivative operator on the
// coefficients; dr/dW holds dS_k/dW, dqlin_k/dW, the velocity part Jv Nabla x / W
// and the explicit speed dependence of the elements (a central difference of the
// force samples at fixed q, v).
//
// The AFT Jacobian is built only on what contact touches: the element Jacobians
// are taken as triplets from elements with the SparseJacobian capability
// (options.sparse_jacobians; the others' dense outputs are scanned for non-zero
// entries), each (row, column) pair of element DOFs with a non-zero sample over
// the period gets a column of samples, and Jq, Jv live on the active DOFs only
// (the rows and columns of those pairs; HbJacobian, jacobian.hpp). Its cost
// follows the pairs in contact, not the square of the element's DOFs. After
// prepare(), evaluate() does not allocate unless the pairs or active DOFs
// outgrow every earlier evaluation.

#include <Eigen/Core>
#include <chrono>
#include <complex>
#include <memory>
#include <string>
#include <vector>

#include "rub/elements/element.hpp"
#include "rub/harmonic/aft.hpp"
#include "rub/harmonic/condensation.hpp"
#include "rub/harmonic/jacobian.hpp"
#include "rub/harmonic/options.hpp"
#include "rub/model/linear_model.hpp"
#include "rub/structure/linear_structure.hpp"

namespace rub {

struct EvaluationStats {
  long residuals = 0;
  long jacobians = 0;
  long linear_updates = 0;
  double aft_s = 0.0;     // element sampling, FFTs, AFT Jacobian
  double linear_s = 0.0;  // factorisations and condensation
};

// The AFT samples per period a HarmonicSystem of these elements uses:
// options.resolved_samples(smooth), smooth when every non-linear element is.
int resolved_samples(const HarmonicOptions& options, const std::vector<const Element*>& elements);

class HarmonicSystem {
 public:
  // model and elements must outlive the system. options.validate() is called.
  HarmonicSystem(const LinearModel& model, std::vector<const Element*> elements,
                 const HarmonicOptions& options);
  ~HarmonicSystem();

  Index unknowns() const { return m_ * (2 * h_ + 1); }
  Index nonlinear_size() const { return m_; }
  const std::vector<Index>& nonlinear_dofs() const { return nl_; }
  int harmonics() const { return h_; }
  int samples() const { return n_; }
  int nu() const { return nu_; }
  const LinearModel& model() const { return model_; }
  const std::vector<const Element*>& elements() const { return all_; }

  // Factorises the linear part at omega (with its W-derivatives when asked).
  // Returns false with message() when a dynamic stiffness is singular.
  bool prepare(double omega, bool derivatives);

  // Arguments:
  //   x         unknowns (size unknowns())
  //   omega     rotor speed W (rad/s); prepare() is called if it differs
  //   r         output residual (size unknowns()), N
  //   jacobian  output dr/dx (unknowns() x unknowns()) or null
  //   dr_domega output dr/dW (size unknowns()) or null
  // Return value: false when an element returns retry/fatal or a value is not
  // finite (message() says which); the outputs are then unspecified.
  // Notes: no allocation when omega was prepared (with derivatives if dr_domega).
  bool evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double omega,
                Eigen::Ref<Eigen::VectorXd> r, Eigen::Ref<Eigen::MatrixXd>* jacobian,
                Eigen::Ref<Eigen::VectorXd>* dr_domega);
  // As above with dr/dx in the structured form (jacobian.hpp); `jacobian` is
  // valid until the next prepare() at another speed. The dense form above is
  // this one followed by HbJacobian::to_dense().
  bool evaluate_structured(const Eigen::Ref<const Eigen::VectorXd>& x, double omega,
                           Eigen::Ref<Eigen::VectorXd> r, HbJacobian* jacobian,
                           Eigen::Ref<Eigen::VectorXd>* dr_domega);

  // |S_k qlin_k| + |F(x)| of the last evaluate(): the force scale of the
  // relative convergence test.
  double residual_scale() const { return scale_; }

  // The AFT images Jq and Jv (unknowns() x unknowns(), without Nabla) of the
  // element Jacobians at (x, omega); for Hill's method.
  bool nonlinear_jacobians(const Eigen::Ref<const Eigen::VectorXd>& x, double omega,
                           Eigen::MatrixXd* jq, Eigen::MatrixXd* jv);

  // The linear solution at omega (all non-linear forces zero): qlin as unknowns.
  Eigen::VectorXd linear_start(double omega);
  // Every DOF's coefficients (n x (2H+1)) recovered from x: Q_k = X_k F_k + z_k.
  Eigen::MatrixXd full_coefficients(const Eigen::Ref<const Eigen::VectorXd>& x, double omega);

  // Force samples (N x m) of the non-linear elements at x from the last
  // evaluate() (for tests and diagnostics).
  const Eigen::MatrixXd& force_samples() const { return fs_; }

  // The linear part (C(W), K(W) assembly; blocks) for stability and recovery.
  LinearPart& linear_part() { return *linear_; }

  const EvaluationStats& stats() const { return stats_; }
  void reset_stats() { stats_ = {}; }
  const std::string& message() const { return message_; }

 private:
  struct Local;  // per non-linear element workspace
  // Samples q, v of the non-linear DOFs from x at base frequency w.
  void sample_state(const Eigen::Ref<const Eigen::VectorXd>& x, double w);
  // Element forces (and Jacobian samples) at the sampled state; into fs (N x m).
  // Element forces (and Jacobian samples into the pair slots) at the sampled state.
  bool sample_forces(double omega, bool jacobians, Eigen::MatrixXd* fs);
  // The active DOFs and Jq, Jv on them from the pair slots.
  void assemble_jacobians();
  void add_sample(Index pair, int sample, double value, bool velocity);
  void grow_slots(Index capacity);
  void reserve_active(Index a);
  static constexpr Index kSlotDoubles = Index{1} << 20;

  const LinearModel& model_;
  std::vector<const Element*> all_;
  LinearStructure structure_;
  std::vector<const Element*> nonlinear_;
  std::vector<Index> nl_;
  Index m_ = 0;
  int h_, n_, nu_;
  std::unique_ptr<Aft> aft_;
  std::unique_ptr<LinearPart> linear_;
  std::vector<std::unique_ptr<Local>> locals_;
  Index pairs_ = 0;                                 // distinct (row, col) pairs of element DOFs
  std::vector<std::pair<Index, Index>> pair_rows_;  // (row dof, col dof) in N, per pair
  // Pair slots of the last Jacobian evaluation: slot_of_[pair] (-1: none), the
  // pairs in slot order, their samples (columns of jqs_, jvs_) and velocity flags.
  std::vector<Index> slot_of_, used_pairs_;
  std::vector<char> slot_velocity_;
  // Active DOFs (positions in N) and scratch positions (-1 outside assembly).
  std::vector<Index> active_, active_pos_;
  bool velocity_ = false;             // some slot has a velocity Jacobian
  std::vector<double> jq_storage_, jv_storage_;  // Jq, Jv on the active unknowns
  HbJacobian jacobian_;               // for the dense evaluate()
  // Workspace (sized at construction).
  Eigen::MatrixXd qs_, vs_, fs_, fp_, fm_, fc_, fcw_, vc_, jqs_, jvs_;
  Eigen::VectorXd dfw_, xa_;
  std::vector<std::complex<double>> spec_;
  Eigen::VectorXcd qk_, sq_, sl_;
  double scale_ = 0.0;
  EvaluationStats stats_;
  std::string message_;
};

}  // namespace rub
