#pragma once
// HbJacobian: the Jacobian of the condensed harmonic-balance residual in the
// structured form that makes Newton steps cheap on contact problems, and its
// solves with and without a border (the arclength row, the tangent).
//
// With the residual r_k = S_k (Q_k - qlin_k) - F_k (system.hpp),
//   dr/dx = S - P Jn P^T,
// S block diagonal per harmonic (the condensed dynamic stiffness S_k = R_k^{-1}
// of the linear part, condensation.hpp, m x m complex, in the real layout
// [[Re S, Im S], [-Im S, Re S]] on (a_k, b_k)), P the selection of the active
// unknowns -- every coefficient of the non-linear DOFs A whose element
// Jacobians are non-zero at some sample of the period, a = |A| <= m -- and Jn =
// Jq + Jv Nabla the AFT image of the element Jacobians on them (a (2H+1) square,
// dense, unknown layout c * a + p for coefficient column c and position p in A).
// A contact that touches few DOFs over the period (a casing ramp under a few
// ring nodes) gives a << m.
//
// Solves eliminate S exactly through the receptance R = S^{-1} (Woodbury):
//   J^{-1} b = y + R P u,  y = R b,  (I - Jn R_AA) u = Jn y_A,
// and a border [[J, d], [c^T, e]] (x; w) = (b; beta) is one more row and column
// of the same small system:
//   [[I - Jn R_AA, Jn (R d)_A], [(R^T c)_A^T, e - c.R d]] (u; w)
//       = (Jn y_A; beta - c.y),   x = y - w R d + R P u.
// Only S is eliminated, never J, so the bordered solve stays regular at turning
// points where J is singular. Cost: one dense LU of order a (2H+1) (+1) and
// products with the m x m blocks; the dense Jacobian is never formed.
//
// An HbJacobian refers to the LinearPart's blocks at the speed it was built at:
// it is valid until the linear part is updated at another speed.

#include <Eigen/Core>
#include <Eigen/LU>
#include <vector>

#include "rub/harmonic/condensation.hpp"

namespace rub {

class HbJacobian {
 public:
  HbJacobian() = default;

  Index unknowns() const { return m_ * c_; }
  Index nonlinear_size() const { return m_; }
  int harmonics() const { return (c_ - 1) / 2; }
  // Positions in N of the active DOFs (sorted) and the active unknowns a (2H+1).
  const std::vector<Index>& active() const { return active_; }
  Index active_unknowns() const { return static_cast<Index>(active_.size()) * c_; }
  // Jn on the active unknowns (active_unknowns() square).
  Eigen::Map<const Eigen::MatrixXd> jn() const;

  // Room for a active DOFs out of m at H harmonics without allocating in reset().
  void reserve(Index a, Index m, int harmonics);
  // Sets the linear part (whose blocks must be current), H and the active DOFs,
  // and returns Jn (zeroed, active_unknowns() square) for the caller to fill.
  // Allocates only when the active set grows beyond every earlier one.
  Eigen::Map<Eigen::MatrixXd> reset(const LinearPart& linear, int harmonics,
                                    const std::vector<Index>& active);

  // y = J x, y = J^T x (size unknowns()).
  void apply(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> y) const;
  void apply_transpose(const Eigen::Ref<const Eigen::VectorXd>& x,
                       Eigen::Ref<Eigen::VectorXd> y) const;
  // The dense J (unknowns() square).
  void to_dense(Eigen::Ref<Eigen::MatrixXd> j) const;

  // Factorises J, or the bordered [[J, d], [c^T, e]] when d and c are given
  // (both size unknowns()). Returns false when the small system is singular.
  bool factorize(const Eigen::VectorXd* d = nullptr, const Eigen::VectorXd* c = nullptr,
                 double e = 0.0);
  // Solves with the last factorisation: J x = b, or the bordered system with the
  // extra right-hand side beta and unknown *w (w may be null without a border).
  void solve(const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Ref<Eigen::VectorXd> x,
             double beta = 0.0, double* w = nullptr) const;

 private:
  // y = R x or y = R^T x, block by block (R_k = linear.block(k).r).
  void apply_receptance(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> y,
                        bool transpose) const;
  // y = J x or J^T x.
  void apply_product(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> y,
                     bool transpose) const;
  // y_A: the active unknowns of a full vector.
  void gather(const Eigen::Ref<const Eigen::VectorXd>& full, Eigen::Ref<Eigen::VectorXd> a) const;

  const LinearPart* linear_ = nullptr;
  Index m_ = 0, c_ = 1;
  std::vector<Index> active_;
  std::vector<double> jn_storage_;
  // Factorisation.
  bool bordered_ = false;
  Eigen::MatrixXd g_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::VectorXd rd_, c_vec_;
};

}  // namespace rub
