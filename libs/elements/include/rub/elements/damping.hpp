#pragma once
// Linear damping as forces (DESIGN.md element 1; the paper's eq (1) keeps
// damping out of the model and in the interaction forces f):
//   Rayleigh  C = alpha M + beta K0            (K0: the model's stiffness at omega0)
//   modal     C = M Phi diag(2 zeta_i w_i) Phi^T M, Phi mass-normalised (Phi^T M Phi = I),
//             w_i the natural frequencies of (K0, M); one ratio for every mode, or a
//             list for the lowest modes in order (modes beyond the list are undamped).
// Both are a LinearDamping element: f = -C v on the rows C touches, declared
// linear so solvers take C through linear_matrices() and fold it into their
// matrices; evaluate() computes -C v for tests and for generic callers.
// Which stiffness (issue 16 item 2; [damping] stiffness = "rest" | "current"):
//   rest (default): K0, the model's stiffness at its first speed omega0, at every
//     speed: a LinearDamping, declared speed independent;
//   current: K(W), the model's stiffness at the solver's speed (square law and
//     modulus factor, linear_model.hpp): C(W) = alpha M + beta K(W), or the modes of
//     (K(W), M) each with its ratio, so a ratio holds at every speed. A
//     SpeedDamping, declared SpeedDependence::refreshed: harmonic balance builds
//     C(W) at each point, the marcher at each refresh of its factorised matrices
//     (when W moves by [timedomain] omega_refresh, 5 % by default), holding it in
//     between. On a model without a second stiffness both are the same (LinearDamping).
// Modal damping is dense: models up to kModalDenseLimit DOFs.
// The [damping] table of a case file (rayleigh = { alpha, beta } and/or
// modal = ratio | [ratios], stiffness) is declared by damping_declaration() and
// read by make_damping().

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rub/elements/element.hpp"
#include "rub/elements/params.hpp"
#include "rub/model/linear_model.hpp"

namespace rub {

inline constexpr Index kModalDenseLimit = 3000;

struct RayleighParams {
  double alpha = 0.0;  // 1/s, >= 0
  double beta = 0.0;   // s, >= 0
  std::string where{};
  bool current = false;  // true: beta K(W) at the current speed; false: beta K0
};

struct ModalDampingParams {
  std::vector<double> ratios{};  // one entry: every mode; several: the lowest modes in order
  std::string where{};
  bool current = false;  // true: the modes of (K(W), M); false: those of (K0, M)
};

// The damping matrices from a stiffness k (K0 or K(W)) and the mass m.
SparseMatrix rayleigh_matrix(const RayleighParams& p, const SparseMatrix& m, const SparseMatrix& k);
// Throws InputError naming p.where when the eigenproblem fails.
SparseMatrix modal_matrix(const ModalDampingParams& p, const SparseMatrix& m, const SparseMatrix& k);

// A constant damping matrix C (global, symmetric) as an element: f = -C v.
class LinearDamping final : public Element {
 public:
  // `c` is a global n x n matrix; the element's dofs() are the rows with entries.
  LinearDamping(const SparseMatrix& c, std::string description);

  std::span<const Index> dofs() const override { return dofs_; }
  Traits traits() const override;
  Status evaluate(const Step& step, ConstVec q, ConstVec v, const History* committed, Vec force,
                  Mat* dfdq, Mat* dfdv, History* trial) const override;
  bool linear_matrices(double omega, std::vector<Triplet>* damping,
                       std::vector<Triplet>* stiffness) const override;
  std::string describe() const override { return description_; }

  // The global damping matrix.
  const SparseMatrix& matrix() const { return global_; }

 private:
  SparseMatrix global_;  // n x n
  SparseMatrix local_;   // dofs() x dofs()
  std::vector<Index> dofs_;
  std::string description_;
};

// Damping rebuilt from the model's K(W) at every speed asked for (stiffness =
// "current" on a speed-dependent model): f = -C(W) v on every row of the model.
// linear_matrices(W) builds C(W) (modal: one dense eigenproblem, so solvers ask
// only at their reference speeds); evaluate() builds C(step.to.omega) and allocates:
// it is for tests and generic callers, the solvers never call it.
class SpeedDamping final : public Element {
 public:
  // One of the two parameter sets; model must outlive the element.
  SpeedDamping(const LinearModel& model, std::optional<RayleighParams> rayleigh,
               std::optional<ModalDampingParams> modal, std::string description);

  std::span<const Index> dofs() const override { return dofs_; }
  Traits traits() const override;
  Status evaluate(const Step& step, ConstVec q, ConstVec v, const History* committed, Vec force,
                  Mat* dfdq, Mat* dfdv, History* trial) const override;
  bool linear_matrices(double omega, std::vector<Triplet>* damping,
                       std::vector<Triplet>* stiffness) const override;
  std::string describe() const override { return description_; }

  // C(omega), n x n.
  SparseMatrix matrix_at(double omega) const;

 private:
  const LinearModel& model_;
  std::optional<RayleighParams> rayleigh_;
  std::optional<ModalDampingParams> modal_;
  std::vector<Index> dofs_;  // 0 .. n-1
  std::string description_;
};

// Throw InputError naming the key on negative or non-finite coefficients. A
// LinearDamping, or a SpeedDamping when p.current and the model is speed dependent.
std::unique_ptr<Element> make_rayleigh_damping(const RayleighParams& p, const LinearModel& model);
std::unique_ptr<Element> make_modal_damping(const ModalDampingParams& p, const LinearModel& model);

struct TableDeclaration;
// The keys of the [damping] table.
const TableDeclaration& damping_declaration();
// The [damping] table: rayleigh = { alpha, beta } and/or modal = ratio | [ratios],
// stiffness = "rest" | "current"; errors name the key.
std::vector<std::unique_ptr<Element>> make_damping(const Params& damping, const LinearModel& model);

}  // namespace rub
