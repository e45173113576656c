#pragma once
// Readers of reduced-model files: Matrix Market (.mtx) with a DOF-map CSV,
// NASTRAN punch DMIG cards (.pch), NASTRAN OUTPUT4 (.op4).
//
// Every reader reports a bad file as an InputError naming the file, the line
// and what was expected there; none crashes or returns a silently wrong matrix.

#include <filesystem>
#include <string>

#include "rub/model/dof_map.hpp"
#include "rub/model/linear_model.hpp"

namespace rub {

// Matrix Market: coordinate or array, real or integer, general or symmetric
// (a symmetric file stores one triangle; the other is filled in).
SparseMatrix read_matrix_market(const std::filesystem::path& path);

// DOF-map CSV with header `index,node,component,partition`; index is the 1-based
// matrix row, component one of x y z rx ry rz (or empty / q for a generalised
// coordinate whose node is its label), partition rotor|casing|blade<k>|other.
DofMap read_dof_csv(const std::filesystem::path& path);

struct DmigMatrix {
  std::string name;
  SparseMatrix matrix;
  DofMap dofs;  // from the cards' grid and component; scalar points (component 0) -> "q<grid>"
};
// One DMIG matrix by name (case-insensitive) from a punch file.
DmigMatrix read_dmig(const std::filesystem::path& path, const std::string& name);

// One OUTPUT4 matrix by name (empty name: the first in the file), ASCII or binary
// (either byte order, 32- or 64-bit words); dense, sparse and BIGMAT columns.
SparseMatrix read_op4(const std::filesystem::path& path, const std::string& name = "");

// A matrix file by extension (.mtx, .op4; .pch needs a matrix name).
SparseMatrix read_matrix_file(const std::filesystem::path& path, const std::string& name = "");

}  // namespace rub
