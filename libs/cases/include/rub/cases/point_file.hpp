#pragma once
// Point files: one harmonic-balance solution point (rubhb writes
// points/NNNN.toml when [output] points = true; `rubtm CASE --seed FILE`
// starts a transient from it). The exact layout:
//
//   # rub harmonic-balance point
//   omega = 314.159265358979   # rotor speed, rad/s
//   nu = 1                     # base frequency w = omega / nu, rad/s
//   harmonics = 3              # H
//   stable = true
//   [coefficients]             # one entry per DOF of the model, 2H + 1 numbers:
//   "disk.x" = [c0, a1, b1, a2, b2, a3, b3]
//   "disk.y" = [...]
//
// with q(t) = c0 + sum_k=1..H (a_k cos(k w t) + b_k sin(k w t)), in metres
// (radians for rotations), t = 0 where the rotor angle theta = 0. An optional
// `index` (integer, the row of frf.csv, 1-based) may be present.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "rub/model/dof_map.hpp"

namespace rub {

struct HarmonicPoint {
  double omega = 0.0;  // rad/s
  int nu = 1;
  int harmonics = 0;   // H
  bool stable = true;
  long index = 0;      // frf.csv row (1-based); 0: not given
  std::vector<std::string> labels;  // DOF labels, one per row of coefficients
  Eigen::MatrixXd coefficients;     // labels.size() x (2H + 1): c0, a1, b1, ..., aH, bH

  double base_frequency() const { return omega / nu; }  // w, rad/s
  // q(t), v(t) per label (rows of coefficients).
  void state_at(double t, Eigen::VectorXd* q, Eigen::VectorXd* v) const;
};

// Throws InputError "file:line:col: key: what" on a malformed file.
HarmonicPoint read_point_file(const std::filesystem::path& file);
// Writes the layout above (numbers in shortest round-trip form). Throws InputError
// when the file cannot be written.
void write_point_file(const std::filesystem::path& file, const HarmonicPoint& point);

// q(0), v(0) in the model's row order. Throws InputError naming `file` when a
// label is not a DOF of the model or a DOF of the model has no coefficients.
void seed_state(const HarmonicPoint& point, const DofMap& dofs, const std::filesystem::path& file,
                Eigen::VectorXd* q, Eigen::VectorXd* v);

}  // namespace rub
