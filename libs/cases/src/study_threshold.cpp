// Threshold search by bisection (rub/cases/study_threshold.hpp).

#include "rub/cases/study_threshold.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "json.hpp"
#include "rub/cases/output_folder.hpp"
#include "rub/model/error.hpp"

namespace rub {
namespace {

// "a,b,c" -> {"a", "b", "c"}: the keys set together to each probe's value.
std::vector<std::string> split_keys(const std::string& key) {
  std::vector<std::string> keys;
  std::istringstream in(key);
  std::string k;
  while (std::getline(in, k, ',')) keys.push_back(k);
  if (!key.empty() && key.back() == ',') keys.push_back("");
  return keys;
}

std::string probe_id(size_t n) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "p%02zu", n);
  return buf;
}

// The metric cell `k` of a study_row.csv row (cells before `message` hold no quotes).
double row_metric(const std::string& row, size_t k) {
  std::istringstream in(row);
  std::string cell;
  for (size_t i = 0; i <= k && std::getline(in, cell, ','); ++i) {
  }
  return cell.empty() ? std::nan("") : std::strtod(cell.c_str(), nullptr);
}

class Search {
 public:
  Search(const Study& s, const std::string& key, const StudyDesign* design,
         const ThresholdOptions& options)
      : s_(s), options_(options), design_(design), key_(key) {
    probe_study_ = s;
    probe_study_.keys = split_keys(key);
    header_ = study_csv_header(probe_study_);
    for (size_t i = 0; i < s.metrics.size(); ++i)
      if (s.metrics[i].name == s.threshold.metric) metric_ = i;
    result_.design = design ? design->name : "base";
    folder_ = s.output / "threshold" / result_.design;
  }

  ThresholdResult run() {
    const ThresholdSpec& th = s_.threshold;
    double lo = th.lo, hi = th.hi;
    const int met_lo = probe(lo);
    if (met_lo < 0) return stopped();
    const int met_hi = probe(hi);
    if (met_hi < 0) return stopped();
    if (met_lo == met_hi) {
      result_.message = std::string("the criterion is ") + (met_lo ? "met" : "not met") +
                        " at both ends of the range";
      result_.lower = lo;
      result_.upper = hi;
      return result_;
    }
    while (hi - lo > th.tolerance) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;  // the bracket is one ulp wide
      const int met = probe(mid);
      if (met < 0) return stopped();
      (met == met_lo ? lo : hi) = mid;
    }
    result_.found = true;
    result_.lower = lo;
    result_.upper = hi;
    result_.threshold = 0.5 * (lo + hi);
    return result_;
  }

 private:
  ThresholdResult stopped() {
    if (result_.message.empty()) result_.message = "interrupted";
    return result_;
  }

  // Runs (or, with --resume, reuses) one probe: 1 the criterion is met, 0 not,
  // -1 when it cannot be decided (the message says why) or the run was interrupted.
  int probe(double x) {
    ThresholdProbe p;
    p.id = probe_id(result_.probes.size() + 1);
    p.value = x;
    const std::filesystem::path dir = folder_ / p.id;
    const std::vector<std::string> values(probe_study_.keys.size(), toml_float_text(x));
    std::string row;
    if (options_.resume && read_case_row(dir, header_, p.id, values, &row)) {
      p.metric = row_metric(row, 1 + probe_study_.keys.size() + metric_);
      p.result.status = "reused";
    } else {
      if (options_.stop && options_.stop->load()) return -1;
      std::vector<std::string> sets = s_.sets;
      if (design_) sets.insert(sets.end(), design_->sets.begin(), design_->sets.end());
      for (const std::string& k : probe_study_.keys) sets.push_back(k + "=" + values[0]);
      std::filesystem::remove(case_row_file(dir));
      if (options_.progress)
        std::fprintf(stderr, "  rubstudy: %s %s: %s = %s ...\n", result_.design.c_str(),
                     p.id.c_str(), key_.c_str(), values[0].c_str());
      p.result = run_study_case(probe_study_, sets, dir, options_.stop);
      if (p.result.exit_code == 130) return -1;
      std::filesystem::create_directories(dir);
      write_file_atomically(case_row_file(dir),
                            header_ + "\n" + study_csv_row(p.id, values, p.result) + "\n");
      p.metric = p.result.metrics[metric_];
    }
    const ThresholdSpec& th = s_.threshold;
    p.met = th.above ? p.metric > th.level : p.metric < th.level;
    result_.probes.push_back(p);
    if (std::isnan(p.metric)) {
      result_.message = p.id + " (" + key_ + " = " + values[0] + "): metric '" +
                        th.metric + "' is not available (" + p.result.status +
                        (p.result.message.empty() ? "" : ": " + p.result.message) + ")";
      return -1;
    }
    return p.met ? 1 : 0;
  }

  const Study& s_;
  const ThresholdOptions& options_;
  const StudyDesign* design_;
  std::string key_;  // as given: one key or several, comma-separated
  Study probe_study_;
  std::string header_;
  size_t metric_ = 0;
  std::filesystem::path folder_;
  ThresholdResult result_;
};

std::string num(double x) { return std::isfinite(x) ? detail::json_number(x) : ""; }

void write_tables(const Study& s, const std::string& key, const std::vector<ThresholdResult>& all) {
  std::string column = key;  // several keys: one column named "a+b+c"
  std::replace(column.begin(), column.end(), ',', '+');
  std::string probes = "design,probe," + column + "," + s.threshold.metric +
                       ",criterion_met,exit_status,status,wall_time_s\n";
  std::string ranks = "design,threshold,lower,upper,probes,rank,message\n";
  for (const auto& r : all) {
    for (const auto& p : r.probes)
      probes += r.design + "," + p.id + "," + num(p.value) + "," + num(p.metric) + "," +
                (p.met ? "1" : "0") + "," + std::to_string(p.result.exit_code) + "," +
                p.result.status + "," + num(p.result.wall_time_s) + "\n";
    std::string msg = r.message;
    std::replace(msg.begin(), msg.end(), ',', ';');
    ranks += r.design + "," + (r.found ? num(r.threshold) : "") + "," + num(r.lower) + "," +
             num(r.upper) + "," + std::to_string(r.probes.size()) + "," +
             (r.rank ? std::to_string(r.rank) : "") + "," + msg + "\n";
  }
  std::filesystem::create_directories(s.output);
  write_file_atomically(s.output / "threshold.csv", probes);
  write_file_atomically(s.output / "thresholds.csv", ranks);
}

}  // namespace

std::vector<ThresholdResult> find_thresholds(const Study& s, const std::string& key,
                                             const ThresholdOptions& options) {
  if (!s.threshold.present)
    throw InputError(s.file.string() + ": --find-threshold " + key +
                     ": the study has no [threshold] table (range, tolerance, metric, above/below)");
  for (const std::string& k : split_keys(key))
    if (k.empty())
      throw InputError(s.file.string() + ": --find-threshold " + key +
                       ": an empty key (give KEY or KEY1,KEY2,... without empty entries)");
  std::vector<ThresholdResult> all;
  if (s.designs.empty()) {
    all.push_back(Search(s, key, nullptr, options).run());
  } else {
    for (const auto& d : s.designs) {
      all.push_back(Search(s, key, &d, options).run());
      if (options.stop && options.stop->load()) break;
    }
  }
  std::vector<ThresholdResult*> found;
  for (auto& r : all)
    if (r.found) found.push_back(&r);
  std::stable_sort(found.begin(), found.end(), [&](const ThresholdResult* a, const ThresholdResult* b) {
    return s.threshold.higher_is_better ? a->threshold > b->threshold : a->threshold < b->threshold;
  });
  for (size_t i = 0; i < found.size(); ++i) found[i]->rank = i + 1;
  write_tables(s, key, all);
  return all;
}

}  // namespace rub
