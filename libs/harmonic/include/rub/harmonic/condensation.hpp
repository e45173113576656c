#pragma once
// LinearPart: the exact linear part of harmonic balance at one rotor speed,
// condensed onto the non-linear DOFs (DESIGN.md, "Condensation").
//
// For M q'' + C(W) q' + K(W) q = f_nl + p(t) and harmonic k of w = W / nu, the
// complex amplitude Q_k (q = Re(Q_k e^{i k w t}), Q_k = a_k - i b_k) obeys
//   D_k Q_k = F_k + P_k,   D_k = K - (k w)^2 M + i k w C   (dynamic stiffness).
// With B the selection of the m non-linear DOFs N, X_k = D_k^{-1} B (n x m),
// z_k = D_k^{-1} P_k and the receptance R_k = B^T X_k, the non-linear DOFs obey
//   S_k (Q_k^N - qlin_k) = F_k^N,   S_k = R_k^{-1},  qlin_k = B^T z_k,
// and the full response is Q_k = X_k F_k^N + z_k. C and K hold the model's
// K(W) plus the linear elements' matrices; P_k is the AFT of the loads.
// The derivatives with respect to W (for continuation) are exact given dK/dW,
// dC/dW and dP/dW, which are taken by central differences of the assembled
// matrices (LinearStructure, libs/structure: the assembly both solvers share)
// and of the load samples (no factorisation):
//   dR_k = -Y_k^T D'_k X_k (Y_k = D_k^{-T} B),  dS_k = -S_k dR_k S_k,
//   dqlin_k = Y_k^T (P'_k - D'_k z_k).
//
// How R_k is computed (HarmonicOptions::receptance, issue 13 item 4):
//  - modal: by modal synthesis from the undamped modes, computed once (dense,
//    O(n^3) at the first update), with the local dampers kept exact on the
//    boundary rows; no factorisation per speed (modal_receptance.hpp). Exact for
//    proportional (Rayleigh, Caughey, modal) damping plus local dampers; for other
//    damping it drops the off-diagonal modal damping (damping_defect() says how
//    far C is from diagonal in the modes). Needs K, C, M speed independent and
//    symmetric, M and K positive definite. X_k and z_k are not formed; the full
//    response comes from full_response().
//  - factorised: D_k factorised per harmonic and speed: dense LU up to 200 DOFs,
//    else KLU with the analysis and pivot order kept from speed to speed
//    (klu_lu.hpp); D'_k from central differences only when the structure is
//    speed dependent; Y_k = X_k when D_k is symmetric.
//  - sparse_lu: Eigen's SparseLU analysed and factorised afresh per harmonic and
//    speed (the method before issue 13 item 4; the benchmarks' reference).
//  - automatic: modal where exact, for 200 < n <= 600 DOFs and |E| <= 64
//    boundary rows (below, the dense LU is as cheap; above, the O(n^3) set-up,
//    ~1 s CPU at 1,000 DOFs, costs more than KLU on a curve of tens of points);
//    factorised otherwise.
// A speed at which the modal sum is singular (a harmonic exactly on an undamped
// mode, with the damping local) is factorised instead.

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SparseCore>
#include <complex>
#include <memory>
#include <string>
#include <vector>

#include "rub/elements/element.hpp"
#include "rub/harmonic/aft.hpp"
#include "rub/harmonic/options.hpp"
#include "rub/model/linear_model.hpp"
#include "rub/structure/linear_structure.hpp"

namespace rub {

struct HarmonicBlock {
  Eigen::MatrixXcd r;           // m x m receptance R_k = B^T D_k^{-1} B
  Eigen::MatrixXcd s, ds;       // m x m condensed dynamic stiffness S_k = R_k^{-1} and d/dW
  Eigen::VectorXcd qlin, dqlin;  // m: linear response to the loads at N, and d/dW
  Eigen::MatrixXcd x;           // n x m: D^{-1} B (factorised methods only; else empty)
  Eigen::VectorXcd z;           // n: D^{-1} P (factorised methods only; else empty)
};

namespace detail {
class KluLu;
class ModalReceptance;
}  // namespace detail

class LinearPart {
 public:
  // structure must outlive the object: its folded and speed_linear elements give
  // C(W), K(W), its loads P; `nonlinear_dofs` are the sorted global rows of the
  // non-linear elements.
  // `method` chooses the receptance (above); modal on a structure it cannot
  // handle (speed dependent, unsymmetric, M or K not positive definite) throws
  // InputError at the first update naming [harmonic] receptance, and the same
  // InputError at every later update (the object stays valid).
  LinearPart(const LinearStructure& structure, std::vector<Index> nonlinear_dofs, int harmonics,
             int samples, int nu, ReceptanceMethod method = ReceptanceMethod::automatic);
  ~LinearPart();

  // Computes every block at speed omega (and the W-derivatives when asked).
  // Nothing is recomputed when omega (and the derivative request) are unchanged.
  // Returns false with message() when a dynamic stiffness is singular or a load
  // fails. Allocates (sparse factorisations): call it outside hot loops.
  bool update(double omega, bool derivatives);

  double omega() const { return omega_; }
  bool has_derivatives() const { return derivatives_; }
  const HarmonicBlock& block(int k) const { return blocks_[static_cast<size_t>(k)]; }
  const std::string& message() const { return message_; }
  const std::vector<Index>& nonlinear_dofs() const { return nl_; }

  // Every DOF's complex amplitudes Q_k = X_k F_k + z_k (n x (H + 1)) at the last
  // speed, from the non-linear forces' amplitudes F_k (m x (H + 1)).
  void full_response(const Eigen::MatrixXcd& f, Eigen::MatrixXcd* q) const;

  // The method in use (modal or factorised once automatic is resolved at the
  // first update), its name ("modal", "modal (modal-damping approximation)",
  // "factorised (dense LU)", "factorised (KLU)", "sparse_lu"), the modal damping
  // defect (modal_receptance.hpp; 0 otherwise) and the one-time set-up's seconds.
  ReceptanceMethod method() const { return method_; }
  std::string method_name() const;
  double damping_defect() const;
  double setup_seconds() const { return setup_s_; }

  // The loads' complex amplitudes P_k (n) at the last speed.
  const Eigen::VectorXcd& load(int k) const { return loads_k_[static_cast<size_t>(k)]; }

  // Assembled real matrices at a speed: K(W) + linear stiffness, C(W).
  SparseMatrix stiffness(double omega) const { return structure_.stiffness(omega); }
  SparseMatrix damping(double omega) const { return structure_.damping(omega); }
  const LinearModel& model() const { return model_; }
  const LinearStructure& structure() const { return structure_; }

  // Complex amplitudes P_k (k = 0..H, each of size n) of the loads at speed
  // omega by AFT of their samples. Returns false (message()) when a load fails.
  bool load_amplitudes(double omega, std::vector<Eigen::VectorXcd>* out);

 private:

  const LinearStructure& structure_;
  const LinearModel& model_;
  std::vector<const Element*> loads_;
  std::vector<Index> nl_;
  std::vector<Index> load_rows_;  // union of the loads' dofs, sorted
  int h_, n_, nu_;
  Aft aft_;
  double omega_ = -1.0;
  bool derivatives_ = false;
  bool valid_ = false;
  std::vector<HarmonicBlock> blocks_;
  std::vector<Eigen::VectorXcd> loads_k_;
  std::string message_;
  ReceptanceMethod method_;
  bool resolved_ = false;
  std::string refusal_;  // the InputError of a refused method, thrown again by every update
  bool factorised_blocks_ = true;  // the blocks of the last update came from a factorisation
  double setup_s_ = 0.0;
  std::unique_ptr<detail::ModalReceptance> modal_;
  std::vector<std::unique_ptr<detail::KluLu>> klu_;  // per harmonic
  // KLU: K, C and M on their union pattern (kept while the structure is speed
  // independent), D_k and D'_k on it, B, and whether D_k is symmetric.
  Eigen::SparseMatrix<std::complex<double>> ku_, cu_, mu_, d_, dd_;
  Eigen::MatrixXcd b_, y_, ddx_;
  Eigen::VectorXcd ddz_;
  std::vector<Eigen::VectorXcd> pp_, pm_, dp_;
  std::vector<double> kr_, cr_, mr_;
  bool klu_ready_ = false, symmetric_ = false;
  // The block of harmonic 0 is speed independent on a speed-independent structure:
  // computed at the first update and kept (but for the loads' response).
  bool static_block_ready_ = false;
  // Dense LU (n <= 200): K, C, M dense (kept while speed independent), the LU per
  // harmonic (harmonic 0's kept), Y = D^{-T} B of the harmonic at hand (y0_) and
  // of harmonic 0 (y_fixed_).
  Eigen::MatrixXcd kd_, cd_, md_, y0_, y_fixed_;
  std::vector<Eigen::PartialPivLU<Eigen::MatrixXcd>> dlu_;
  bool dense_ready_ = false;
  // Chooses the method (automatic) and builds the modes on the first update.
  void resolve();
  bool update_modal(double omega, bool derivatives);
  bool update_factorised(double omega, bool derivatives);
  bool update_klu(double omega, bool derivatives);
  bool update_dense(double omega, bool derivatives);
};

}  // namespace rub
