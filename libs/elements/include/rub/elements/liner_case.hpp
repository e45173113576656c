#pragma once
// The case keys of the liner issue (issue 10), in the registry's declaration
// style (element_declaration.hpp): two nested tables an element of a blade stage
// (tip_contact) may carry,
//   blade_law = { kind = "linear" | "plastic", ... }   the blade radial law (Fig 3)
//   liner     = { cells, depth, cut_law, ... }           the abradable liner, wipeout
// and the function that turns them into the stage's normal law (liner_law.hpp).
// Curves are CSV files of two columns (`*_file`, relative to the case file) or
// inline flat pairs [x0, y0, x1, y1, ...]; table errors name the file, line and key.
//
// read_wear_file() reads a rubtm wear.csv (header t,element,track,cell,angle,wear)
// for the liner of one element: the snapshot at a given time (default the last),
// every cell of every track once; a file that does not match the liner (tracks,
// cell count, angles, depth) is an error naming the file, line and key.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rub/elements/element_declaration.hpp"
#include "rub/elements/liner_law.hpp"
#include "rub/elements/tip_normal_law.hpp"

namespace rub {

const TableDeclaration& blade_law_declaration();
const TableDeclaration& liner_declaration();

// What the stage's builder knows about the points (one liner track per point).
struct StageGeometry {
  int blades = 1;
  std::vector<std::string> names;     // per point ("LE"; "" for a single unnamed point)
  std::vector<double> radius, angle, axial;  // R_p (m), dphi_p (rad), h_p (m)
  double clearance = 0.0;             // m: the liner surface sits at R_p + clearance
  double stiffness = 0.0;             // N/m: the contact spring without a blade_law (0: none given)
  double friction = 0.0;              // mu without a liner
  int element = 0;                    // the element's number in the case file (wear files)
};

// The normal law of a stage element from its `blade_law` and `liner` tables (both
// optional: neither gives the penalty law k E+, mu). Throws the InputError of
// the offending key.
std::shared_ptr<const TipNormalLaw> read_tip_law(const DeclaredParams& element,
                                                 const StageGeometry& stage);

// One snapshot of a wear.csv for element `element`: per track (in `tracks`
// order) the wear of every cell. `time` absent: the last snapshot. `key` names
// the case key that gave the file.
struct WearFileSpec {
  std::filesystem::path file;
  std::string key;
  int element = 0;
  std::optional<double> time{};
  std::vector<std::string> tracks;
  int cells = 0;
  double depth = 0.0;
};
// *time (may be null) receives the snapshot's time (s).
std::vector<std::vector<double>> read_wear_file(const WearFileSpec& spec, double* time = nullptr);

}  // namespace rub
