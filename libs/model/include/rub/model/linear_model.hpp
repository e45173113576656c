#pragma once
// LinearModel: the reduced linear structure M q'' + K(Omega) q of paper eq (1).
//
// Owns the mass M and stiffness K0 (Eigen sparse, column-major), the DofMap that
// names each row and, optionally, a second stiffness K1 at a second speed for
// the square-law speed interpolation
//   K(W) = f_E(W) * [K0 + (W^2 - W0^2) / (W1^2 - W0^2) (K1 - K0)]
// with f_E(W) = E(W)/E0 an optional modulus factor table (linear interpolation,
// held constant outside the table). Damping is not part of the model: it is an
// element. Immutable once built; solvers hold a const LinearModel&.

#include <Eigen/SparseCore>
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
};

class LinearModel {
 public:
  // Validates and throws InputError naming `source` when: sizes differ or are not
  // square, the DOF map size differs, an entry is not finite, M or K is not
  // symmetric (relative 1e-9 of the largest entry), M has a diagonal entry <= 0.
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
  // K(omega) by the square law and modulus factor; K0 when not speed dependent.
  SparseMatrix stiffness_at(double omega) const;
  // Weight s(omega) = (W^2 - W0^2)/(W1^2 - W0^2) of the square law (0 when not speed dependent).
  double square_law_weight(double omega) const;
  double modulus_factor(double omega) const;

 private:
  SparseMatrix mass_;
  SparseMatrix stiffness_;
  DofMap dofs_;
  std::optional<SpeedStiffness> speed_;
  std::string source_;
};

}  // namespace rub
