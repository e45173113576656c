#pragma once
// CalculiX input: the matrices a `*FREQUENCY, SOLVER=MATRIXSTORAGE` step writes
// (job.sti stiffness, job.mas mass, job.dof the row labels) and a minimal
// reader of the input deck (.inp) for what a reduction needs from it: node
// coordinates, node sets, the element sets that carry a section (for a
// centrifugal load) and the model-definition lines before the first *STEP.
//
// Formats (ccx 2.20): .sti/.mas hold one entry a line, `row col value`, 1-based,
// the upper triangle with the diagonal, each entry once; K and M share one
// pattern, so the mass holds explicit zeros (dropped here). .dof holds one
// `node.component` label per matrix row (component 1/2/3 = x/y/z); DOFs under
// *BOUNDARY are absent, and so are nodes in no element. Units are the deck's.

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rub/model/dof_map.hpp"
#include "rub/model/linear_model.hpp"

namespace rub {

// A .sti or .mas file as the full symmetric matrix (both triangles), explicit
// zeros dropped. `size` is the number of rows (from the .dof file); an index
// beyond it, a lower-triangle entry, a repeated entry, a malformed line or a
// non-finite value is an InputError naming the file and line.
SparseMatrix read_calculix_matrix(const std::filesystem::path& path, Index size);

// A .dof file: node ids as written, components x..rz for 1..6, partition other.
DofMap read_calculix_dofs(const std::filesystem::path& path);

struct CalculixMatrices {
  SparseMatrix stiffness;
  SparseMatrix mass;
  DofMap dofs;
};
// job.sti, job.mas and job.dof of one job (`job` without extension, or any of the three files).
CalculixMatrices read_calculix_matrices(const std::filesystem::path& job);

struct CalculixInclude {
  std::string written;              // the INPUT= value as written
  std::filesystem::path resolved;   // absolute path (relative ones resolved against the deck's folder)
  long line = 0;                    // its line in the top-level deck's model lines (1-based), 0: nested
};

struct CalculixDeck {
  std::filesystem::path path;                       // the top-level deck
  std::map<long long, Eigen::Vector3d> nodes;       // node id -> coordinates (deck units)
  // Node sets by upper-case name (CalculiX names are case-insensitive), nodes in
  // the order they were first added; set_names keeps the names as written.
  std::map<std::string, std::vector<long long>, std::less<>> node_sets;
  std::map<std::string, std::string, std::less<>> set_names;
  std::vector<std::string> section_elsets;          // ELSET= of every *... SECTION card
  std::vector<std::string> model_lines;             // top-level lines before the first *STEP
  std::vector<CalculixInclude> includes;            // every *INCLUDE met (top level and nested)
  bool has_step = false;                            // the deck has a *STEP after its model lines

  // Nodes of a set by name, any case; nullptr when there is no such set.
  const std::vector<long long>* node_set(std::string_view name) const;
};

// Reads *NODE, *NSET / *NSET with GENERATE (data: ids, ranges or earlier set
// names), *ELEMENT (its NSET-free ELSET is not needed and skipped), *... SECTION
// ELSET=, *INCLUDE (recursively; a relative path is taken from the top-level
// deck's folder, where ccx is run) up to the first *STEP. Everything else is
// kept verbatim in model_lines and not interpreted. Bad input (a missing file,
// a malformed node or set line, a set that refers to an unknown set) is an
// InputError naming the file and line.
CalculixDeck read_calculix_deck(const std::filesystem::path& path);

}  // namespace rub
