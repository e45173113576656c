#pragma once
// Threshold search (issue 14 item 3): `rubstudy STUDY.toml --find-threshold KEY`
// bisects one case key over [threshold] range = [lo, hi] to the onset of a
// criterion on one metric (metric > above, or metric < below), until the
// bracket is at most `tolerance` wide. The criterion must differ at the two
// ends (it is taken as monotone in between); the threshold is the bracket's
// midpoint, within tolerance / 2 of the onset. Every probe is a case run like
// any other, kept in <output>/threshold/<design>/pNN with its results and
// study_row.csv (--resume reuses the probes already done: the bisection is
// deterministic). With [[design]] tables, each design (its `set` on top of the
// study's) is searched and the designs are ranked by their thresholds
// (`better` = "higher" or "lower"): the paper's rub-tolerance comparison.
// KEY may name several keys, comma-separated (element.1.liner.density,
// element.2.liner.density): each probe sets them all to the same value (one
// material on several liner tracks); the tables name the column "KEY1+KEY2".
// The study's [grid], [list] or [sample] cases are not run by the search.
// Writes <output>/threshold.csv (every probe) and <output>/thresholds.csv (one
// row per design: threshold, bracket, probes, rank).

#include <atomic>
#include <string>
#include <vector>

#include "rub/cases/study.hpp"
#include "rub/cases/study_run.hpp"

namespace rub {

struct ThresholdProbe {
  std::string id;      // "p01"
  double value = 0.0;  // of the key
  double metric = 0.0;
  bool met = false;    // the criterion holds
  CaseResult result;
};

struct ThresholdResult {
  std::string design;  // "base" without [[design]] tables
  bool found = false;
  std::string message;  // why not found
  double lower = 0.0, upper = 0.0;  // the final bracket
  double threshold = 0.0;           // its midpoint
  std::vector<ThresholdProbe> probes;
  size_t rank = 0;  // 1 = best; 0 when not found
};

struct ThresholdOptions {
  bool resume = false;
  bool progress = false;
  const std::atomic<bool>* stop = nullptr;
};

// Runs the search for every design (or the base case). Throws InputError when
// the study has no [threshold] table.
std::vector<ThresholdResult> find_thresholds(const Study& s, const std::string& key,
                                             const ThresholdOptions& options);

}  // namespace rub
