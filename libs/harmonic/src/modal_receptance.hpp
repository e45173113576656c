#pragma once
// ModalReceptance: the per-harmonic receptance of the linear DOFs by modal
// synthesis, with no factorisation per speed (private to libs/harmonic; the
// `modal` receptance of LinearPart, condensation.hpp; issue 13 item 4).
//
// For a speed-independent linear part (K, C and M constant, symmetric, M positive
// definite, K positive definite) the undamped modes K phi_j = lambda_j M phi_j
// (phi_j^T M phi_j = 1) are computed once (dense, O(n^3)). The damping is split
// into a local part C_l, the damping of the folded elements that touch at most
// kLocalRows rows (dashpots), and the rest C_g (Rayleigh, modal damping). The
// boundary set E = N (non-linear DOFs) + the load rows + the rows of C_l; with
// Omega = k w and c_j = phi_j^T C_g phi_j,
//   R0_EE = sum_j phi_j(E) phi_j(E)^T g_j,  g_j = 1 / (lambda_j - Omega^2 + i Omega c_j),
// is the receptance of K, M, C_g on E, exact when C_g is diagonal in the modes
// (proportional, Rayleigh, Caughey or modal damping: C_g phi_j = c_j M phi_j), and
//   D_EE = R0_EE^{-1} + i Omega C_l,EE,   R_E = D_EE^{-1}
// is the exact receptance on E of the whole structure (C_l lives on E), from
// which R_k = R_E[N, N] and qlin_k = R_E[N, E] P_E. Cost per harmonic and speed:
// O(n |E|^2), no factorisation. When C_g is not diagonal in the modes, the
// off-diagonal modal damping is dropped (the modal-damping approximation) and
// defect() says by how much C_g phi_j departs from c_j M phi_j: the error of
// the receptance is of the order of that defect times the damping's share of
// the dynamic stiffness near a resonance (tests/harmonic/test_receptance.cpp).
// Every mode is kept: there is no truncation, hence no residual flexibility.

#include <Eigen/Core>
#include <complex>
#include <memory>
#include <string>
#include <vector>

#include "rub/harmonic/condensation.hpp"

namespace rub::detail {

class ModalReceptance {
 public:
  // Rows of a folded element's damping up to which it is local (kept out of the modes).
  static constexpr Index kLocalRows = 8;

  // The modes of structure (speed independent) and the split of its damping.
  // Returns null with *why_not when the method does not apply (speed-dependent
  // or unsymmetric matrices, M or K not positive definite).
  static std::unique_ptr<ModalReceptance> build(const LinearStructure& structure,
                                                const std::vector<Index>& nonlinear_dofs,
                                                const std::vector<Index>& load_rows,
                                                std::string* why_not);

  // Exact: the global damping is diagonal in the modes (defect() <= 1e-9).
  bool exact() const { return defect_ <= kExactDefect; }
  // max_j |C_g phi_j - c_j M phi_j| / max_j |C_g phi_j| (0 without global damping).
  double defect() const { return defect_; }
  Index boundary_size() const { return static_cast<Index>(e_.size()); }
  Index size() const { return static_cast<Index>(lambda_.size()); }

  // The block of harmonic k at base frequency w = W / nu from the loads' amplitude
  // p (n) and, when dp is non-null, the W-derivatives from dp = dP/dW. Keeps what
  // response() needs. Returns false when a receptance is singular.
  bool fill(int k, double w, int nu, const Eigen::VectorXcd& p, const Eigen::VectorXcd* dp,
            HarmonicBlock* block);
  // Every DOF's complex amplitudes (n x (H + 1)) from the loads p[k] and the
  // non-linear forces f (m x (H + 1)) at the harmonics last fill()ed.
  void response(const std::vector<Eigen::VectorXcd>& p, const Eigen::MatrixXcd& f,
                Eigen::MatrixXcd* q) const;

 private:
  static constexpr double kExactDefect = 1e-9;
  ModalReceptance() = default;
  Eigen::MatrixXd phi_;       // n x n, M-orthonormal modes
  Eigen::MatrixXd phi_e_;     // |E| x n: their rows at E
  Eigen::VectorXd lambda_, c_;  // eigenvalues, modal damping of C_g
  std::vector<Index> e_;      // boundary rows, sorted
  std::vector<Index> n_pos_;  // position in E of each non-linear DOF
  Eigen::MatrixXd cl_;        // |E| x |E|: the local damping on E
  bool local_ = false;        // C_l != 0
  double defect_ = 0.0;
  // Per harmonic, from the last fill(): g (n) and R_E.
  std::vector<Eigen::VectorXcd> g_;
  std::vector<Eigen::MatrixXcd> re_;
  std::vector<double> omega_k_;  // k w of the last fill
};

}  // namespace rub::detail
