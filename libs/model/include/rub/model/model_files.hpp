#pragma once
// Model assembly from files: the mass and stiffness matrices (.mtx, .pch, .op4),
// the DOF map, and optionally a second stiffness at a second speed with a
// modulus-factor table, checked into a LinearModel. This is what the case
// loader calls for a [model] table that names files.
//
// DOF map: a DOF-map CSV (`index,node,component,partition`) is required when
// any matrix is a .mtx or .op4 file; it then fixes the row order and DMIG
// matrices are placed into it by their labels. When every matrix is a .pch
// file the CSV is optional: the rows are the union of the cards' grids and
// components ordered by (grid, component), and a CSV, if given, must list the
// same labels in the same order (it then supplies the partitions).

#include <filesystem>
#include <string>
#include <vector>

#include "rub/model/linear_model.hpp"

namespace rub {

struct ModelFiles {
  std::filesystem::path mass;       // .mtx, .pch or .op4
  std::filesystem::path stiffness;  // K0, at omega0
  std::string mass_name;            // matrix name: required for .pch, optional for .op4
  std::string stiffness_name;       //   (empty: the file's first matrix)
  std::filesystem::path dofs;       // DOF-map CSV; empty: none (only for all-.pch models)
  // Optional speed dependence, K(W) = D [K0 + s(W) (K1 - K0)] D, D = sqrt(f_E(W)) on the
  // modulus partitions (linear_model.hpp).
  std::filesystem::path stiffness1;  // K1 at omega1; empty: none
  std::string stiffness1_name;
  double omega0 = 0.0;                 // rad/s
  double omega1 = 0.0;                 // rad/s
  std::vector<double> modulus_omega;   // E(W)/E0 table (rad/s, increasing); with no K1
  std::vector<double> modulus_factor;  //   the model is K(W) = f_E(W) K0
  std::vector<std::string> modulus_partitions{"blade"};  // what the factor scales
  std::string source;                  // names the model in messages (e.g. "case.toml [model]");
                                       //   empty: the matrix file names
};

// Reads, places and checks the matrices. Throws InputError naming the file (and
// line) for a bad file, the CSV row for a DOF that does not match, and the
// source for a failed LinearModel check.
LinearModel read_model(const ModelFiles& files);

}  // namespace rub
