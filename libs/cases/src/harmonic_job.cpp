#include "rub/cases/harmonic_job.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "json.hpp"
#include "rub/cases/output_folder.hpp"
#include "rub/cases/results_h5.hpp"
#include "rub/cases/point_file.hpp"
#include "rub/cases/run_notes.hpp"
#include "rub/cases/version.hpp"
#include "rub/harmonic/continuation.hpp"
#include "rub/harmonic/solution.hpp"
#include "rub/model/error.hpp"

namespace rub {
namespace {

using Clock = std::chrono::steady_clock;
using detail::json_number;
using detail::json_string;

// The frf.csv channels: the case's displacement channels, or every DOF.
std::vector<std::pair<std::string, Index>> frf_channels(const Case& c) {
  std::vector<std::pair<std::string, Index>> out;
  for (const Channel& ch : c.output.channels)
    if (ch.kind == Channel::Kind::displacement) out.emplace_back(ch.label, ch.dof);
  if (out.empty() && c.output.channels.empty())
    for (Index i = 0; i < c.model->size(); ++i) out.emplace_back(c.model->dofs().label(i), i);
  return out;
}

std::string number(double x) {
  std::ostringstream s;
  s << std::setprecision(17) << x;
  return s.str();
}

class FrfWriter {
 public:
  FrfWriter(const Case& c, const std::filesystem::path& dir)
      : channels_(frf_channels(c)), dofs_(c.model->dofs()), points_(c.output.points), dir_(dir) {
    const int H = c.harmonic.harmonics;
    std::ostringstream header;
    header << "omega,stable";
    for (const auto& [label, dof] : channels_) {
      for (int k = 0; k <= H; ++k) header << "," << label << ":h" << k;
      header << "," << label << ":max";
    }
    out_.create(dir / "frf.csv", header.view());
    if (points_) {
      std::filesystem::remove_all(dir / "points");
      std::filesystem::create_directories(dir / "points");
    }
  }

  void add(const Solution& s) {
    ++rows_;
    std::string row = number(s.omega);
    row += s.stable ? ",1" : ",0";
    for (const auto& [label, dof] : channels_) {
      const Eigen::VectorXd h = harmonic_amplitudes(s, dof);
      for (Index k = 0; k < h.size(); ++k) (row += ',') += number(h(k));
      (row += ',') += number(max_abs(s, dof));
    }
    out_.add_row(row);
    out_.flush();
    if (points_) write_point(s);
  }

  long rows() const { return rows_; }

 private:
  void write_point(const Solution& s) {
    HarmonicPoint p;
    p.omega = s.omega;
    p.nu = s.nu;
    p.harmonics = s.harmonics;
    p.stable = s.stable;
    p.index = rows_;
    p.coefficients = s.coefficients;
    p.labels.reserve(static_cast<size_t>(dofs_.size()));
    for (Index i = 0; i < dofs_.size(); ++i) p.labels.push_back(dofs_.label(i));
    char name[32];
    std::snprintf(name, sizeof(name), "%04ld.toml", rows_);
    write_point_file(dir_ / "points" / name, p);
  }

  std::vector<std::pair<std::string, Index>> channels_;
  const DofMap& dofs_;
  bool points_;
  std::filesystem::path dir_;
  RowFile out_;
  long rows_ = 0;
};

// samples: the N used; unknown: points whose stability was not computed
// (stability = "none", or Hill's method above hill_max_size or failed); frf.csv's
// `stable` reads 1 there.
void write_summary(const Case& c, const HarmonicSummary& s, double wall,
                   const std::filesystem::path& dir, int samples, const RunNotes& notes,
                   long unknown = 0) {
  AtomicFile file(dir / "summary.json");
  {
    std::ostream& out = file.stream();
    std::string omegas;
    for (double w : s.turning_point_omegas) omegas += (omegas.empty() ? "" : ", ") + json_number(w);
    out << "{\n"
        << "  \"status\": " << json_string(s.status) << ",\n"
        << "  \"message\": " << json_string(s.message) << ",\n"
        << "  \"wall_time_s\": " << json_number(wall) << ",\n"
        << "  \"points\": " << s.points << ",\n"
        << "  \"stability_unknown_points\": " << unknown << ",\n"
        << "  \"turning_points\": " << s.turning_points << ",\n"
        << "  \"turning_point_omegas\": [" << omegas << "],\n"
        << "  \"corners\": " << s.corners << ",\n"
        << "  \"corrector_iterations\": " << s.corrector_iterations << ",\n"
        << "  \"residual_evaluations\": " << s.residual_evaluations << ",\n"
        << "  \"jacobian_evaluations\": " << s.jacobian_evaluations << ",\n"
        << "  \"aft_time_s\": " << json_number(s.aft_time_s) << ",\n"
        << "  \"linear_time_s\": " << json_number(s.linear_time_s) << ",\n"
        << "  \"stability_time_s\": " << json_number(s.stability_time_s) << ",\n"
        << "  \"reached_end\": " << (s.reached_end ? "true" : "false") << ",\n"
        << "  \"harmonics\": " << c.harmonic.harmonics << ",\n"
        << "  \"samples\": " << samples << ",\n"
        << "  \"notes\": " << notes.json() << ",\n"
        << "  \"title\": " << json_string(c.title) << ",\n"
        << "  \"case\": "
        << json_string(std::filesystem::absolute(c.file).lexically_normal().string()) << ",\n"
        << "  \"version\": " << json_string(version_string()) << "\n"
        << "}\n";
  }
  file.commit();
}

}  // namespace

HarmonicJobResult run_harmonic_job(const Case& c, const HarmonicJobOptions& options) {
  const auto t0 = Clock::now();
  const std::filesystem::path dir = c.output.dir;
  const OutputLock lock(dir, "rubhb");
  if (!lock.note().empty())
    std::cerr << "rubhb: note: " << dir.string() << ": " << lock.note() << "\n";
  write_resolved_case(c, dir);
  FrfWriter frf(c, dir);

  HarmonicSummary running;
  running.status = "running";
  running.message = "the run is in progress";
  const int samples = resolved_samples(c.harmonic, c.all_elements());
  RunNotes notes("rubhb", options.quiet, c.notes);
  notes.print_new(std::cerr);
  write_summary(c, running, 0.0, dir, samples, notes);

  const bool show = options.progress && !options.quiet;
  const double span = c.harmonic.to_omega - c.harmonic.from_omega;
  long unknown = 0;
  const PointCallback on_point = [&](const Solution& s) {
    frf.add(s);
    if (!s.stability_computed) ++unknown;
    if (show) {
      const double done = span != 0.0 ? (s.omega - c.harmonic.from_omega) / span : 1.0;
      std::printf("\rrubhb: point %ld  omega %.6g rad/s (%.1f Hz)  %s  %3.0f%% of the range  ",
                  frf.rows(), s.omega, s.omega / (2 * M_PI),
                  !s.stability_computed ? "        " : s.stable ? "stable  " : "unstable",
                  100.0 * std::clamp(done, 0.0, 1.0));
      std::fflush(stdout);
    }
  };
  HarmonicSummary summary = run_harmonic(*c.model, c.all_elements(), c.harmonic, on_point);
  if (show) std::printf("\n");
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  summary.wall_time_s = wall;
  if (unknown > 0 && c.harmonic.stability != StabilityMethod::none)
    notes.add("the stability of " + std::to_string(unknown) + " of " + std::to_string(frf.rows()) +
              " points was not computed (Hill's method is skipped above [harmonic] "
              "hill_max_size = " + std::to_string(c.harmonic.hill_max_size) +
              " unknowns, or failed; try stability = \"shooting\" or \"both\"); frf.csv reads "
              "stable = 1 there");
  notes.print_new(std::cerr);
  write_summary(c, summary, wall, dir, samples, notes, unknown);

  HarmonicJobResult result;
  result.summary = summary;
  result.exit_code = summary.ok() ? 0 : 1;
  if (c.output.hdf5 != "none") write_results_h5(dir, c.output.hdf5 == "only" && summary.ok());
  return result;
}

}  // namespace rub
