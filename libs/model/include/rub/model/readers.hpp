#pragma once
// Readers of reduced-model files: Matrix Market (.mtx) with a DOF-map CSV,
// NASTRAN punch DMIG cards (.pch), NASTRAN OUTPUT4 (.op4).
//
// Every reader reports a bad file as an InputError naming the file, the line
// (the byte offset in a binary file) and what was expected there; none crashes
// or returns a silently wrong matrix. Duplicate entries are errors, never summed.
// A text file whose last data line has no line end is taken as truncated (an
// error), since its last number may have been cut short; a DMIG card whose
// field 10 announces a continuation that never comes is an error too.

#include <filesystem>
#include <string>

#include "rub/model/dof_map.hpp"
#include "rub/model/linear_model.hpp"

namespace rub {

// Matrix Market: coordinate or array, real or integer, general or symmetric
// (a symmetric file stores the lower triangle; the other is filled in). Exact
// zeros are not stored. NaN/Inf values, an upper-triangle entry of a symmetric
// file, an index out of range, too few or too many entries are errors.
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
// One DMIG matrix by name (case-insensitive) from a punch or bulk-data file:
// header `DMIG NAME 0 IFO TIN ...` (IFO 1 square or 6 symmetric; TIN 1/2 real),
// column cards `DMIG NAME GJ CJ` with entries `GI CI A`; small field, large field
// (DMIG*, '*' continuations), free field (commas); continuations +xxx, *xxx or
// blank; numbers as NASTRAN writes them (1.0D+3, 3.+5, -4.5-3). A symmetric
// matrix gives one triangle (either, not both). The rows are every (grid,
// component) that appears, ordered by grid then component.
DmigMatrix read_dmig(const std::filesystem::path& path, const std::string& name);

// One OUTPUT4 matrix by name (empty name: the first in the file), ASCII or binary
// (either byte order, 32- or 64-bit words); dense, sparse and BIGMAT columns.
SparseMatrix read_op4(const std::filesystem::path& path, const std::string& name = "");

// A matrix file by extension: .mtx, .op4, or .pch/.dmig/.bdf/.dat (DMIG, needs
// the matrix name). Unknown extensions are an error.
SparseMatrix read_matrix_file(const std::filesystem::path& path, const std::string& name = "");

}  // namespace rub
