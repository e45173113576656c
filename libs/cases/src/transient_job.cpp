#include "rub/cases/transient_job.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <iostream>

#include "blade_history_writer.hpp"
#include "checkpoint.hpp"
#include "contacts_writer.hpp"
#include "history_writer.hpp"
#include "json.hpp"
#include "rub/cases/fft.hpp"
#include "rub/cases/output_folder.hpp"
#include "rub/cases/results_h5.hpp"
#include "rub/cases/point_file.hpp"
#include "rub/cases/run_notes.hpp"
#include "rub/cases/version.hpp"
#include "rub/model/error.hpp"
#include "wear_writer.hpp"

namespace rub {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

using detail::Checkpoint;
using detail::json_number;
using detail::json_string;
using detail::read_checkpoint;
using detail::write_checkpoint;

// "contact_events_per_point": {"element.3": {"blade1": 4, ...}, ...}: the marcher's
// per-point counts under the case's element numbers (damping elements come first
// in the marcher and have no contact points).
std::string contact_counts_json(const Case& c, const MarcherSummary& s) {
  std::string out = "{";
  size_t element = SIZE_MAX;
  for (const ContactCount& p : s.contact_points) {
    if (p.element != element) {
      out += element == SIZE_MAX ? "" : "}, ";
      element = p.element;
      out += json_string("element." + std::to_string(p.element - c.damping.size() + 1)) + ": {";
    } else {
      out += ", ";
    }
    out += json_string(p.point) + ": " + std::to_string(p.events);
  }
  out += element == SIZE_MAX ? "}" : "}}";
  return out;
}

// The speed schedule and, for a linear sweep, the reference its rate is normalised to.
std::string speed_fields(const SpeedSchedule& schedule) {
  std::string out = "  \"speed_schedule\": " + json_string(schedule.describe()) + ",\n";
  if (const auto ref = schedule.sweep_reference()) {
    out += "  \"sweep_rate\": " + json_number(ref->rate) + ",\n";
    out += "  \"sweep_reference_omega\": " + json_number(ref->omega) + ",\n";
    out += "  \"sweep_reference_hz\": " + json_number(ref->omega / (2.0 * M_PI)) + ",\n";
    out += "  \"sweep_reference\": " + json_string(ref->source) + ",\n";
  }
  return out;
}

void write_summary(const Case& c, const MarcherSummary& s, double wall, long rows,
                   const RunNotes& notes, const std::filesystem::path& dir,
                   const std::string& liners = "") {
  AtomicFile file(dir / "summary.json");
  {
    std::ostream& out = file.stream();
    out << "{\n"
        << "  \"status\": " << json_string(s.status) << ",\n"
        << "  \"message\": " << json_string(s.message) << ",\n"
        << "  \"wall_time_s\": " << json_number(wall) << ",\n"
        << "  \"steps\": " << s.steps << ",\n"
        << "  \"rejected_steps\": " << s.rejected_steps << ",\n"
        << "  \"newton_iterations\": " << s.newton_iterations << ",\n"
        << "  \"factorizations\": " << s.factorizations << ",\n"
        << "  \"contact_events\": " << s.contact_events << ",\n"
        << "  \"contact_events_per_point\": " << contact_counts_json(c, s) << ",\n"
        // Located discontinuities (casing edges, table corners, schedule corners)
        // the marcher landed a step on and restarted at.
        << "  \"discontinuities\": " << s.discontinuities << ",\n"
        << "  \"t_end\": " << json_number(s.t_end) << ",\n"
        << "  \"duration\": " << json_number(c.duration) << ",\n"
        // The step control the run used ([timedomain] keys, defaults filled in).
        << "  \"error_control\": {\"adaptive\": " << (c.timedomain.adaptive ? "true" : "false")
        << ", \"tolerance\": " << json_number(c.timedomain.tolerance)
        << ", \"error_time\": " << json_number(c.timedomain.error_time)
        << ", \"dt_max\": " << json_number(c.timedomain.dt_max)
        << ", \"locate_discontinuities\": "
        << (c.timedomain.locate_discontinuities ? "true" : "false") << "},\n"
        << "  \"history_rows\": " << rows << ",\n"
        << speed_fields(*c.schedule)
        << "  \"notes\": " << notes.json() << ",\n"
        << "  \"title\": " << json_string(c.title) << ",\n"
        << "  \"case_file\": "
        << json_string(std::filesystem::absolute(c.file).lexically_normal().string()) << ",\n"
        << "  \"program\": \"rubtm\",\n"
        << "  \"version\": " << json_string(version_string()) << liners << "\n"
        << "}\n";
  }
  file.commit();
}

// One progress line on the terminal, refreshed at most 5 times a second.
class Progress {
 public:
  Progress(bool on, double duration) : on_(on), duration_(duration), start_(Clock::now()) {}
  void update(double t, long steps) {
    if (!on_) return;
    const double wall = seconds_since(start_);
    if (wall - last_ < 0.2) return;
    last_ = wall;
    const double rate = steps / std::max(wall, 1e-9);
    const double left = t > 0.0 ? wall * (duration_ - t) / t : 0.0;
    std::printf("\r  t = %.6g s of %.6g s (%5.1f %%), %.0f steps/s, about %.0f s left   ", t,
                duration_, 100.0 * t / duration_, rate, left);
    std::fflush(stdout);
    shown_ = true;
  }
  void finish() {
    if (shown_) std::printf("\n");
  }

 private:
  bool on_;
  double duration_;
  Clock::time_point start_;
  double last_ = -1.0;
  bool shown_ = false;
};

}  // namespace

TransientJobResult run_transient_job(const Case& c, const TransientJobOptions& options) {
  const auto t_start = Clock::now();
  if (!(c.duration > 0.0))
    throw InputError(c.file.string() + ": [timedomain] duration: required (> 0) for rubtm");
  const std::filesystem::path dir = c.output.dir;
  const OutputLock lock(dir, "rubtm");
  if (!lock.note().empty())
    std::cerr << "rubtm: note: " << dir.string() << ": " << lock.note() << "\n";

  Marcher marcher(*c.model, c.all_elements(), *c.schedule, c.timedomain);
  detail::HistoryWriter history(c, dir / "history.csv");
  detail::ContactsWriter contacts(c, dir / "contacts.csv");
  detail::WearWriter wear(c, dir / "wear.csv");
  const detail::BladeHistoryWriter blade_history(c, dir / "blade_history.csv");

  double wall_before = 0.0;
  if (options.restart) {
    const std::filesystem::path file = dir / "checkpoint.bin";
    const Checkpoint ck = read_checkpoint(file);
    try {
      marcher.restore(ck.state);
    } catch (const InputError& e) {
      throw InputError(file.string() + ": " + e.what());
    }
    if (!(marcher.time() >= 0.0 && marcher.time() <= c.duration))
      throw InputError(file.string() + ": its time " + std::to_string(marcher.time()) +
                       " s lies outside the run");
    history.resume(ck.next_row, ck.bytes);
    contacts.resume(dir / "contacts.state", marcher.time());
    wear.resume(marcher.time());
    wall_before = ck.wall;
  } else {
    Eigen::VectorXd q0 = c.q0, v0 = c.v0;
    if (!options.seed.empty()) {
      const HarmonicPoint point = read_point_file(options.seed);
      seed_state(point, c.model->dofs(), options.seed, &q0, &v0);
      const double omega0 = c.schedule->at(0.0).omega;
      if (std::abs(omega0 - point.omega) > 1e-9 * std::max(1.0, std::abs(point.omega)))
        std::cerr << "rubtm: warning: the seed point is at omega = " << point.omega
                  << " rad/s but the case's speed at t = 0 is " << omega0 << " rad/s\n";
    }
    std::filesystem::remove(dir / "checkpoint.bin");
    std::filesystem::remove(dir / "contacts.state");
    write_resolved_case(c, dir);
    marcher.set_state(0.0, q0, v0);
    history.start(q0, v0, marcher);
    contacts.start(q0, v0, marcher);
    wear.start(marcher);
    // A checkpoint at t = 0 too, so that a run killed before its first one restarts.
    Checkpoint ck;
    ck.bytes = history.flush();
    ck.next_row = history.next_row();
    ck.state = marcher.save();
    contacts.checkpoint(dir / "contacts.state", marcher.time());
    write_checkpoint(dir, ck);
  }

  MarcherSummary summary;
  summary.t_end = marcher.time();
  MarcherSummary running;
  running.status = "running";
  running.message = "the run is in progress";
  running.t_end = marcher.time();
  RunNotes notes("rubtm", options.quiet, c.notes);
  if (!c.timedomain.locate_discontinuities)
    notes.add("locate_discontinuities = false: the jumps of casing profiles, tables and the "
              "speed schedule are not located; a step across one smears it, by an amount "
              "that depends on dt_max");
  notes.print_new(std::cerr);
  write_summary(c, running, wall_before, history.rows_written(), notes, dir);

  Progress progress(options.progress && !options.quiet, c.duration);
  long steps_here = 0;
  const Marcher::StepObserver observer = [&](const MarchPoint& from, const MarchPoint& to) {
    history.on_step(from, to, marcher);
    contacts.on_step(from, to, marcher);
    wear.on_step(to.instant.t, marcher);
    ++steps_here;
    progress.update(to.instant.t, steps_here);
    if (options.on_step) options.on_step(to.instant.t);
  };

  // March in chunks of checkpoint_interval so that an uninterrupted run and a
  // restarted one take the same steps; a checkpoint after each chunk.
  const double every = c.output.checkpoint_interval;
  const double eps = 1e-12 * std::max(1.0, c.duration);
  while (marcher.time() < c.duration - eps) {
    const double k = std::floor(marcher.time() / every + 1e-9) + 1.0;
    const double t_next = std::min(c.duration, k * every);
    summary = marcher.advance_to(t_next, observer, options.stop);
    Checkpoint ck;
    ck.bytes = history.flush();
    ck.next_row = history.next_row();
    ck.wall = wall_before + seconds_since(t_start);
    if (summary.status == "ok" || summary.status == "interrupted") {
      wear.write(marcher.time(), marcher, false);
      blade_history.write(marcher.time(), marcher);
      ck.state = marcher.save();
      contacts.checkpoint(dir / "contacts.state", marcher.time());
      write_checkpoint(dir, ck);
    }
    if (!summary.ok()) break;
    if (options.stop && options.stop->load()) {
      summary.status = "interrupted";
      summary.message = "stopped at t = " + std::to_string(marcher.time()) + " s";
      break;
    }
  }
  if (summary.steps == 0 && marcher.time() >= c.duration - eps)
    summary = marcher.advance_to(marcher.time(), observer, options.stop);  // the counters so far
  progress.finish();
  history.flush();
  contacts.finish();
  summary.t_end = marcher.time();
  const double wall = wall_before + seconds_since(t_start);
  summary.wall_time_s = wall;
  if (summary.ok() && !c.output.fft_channels.empty())
    write_fft_file(dir / "history.csv", dir / "fft.csv", c.output.fft_channels,
                   c.output.fft_start, c.output.fft_end > 0.0 ? c.output.fft_end : c.duration,
                   c.output.fft_window == "hann");
  wear.write(marcher.time(), marcher, true);
  blade_history.write(marcher.time(), marcher);
  notes.print_new(std::cerr);
  write_summary(c, summary, wall, history.rows_written(), notes, dir, wear.summary_json(marcher));

  TransientJobResult result;
  result.summary = summary;
  result.exit_code = summary.ok() ? 0 : summary.status == "interrupted" ? 130 : 1;
  // results.h5 once the run has ended (an interrupted run keeps its CSVs for the
  // restart); "only" removes the CSVs of a run that finished.
  if (c.output.hdf5 != "none" && result.exit_code != 130)
    write_results_h5(dir, c.output.hdf5 == "only" && summary.ok());
  return result;
}

}  // namespace rub
