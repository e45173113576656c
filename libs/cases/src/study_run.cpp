// Running and collecting a study (rub/cases/study_run.hpp).

#include "rub/cases/study_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

#include "json.hpp"
#include "rub/cases/case.hpp"
#include "rub/cases/harmonic_job.hpp"
#include "rub/cases/output_folder.hpp"
#include "rub/cases/results_h5.hpp"
#include "rub/cases/transient_job.hpp"
#include "rub/model/error.hpp"

namespace rub {
namespace {

using Clock = std::chrono::steady_clock;

double now_s() {
  return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

// A CSV cell: quoted when it holds a comma, a quote or a line end (which
// become spaces: one row stays one line).
std::string cell(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// A parameter's TOML text as a cell: strings without their quotes.
std::string value_cell(const std::string& v) {
  if (v.size() >= 2 && v.front() == '"' && v.back() == '"') return cell(v.substr(1, v.size() - 2));
  return cell(v);
}

std::string number_cell(double x) { return std::isfinite(x) ? detail::json_number(x) : ""; }

}  // namespace

std::string study_csv_header(const Study& s) {
  std::string h = "case";
  for (const auto& k : s.keys) h.append(",").append(cell(k));
  for (const auto& m : s.metrics) h.append(",").append(cell(m.name));
  return h.append(",exit_status,status,message,wall_time_s");
}

std::string study_csv_row(const std::string& id, const std::vector<std::string>& values,
                          const CaseResult& r) {
  std::string row = id;
  for (const auto& v : values) row.append(",").append(value_cell(v));
  for (double m : r.metrics) row.append(",").append(number_cell(m));
  row.append(",").append(std::to_string(r.exit_code));
  row.append(",").append(cell(r.status));
  row.append(",").append(cell(r.message));
  row.append(",").append(number_cell(r.wall_time_s));
  return row;
}

CaseResult run_study_case(const Study& s, const std::vector<std::string>& sets,
                          const std::filesystem::path& dir, const std::atomic<bool>* stop) {
  CaseResult r;
  const double t0 = now_s();
  const bool transient = s.program == StudyProgram::rubtm;
  try {
    LoadOptions load;
    load.overrides = sets;
    load.removals = s.unsets;
    load.output_dir = dir;
    load.purpose = transient ? CasePurpose::transient : CasePurpose::harmonic;
    Case c = load_case(s.base_case, load);
    c.output.hdf5 = "none";  // the study converts, after its metrics (its own `hdf5` key)
    if (transient) {
      TransientJobOptions job;
      job.quiet = true;
      job.stop = stop;
      const TransientJobResult j = run_transient_job(c, job);
      r.exit_code = j.exit_code;
      r.status = j.summary.status;
      r.message = j.summary.message;
    } else {
      HarmonicJobOptions job;
      job.quiet = true;
      const HarmonicJobResult j = run_harmonic_job(c, job);
      r.exit_code = j.exit_code;
      r.status = j.summary.status;
      r.message = j.summary.message;
    }
  } catch (const InputError& e) {
    r.exit_code = 2;
    r.status = "bad input";
    r.message = e.what();
  } catch (const std::exception& e) {
    r.exit_code = 1;
    r.status = "failed";
    r.message = e.what();
  }
  try {
    r.metrics = evaluate_metrics(s.metrics, dir, transient, r.status);
  } catch (const InputError& e) {
    r.metrics.assign(s.metrics.size(), std::nan(""));
    if (r.exit_code == 0) {
      r.exit_code = 2;
      r.status = "bad metric";
      r.message = e.what();
    }
  }
  if (s.hdf5 != "none" && r.exit_code != 130) {
    try {
      write_results_h5(dir, s.hdf5 == "only");
    } catch (const InputError& e) {
      if (r.exit_code == 0) {
        r.exit_code = 1;
        r.status = "hdf5 failed";
        r.message = e.what();
      }
    }
  }
  r.wall_time_s = now_s() - t0;
  return r;
}

std::filesystem::path case_row_file(const std::filesystem::path& dir) { return dir / "study_row.csv"; }

std::filesystem::path claim_dir(const Study& s, const StudyCase& c) {
  return s.output / "claims" / c.id;
}

bool read_case_row(const std::filesystem::path& dir, const std::string& header,
                   const std::string& id, const std::vector<std::string>& values,
                   std::string* row) {
  std::ifstream in(case_row_file(dir));
  std::string h, line;
  if (!in || !std::getline(in, h) || h != header || !std::getline(in, line)) return false;
  std::string prefix = id;
  for (const auto& v : values) prefix.append(",").append(value_cell(v));
  if (line.compare(0, prefix.size(), prefix) != 0 || line.size() <= prefix.size() ||
      line[prefix.size()] != ',')
    return false;
  *row = line;
  return true;
}

StudyRunSummary run_study(const Study& s, const StudyRunOptions& options) {
  StudyRunSummary sum;
  const double t0 = now_s();
  const std::string header = study_csv_header(s);
  std::vector<const StudyCase*> mine;
  for (const auto& c : s.cases)
    if (in_shard(c.index, options.shard)) mine.push_back(&c);
  sum.selected = mine.size();
  std::filesystem::create_directories(s.output / "cases");
  StudyProgress progress(options.progress, mine.size());
  for (const StudyCase* c : mine) {
    const std::filesystem::path dir = s.case_dir(*c);
    std::string row;
    if (options.resume && read_case_row(dir, header, c->id, c->values, &row)) {
      ++sum.skipped;
      progress.skip_case();
      continue;
    }
    if (options.stop && options.stop->load()) {
      sum.interrupted = true;
      break;
    }
    // A worker claims the case for its whole run, metrics and row: two workers on
    // one case (overlapping shards, a second --resume) never overwrite each other's
    // folder or a good row with a "folder in use" failure.
    std::optional<OutputLock> claim;
    try {
      claim.emplace(claim_dir(s, *c), "rubstudy");
    } catch (const FolderInUse&) {
      ++sum.busy;
      progress.skip_case();
      continue;
    }
    std::filesystem::remove(case_row_file(dir));  // a rerun: the old row no longer holds
    progress.start_case();
    const CaseResult r = run_study_case(s, s.case_sets(*c), dir, options.stop);
    if (r.exit_code == 130) {  // interrupted: no row, --resume runs it again
      sum.interrupted = true;
      progress.end_case(false);
      break;
    }
    std::filesystem::create_directories(dir);
    write_file_atomically(case_row_file(dir), header + "\n" + study_csv_row(c->id, c->values, r) + "\n");
    ++sum.ran;
    if (r.exit_code != 0) ++sum.failed;
    progress.end_case(r.exit_code != 0);
    claim.reset();
    std::error_code ec;
    std::filesystem::remove(claim_dir(s, *c), ec);  // empty once released
  }
  std::error_code ec;
  std::filesystem::remove(s.output / "claims", ec);  // only when empty
  progress.finish();
  if (options.shard.second == 1 && !sum.interrupted && sum.busy == 0) collect_study(s);
  sum.wall_time_s = now_s() - t0;
  return sum;
}

CollectSummary collect_study(const Study& s) {
  CollectSummary out;
  const std::string header = study_csv_header(s);
  std::string text = header + "\n";
  for (const auto& c : s.cases) {
    std::string row;
    if (read_case_row(s.case_dir(c), header, c.id, c.values, &row)) {
      text += row + "\n";
      ++out.rows;
    } else {
      out.missing.push_back(c.id);
    }
  }
  std::filesystem::create_directories(s.output);
  write_file_atomically(s.output / "study.csv", text);
  if (s.hdf5 != "none") write_results_h5(s.output);  // the study table; study.csv stays
  return out;
}

StudyProgress::StudyProgress(bool on, size_t total, std::FILE* out)
    : on_(on), out_(out), total_(total), start_(now_s()) {}

void StudyProgress::start_case() {
  running_ = true;
  show();
}

void StudyProgress::end_case(bool failed) {
  running_ = false;
  ++done_;
  if (failed) ++failed_;
  show();
}

void StudyProgress::skip_case() {
  ++done_;
  ++skipped_;
}

void StudyProgress::show() {
  if (!on_) return;
  const size_t ran = done_ - skipped_;
  const double wall = now_s() - start_;
  std::string left = "";
  if (ran > 0) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), ", about %.0f s left", wall / ran * double(total_ - done_));
    left = buf;
  }
  std::fprintf(out_, "\r  rubstudy: %zu of %zu cases done, %d running, %zu failed%s   ", done_,
               total_, running_ ? 1 : 0, failed_, left.c_str());
  std::fflush(out_);
  shown_ = true;
}

void StudyProgress::finish() {
  if (shown_) std::fprintf(out_, "\n");
}

}  // namespace rub
