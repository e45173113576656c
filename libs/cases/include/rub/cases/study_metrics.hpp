#pragma once
// Study metrics (issue 14 item 2): named quantities taken from the results of
// one run folder (results contract of DESIGN.md), one column each of study.csv.
//   kind = "max"      largest value of a column (abs = true: of |value|) of
//                     history.csv (rubtm; rows with t >= after) or frf.csv (rubhb)
//   kind = "final"    the column's value in the last row
//   kind = "summary"  a number (or true/false as 1/0) of summary.json: key = "steps"
//   kind = "failed"   1 when the run did not end with status "ok" (diverged,
//                     step collapse, bad input), else 0
//   kind = "max_wear" the largest wear depth of wear.csv (t,element,track,cell,
//                     angle,wear) in its last snapshot; element = N picks one liner
//   kind = "lobes"    the dominant harmonic (>= 1) of the wear map over the cells of
//                     the most worn track of the last snapshot (0 without wear)
//   kind = "hb_peak"  the largest value of a frf.csv column (channel = "disk.x:max")
//   kind = "hb_peak_speed"  omega (rad/s) of the row where that column peaks
//   kind = "stable"   1 when every frf.csv point is stable, else 0
// A metric that cannot be taken (no such file, the run failed before writing a
// row) is NaN, written as an empty cell.

#include <filesystem>
#include <string>
#include <vector>

namespace rub {

struct MetricSpec {
  std::string name;     // the study.csv column
  std::string kind;     // see above
  std::string channel;  // max, final, hb_peak, hb_peak_speed: a column of the table
  std::string key;      // summary: a key of summary.json
  double after = 0.0;   // max (rubtm): only rows with t >= after, s
  bool abs = true;      // max: of |value|
  long element = 0;     // max_wear, lobes: the liner's element number (0: any)
};

// The kinds above, for messages and checks.
const std::vector<std::string>& metric_kinds();

// Evaluates the metrics on the run folder dir. status: the run's status ("ok",
// "step collapse", "bad input", ...), for kind = "failed". Never throws on
// missing or short files (NaN); throws InputError naming the file for a table
// without the named column.
std::vector<double> evaluate_metrics(const std::vector<MetricSpec>& metrics,
                                     const std::filesystem::path& dir, bool transient,
                                     const std::string& status);

}  // namespace rub
