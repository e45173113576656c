#pragma once
// The blade-law history file (issue 10 item 6): the committed state of the Fig 3
// blade law (PHYSICS.md section 1: plastic set p, peak compression e_peak, tip
// wear w_tip) at every contact point of a stage, as rubtm writes it at the end of
// a run (blade_history.csv in the output folder) and as a case's
// blade_law.history_file reads it back, so that rubhb (or another rubtm run)
// starts the law's history there instead of virgin. Long format, one row per
// contact point:
//   t,element,point,plastic_set,peak,tip_wear
// (s; the element's number in the case file; the point's probe prefix, blade3.TE
// or blade3 for a single unnamed point; m, m, m). A file that does not match the
// stage (header, element, points, a point twice or missing, a state that is not
// one: p < 0, e_peak < p, w_tip < 0, not finite) is an InputError naming the
// file, line and key.

#include <filesystem>
#include <string>
#include <vector>

#include "rub/elements/blade_law.hpp"

namespace rub {

inline constexpr const char* kBladeHistoryHeader = "t,element,point,plastic_set,peak,tip_wear";

struct BladeHistoryFileSpec {
  std::filesystem::path file;
  std::string key;                  // the case key that named the file ("[element 2] blade_law.history_file")
  int element = 0;                  // whose rows to read
  std::vector<std::string> points;  // the stage's points in order k * P + p ("blade1.LE", ...)
};

// The state of every point, in spec.points order; *time (may be null) receives
// the rows' time (s; the latest when the file holds several).
std::vector<BladeLawState> read_blade_history(const BladeHistoryFileSpec& spec, double* time = nullptr);

}  // namespace rub
