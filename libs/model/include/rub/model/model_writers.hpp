#pragma once
// Writers of the v1 model contract (DESIGN.md "Case file v1"): a symmetric
// matrix as Matrix Market (coordinate real symmetric, the lower triangle,
// 17 significant digits so that reading it back gives the same doubles) and
// the DOF-map CSV `index,node,component,partition`. What the readers in
// readers.hpp read, these write; used by rubcms for reduced models.

#include <Eigen/Dense>
#include <filesystem>
#include <string>

#include "rub/model/dof_map.hpp"

namespace rub {

// Writes the lower triangle of the symmetric `a` (exact zeros skipped). `comment`
// lines (may hold newlines) go after the banner as '%' lines. Throws InputError
// when the file cannot be written, RUB_DEMAND when `a` is not square.
void write_matrix_market(const std::filesystem::path& path, const Eigen::MatrixXd& a,
                         const std::string& comment = "");

// One row per DOF: 1-based index, node, component (empty for q1..qm), partition
// (rotor, casing, other or blade<k>).
void write_dof_csv(const std::filesystem::path& path, const DofMap& dofs);

}  // namespace rub
