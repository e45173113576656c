#pragma once
// Running a study (issue 14 items 1, 2, 4, 6): each case runs rubtm's or rubhb's
// job in this process, through load_case and run_transient_job /
// run_harmonic_job (the apps' code path, --set/--unset overrides included),
// into its own folder <output>/cases/<id>, where the job writes the resolved
// case.toml beside its results. Then the metrics are taken and the case's row
// of study.csv is written to <case>/study_row.csv (header and one row) through
// a temporary name and a rename: a case is complete exactly when that file
// exists, so a worker killed half-way leaves no row and its case is run again
// by --resume, and no reader ever sees half a row.
//
// study.csv: case, the parameters (their dotted keys), the metrics (their
// names), exit_status (0, 1, 2), status, message, wall_time_s; one row per
// case in study order; written (atomically) at the end of an unsharded run and
// by collect_study, which merges the rows of every shard.
//
// With the study's hdf5 = "both" or "only", each case folder also gets
// results.h5 (before its row), and the study folder the study table in one.
//
// A failed case (exit 1, or 2 for a parameter value its case rejects) is
// recorded with its status and message and the study goes on.

#include <atomic>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "rub/cases/study.hpp"

namespace rub {

struct CaseResult {
  std::vector<double> metrics;  // NaN: not available
  int exit_code = 0;            // 0 ok, 1 analysis failed, 2 bad input, 130 interrupted
  std::string status;           // the job's status, "bad input" or "failed"
  std::string message;
  double wall_time_s = 0.0;
};

// The header line of study.csv (and of every study_row.csv).
std::string study_csv_header(const Study& s);
// One row: id, values (TOML text; strings unquoted), metrics, status, ...
std::string study_csv_row(const std::string& id, const std::vector<std::string>& values,
                          const CaseResult& r);

// Runs one case into dir with the given --set texts (after the study's unsets)
// and evaluates the metrics. Does not throw for a failing case: its status and
// message are in the result. stop may be null.
CaseResult run_study_case(const Study& s, const std::vector<std::string>& sets,
                          const std::filesystem::path& dir, const std::atomic<bool>* stop);

// dir/study_row.csv, the case's completion mark (see above).
std::filesystem::path case_row_file(const std::filesystem::path& dir);

// <output>/claims/<id>: the folder whose lock (rub.lock) a worker holds while it
// runs a case, so that a second worker leaves that case alone.
std::filesystem::path claim_dir(const Study& s, const StudyCase& c);
// Reads a complete row written for this header: false when the file is
// missing or was written for another study (other header) or other values.
bool read_case_row(const std::filesystem::path& dir, const std::string& header,
                   const std::string& id, const std::vector<std::string>& values,
                   std::string* row);

struct StudyRunOptions {
  std::pair<size_t, size_t> shard{1, 1};  // K of N
  bool resume = false;                    // skip cases whose row exists
  bool progress = false;                  // the progress line on stderr
  const std::atomic<bool>* stop = nullptr;
};

struct StudyRunSummary {
  size_t selected = 0;   // cases of this shard
  size_t ran = 0;
  size_t skipped = 0;    // complete already (--resume)
  size_t busy = 0;       // being run by another worker: left to it, no row written
  size_t failed = 0;     // exit status 1 or 2
  bool interrupted = false;
  double wall_time_s = 0.0;
};

// Runs the study's cases of one shard, in order; a case another worker has
// claimed (claim_dir) is left to it. An unsharded run that is not interrupted
// and found no case busy ends with collect_study (study.csv).
StudyRunSummary run_study(const Study& s, const StudyRunOptions& options);

struct CollectSummary {
  size_t rows = 0;
  std::vector<std::string> missing;  // ids of cases without a row
};

// Writes <output>/study.csv from the rows of every case that has one.
CollectSummary collect_study(const Study& s);

// One progress line on a terminal: cases done, running, failed, time left,
// redrawn in place ("\r") on `out`; nothing at all when off.
class StudyProgress {
 public:
  StudyProgress(bool on, size_t total, std::FILE* out = stderr);
  void start_case();  // one case is running
  void end_case(bool failed);
  void skip_case();   // complete already: counted as done, not in the rate
  void finish();

 private:
  void show();
  bool on_;
  std::FILE* out_;
  size_t total_, done_ = 0, failed_ = 0, skipped_ = 0;
  bool running_ = false;
  double start_;
  bool shown_ = false;
};

}  // namespace rub
