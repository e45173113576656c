#pragma once
// Study: a parametric study file (STUDY.toml, issue 14) read and expanded into
// its cases. A study is a base case file plus parameters over any of its keys,
// named by the same dotted paths as `--set` (element.2.clearance,
// timedomain.dt_max, ...), and one design that gives the cases:
//   [grid]    key = [values]           every combination (the last key fastest);
//   [list]    keys = [...], rows = [[...], ...]   one case per row;
//   [sample]  method = "lhs" | "random", count, seed, ranges = { key = [lo, hi] }
//             a Latin hypercube (one point in each of `count` strata of every
//             range, strata paired by seeded permutations) or independent
//             uniform draws; the generator is our own SplitMix64, so a seed gives
//             the same cases on every platform.
// Also: `set` (overrides for every case), `unset`, the metrics ([[metric]],
// rub/cases/study_metrics.hpp), the threshold search ([threshold], [[design]],
// rub/cases/study_threshold.hpp). Every key is checked like a case file's: an
// unknown key, a wrong type or a bad value is an InputError naming the study
// file, line and column, and the key. Keys and their meaning:
// data/examples/README.md "Study files".

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "rub/cases/study_metrics.hpp"

namespace rub {

enum class StudyProgram { rubtm, rubhb };

// One case of a study: its number and the parameter values as TOML text.
struct StudyCase {
  size_t index = 0;                 // 0-based position in the study
  std::string id;                   // "0001": the folder name under cases/
  std::vector<std::string> values;  // TOML value text, one per Study::keys entry
};

// [threshold]: bisection of one parameter to the onset of a criterion.
struct ThresholdSpec {
  bool present = false;
  double lo = 0.0, hi = 0.0;   // range = [lo, hi]: the criterion must differ at the two ends
  double tolerance = 0.0;      // stop when hi - lo <= tolerance (same unit as the key)
  std::string metric;          // a [[metric]] name
  bool above = true;           // criterion: metric > level (above) or metric < level (below)
  double level = 0.0;
  bool higher_is_better = true;  // ranking of designs: better = "higher" | "lower"
};

// [[design]]: a named variant of the base case, ranked by its threshold.
struct StudyDesign {
  std::string name;
  std::vector<std::string> sets;  // "key=value"
};

struct Study {
  std::filesystem::path file;       // the study file, as given
  std::string title;
  std::filesystem::path base_case;  // absolute
  StudyProgram program = StudyProgram::rubtm;
  std::filesystem::path output;     // absolute study folder
  std::vector<std::string> sets;    // "key=value" for every case, in file order
  std::vector<std::string> unsets;
  std::vector<std::string> keys;    // the parameters (study.csv columns)
  std::vector<StudyCase> cases;
  std::vector<MetricSpec> metrics;
  ThresholdSpec threshold;
  std::vector<StudyDesign> designs;
  // hdf5 = "none" | "both" | "only": results.h5 in every case folder (and the
  // study table in <output>/results.h5); "only" removes a case's CSV tables
  // once converted (rub/cases/results_h5.hpp).
  std::string hdf5 = "none";

  // The folder of a case: <output>/cases/<id>.
  std::filesystem::path case_dir(const StudyCase& c) const;
  // The --set texts of a case: the study's sets, then its parameter values.
  std::vector<std::string> case_sets(const StudyCase& c) const;
};

// Reads and expands a study file. output, when not empty, replaces its `output`.
// Throws InputError (file:line:col: key: constraint).
Study read_study(const std::filesystem::path& file, const std::filesystem::path& output = {});
// The same from text (tests); `file` names it in messages and anchors paths.
Study read_study_text(const std::string& text, const std::filesystem::path& file,
                      const std::filesystem::path& output = {});

// A number as TOML text that reads back bit for bit and stays a float
// (1.0, 2e-05, 0.30000000000000004).
std::string toml_float_text(double x);

// K/N of --shard ("2/4"); throws InputError unless 1 <= K <= N.
std::pair<size_t, size_t> parse_shard(const std::string& text);
// Whether case i belongs to shard K of N (round robin: i % N == K - 1).
inline bool in_shard(size_t i, std::pair<size_t, size_t> shard) {
  return i % shard.second == shard.first - 1;
}

}  // namespace rub
