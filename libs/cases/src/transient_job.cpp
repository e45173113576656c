#include "rub/cases/transient_job.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>

#include "history_writer.hpp"
#include "json.hpp"
#include "rub/cases/fft.hpp"
#include "rub/cases/point_file.hpp"
#include "rub/cases/version.hpp"
#include "rub/model/error.hpp"

namespace rub {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

using detail::json_number;
using detail::json_string;

void write_summary(const Case& c, const MarcherSummary& s, double wall, long rows,
                   const std::filesystem::path& dir) {
  const std::filesystem::path tmp = dir / "summary.json.tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << "{\n"
        << "  \"status\": " << json_string(s.status) << ",\n"
        << "  \"message\": " << json_string(s.message) << ",\n"
        << "  \"wall_time_s\": " << json_number(wall) << ",\n"
        << "  \"steps\": " << s.steps << ",\n"
        << "  \"rejected_steps\": " << s.rejected_steps << ",\n"
        << "  \"newton_iterations\": " << s.newton_iterations << ",\n"
        << "  \"factorizations\": " << s.factorizations << ",\n"
        << "  \"contact_events\": " << s.contact_events << ",\n"
        << "  \"t_end\": " << json_number(s.t_end) << ",\n"
        << "  \"duration\": " << json_number(c.duration) << ",\n"
        << "  \"history_rows\": " << rows << ",\n"
        << "  \"title\": " << json_string(c.title) << ",\n"
        << "  \"case_file\": "
        << json_string(std::filesystem::absolute(c.file).lexically_normal().string()) << ",\n"
        << "  \"program\": \"rubtm\",\n"
        << "  \"version\": " << json_string(version_string()) << "\n"
        << "}\n";
    if (!out) throw InputError((dir / "summary.json").string() + ": cannot write");
  }
  std::filesystem::rename(tmp, dir / "summary.json");
}

// checkpoint.bin: magic, the writer's position, the wall time so far, the marcher state.
constexpr char kMagic[8] = {'R', 'U', 'B', 'C', 'K', 'P', '0', '1'};

struct Checkpoint {
  long next_row = 0;
  long bytes = 0;
  double wall = 0.0;
  std::vector<double> state;
};

void write_checkpoint(const std::filesystem::path& dir, const Checkpoint& ck) {
  const std::filesystem::path tmp = dir / "checkpoint.bin.tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    const int64_t header[3] = {ck.next_row, ck.bytes, static_cast<int64_t>(ck.state.size())};
    out.write(kMagic, sizeof(kMagic));
    out.write(reinterpret_cast<const char*>(header), sizeof(header));
    out.write(reinterpret_cast<const char*>(&ck.wall), sizeof(double));
    out.write(reinterpret_cast<const char*>(ck.state.data()),
              static_cast<std::streamsize>(ck.state.size() * sizeof(double)));
    if (!out) throw InputError(tmp.string() + ": cannot write the checkpoint");
  }
  std::filesystem::rename(tmp, dir / "checkpoint.bin");
}

Checkpoint read_checkpoint(const std::filesystem::path& dir) {
  const std::filesystem::path p = dir / "checkpoint.bin";
  std::ifstream in(p, std::ios::binary);
  if (!in) throw InputError(p.string() + ": no checkpoint to restart from");
  char magic[8];
  int64_t header[3];
  Checkpoint ck;
  in.read(magic, sizeof(magic));
  in.read(reinterpret_cast<char*>(header), sizeof(header));
  in.read(reinterpret_cast<char*>(&ck.wall), sizeof(double));
  if (!in || std::memcmp(magic, kMagic, sizeof(kMagic)) != 0 || header[2] < 0 ||
      header[2] > (int64_t(1) << 34))
    throw InputError(p.string() + ": not a rubtm checkpoint");
  ck.next_row = header[0];
  ck.bytes = header[1];
  ck.state.resize(static_cast<size_t>(header[2]));
  in.read(reinterpret_cast<char*>(ck.state.data()),
          static_cast<std::streamsize>(ck.state.size() * sizeof(double)));
  if (!in) throw InputError(p.string() + ": truncated checkpoint");
  return ck;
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
  std::filesystem::create_directories(dir);

  Marcher marcher(*c.model, c.all_elements(), *c.schedule, c.timedomain);
  detail::HistoryWriter history(c, dir / "history.csv");

  double wall_before = 0.0;
  if (options.restart) {
    const Checkpoint ck = read_checkpoint(dir);
    marcher.restore(ck.state);
    history.resume(ck.next_row, ck.bytes);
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
    write_resolved_case(c, dir);
    marcher.set_state(0.0, q0, v0);
    history.start(q0, v0, marcher);
  }

  MarcherSummary summary;
  summary.t_end = marcher.time();
  MarcherSummary running;
  running.status = "running";
  running.message = "the run is in progress";
  running.t_end = marcher.time();
  write_summary(c, running, wall_before, history.rows_written(), dir);

  Progress progress(options.progress && !options.quiet, c.duration);
  long steps_here = 0;
  const Marcher::StepObserver observer = [&](const MarchPoint& from, const MarchPoint& to) {
    history.on_step(from, to, marcher);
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
      ck.state = marcher.save();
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
  summary.t_end = marcher.time();
  const double wall = wall_before + seconds_since(t_start);
  summary.wall_time_s = wall;
  if (summary.ok() && !c.output.fft_channels.empty())
    write_fft_file(dir / "history.csv", dir / "fft.csv", c.output.fft_channels,
                   c.output.fft_start, c.output.fft_end > 0.0 ? c.output.fft_end : c.duration,
                   c.output.fft_window == "hann");
  write_summary(c, summary, wall, history.rows_written(), dir);

  TransientJobResult result;
  result.summary = summary;
  result.exit_code = summary.ok() ? 0 : summary.status == "interrupted" ? 130 : 1;
  return result;
}

}  // namespace rub
