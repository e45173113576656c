#pragma once
// LinearModel: the reduced linear structure M q'' + K(Omega) q of paper eq (1).
//
// Owns the mass M and stiffness K0 (Eigen sparse, column-major), the DofMap that
// names each row and, optionally, a second stiffness K1 at a second speed for
// the square-law speed interpolation and a modulus factor f_E(W) = E(W)/E0 for
// the temperature effect on Young's modulus (paper, "speed-dependent blade
// models": the interpolated stiffness of the blades is scaled by that factor):
//   K_int(W) = K0 + (W^2 - W0^2) / (W1^2 - W0^2) (K1 - K0)
//   K(W)     = D(W) K_int(W) D(W),  D = diag(d), d_i = sqrt(f_E(W)) on the DOFs of
//              the scaled partitions (default: every blade partition), 1 elsewhere.
// So the entries among the scaled DOFs scale by f_E, those coupling them to the
// rest by sqrt(f_E) (none when, as in the paper, blades are joined to the rotor
// only through contact), and the others not at all; D K D is a congruence, so K
// stays symmetric and keeps its definiteness. f_E interpolates its table
// linearly and is held constant outside it. Damping is not part of the model:
// it is an element. Immutable once built; solvers hold a const LinearModel&.

#include <Eigen/SparseCore>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "rub/model/dof_map.hpp"

namespace rub {

using SparseMatrix = Eigen::SparseMatrix<double>;

struct SpeedStiffness {
  SparseMatrix k1;                     // stiffness at omega1
  double omega0 = 0.0;                 // speed of K0, rad/s
  double omega1 = 0.0;                 // speed of K1, rad/s (!= omega0)
  std::vector<double> modulus_omega;   // table of E(W)/E0: speeds, rad/s, increasing
  std::vector<double> modulus_factor;  // factors (> 0), same length; empty: factor 1
  // The partitions the modulus factor scales: "blade" (every blade partition),
  // "blade<k>", "rotor", "casing", "other", or "all" (the whole model). With a
  // modulus table they must select at least one DOF.
  std::vector<std::string> modulus_partitions{"blade"};
};

class LinearModel {
 public:
  // Validates and throws InputError naming `source` when: sizes differ or are not
  // square, the DOF map size differs, an entry is not finite, M or K is not
  // symmetric (relative 1e-9 of the largest entry), M has a diagonal entry <= 0,
  // the modulus partitions name no partition or select no DOF.
  LinearModel(SparseMatrix mass, SparseMatrix stiffness, DofMap dofs,
              std::optional<SpeedStiffness> speed = std::nullopt,
              std::string source = "model");

  Index size() const { return mass_.rows(); }
  const SparseMatrix& mass() const { return mass_; }
  const SparseMatrix& stiffness() const { return stiffness_; }  // K0
  const DofMap& dofs() const { return dofs_; }
  const std::string& source() const { return source_; }

  bool speed_dependent() const { return speed_.has_value(); }
  const std::optional<SpeedStiffness>& speed_stiffness() const { return speed_; }
  // K(omega) by the square law and the modulus factor on its partitions; K0 when
  // not speed dependent.
  SparseMatrix stiffness_at(double omega) const;
  // out += K(omega) q, without forming K(omega) and without allocating.
  void add_stiffness_product(double omega, const Eigen::Ref<const Eigen::VectorXd>& q,
                             Eigen::Ref<Eigen::VectorXd> out) const;
  // Weight s(omega) = (W^2 - W0^2)/(W1^2 - W0^2) of the square law (0 when not speed dependent).
  double square_law_weight(double omega) const;
  // f_E(omega) (1 without a modulus table).
  double modulus_factor(double omega) const;
  // With a modulus table: whether DOF i is scaled by it (false for every DOF without one).
  bool modulus_scales(Index i) const;
  // Number of DOFs the modulus factor scales (0 without a modulus table).
  Index modulus_dof_count() const { return modulus_dofs_; }
  // True when K0 or K1 couples a scaled DOF to an unscaled one (those entries
  // scale by sqrt(f_E)).
  bool modulus_coupled() const { return modulus_coupled_; }

 private:
  // The entries of a matrix among scaled DOFs (part 2), between a scaled and an
  // unscaled one (part 1) and among unscaled ones (part 0).
  std::array<SparseMatrix, 3> split(const SparseMatrix& a) const;

  SparseMatrix mass_;
  SparseMatrix stiffness_;
  DofMap dofs_;
  std::optional<SpeedStiffness> speed_;
  std::string source_;
  std::vector<char> scaled_;                 // per DOF: scaled by the modulus factor
  Index modulus_dofs_ = 0;
  bool modulus_coupled_ = false;
  std::array<SparseMatrix, 3> k0_parts_, dk_parts_;  // speed dependent only; dk = K1 - K0
};

}  // namespace rub
