// Benchmark of the time marcher on a case of the paper's size and shape (the
// twelve-blade rotor and casing ramp of Figs 9-12: a 102-DOF model, a 5 s speed
// ramp over ~270 revolutions, ~6 minutes on a 2.2 GHz PC):
//   model     data/models/paper_rotor: a 13-node beam shaft with a disk and a
//             24-node flexible casing ring, 100 DOFs (generate_paper_rotor.cpp)
//   elements  Rayleigh damping, the disk's gyroscopic couple, an unbalance, and an
//             annular snub of 12 virtual blades against the flexible ring with a
//             casing ramp (a local incursion) and Coulomb friction
//   speed     a ramp 40 -> 68 Hz over 5 s (270 revolutions), through the rotor's
//             first critical speed
// Runs a tight-tolerance reference, then the benchmark settings with the
// condensed Newton and again with the full Newton (complete tangent factorised
// every iteration); prints wall and processor time, steps, rejections, Newton
// iterations per step, factorisations, the ratios, and the responses' deviation
// from the reference.
// Then the annular snub's Jacobians: the condensed Newton with the element's
// sparse triplets (the default) against its dense evaluate()
// (MarcherOptions::sparse_jacobians = false), per-step cost and ratio, on the
// paper case and on a variant with a finer casing ring (the same rotor, a
// ring of kFineRingNodes nodes on springs built here, over a shorter stretch).
// Never asserts timings; exits non-zero only when a run fails, the benchmark
// run's peak response is more than 5 % off the reference, or sparse and dense
// Jacobians take different numbers of steps.
// Usage: bench_marcher [duration_s]   (default 5; BENCH_SKIP_FULL=1 skips the full Newton run)

#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "rub/elements/annular_snub.hpp"
#include "rub/elements/damping.hpp"
#include "rub/elements/gyroscopic.hpp"
#include "rub/elements/loads.hpp"
#include "rub/elements/schedule.hpp"
#include "rub/model/dof_map.hpp"
#include "rub/model/modal.hpp"
#include "rub/model/model_files.hpp"
#include "rub/timedomain/marcher.hpp"
#include "bench_marcher_blades_model.hpp"

using namespace rub;
using std::numbers::pi;

namespace {

constexpr int kFineRingNodes = 240;  // casing ring nodes of the fine-ring variant
constexpr double kFineDuration = 0.5;  // s simulated at most in the fine-ring variant

Index dof(const LinearModel& m, const std::string& label) {
  const auto i = m.dofs().find(label);
  if (!i) {
    std::fprintf(stderr, "bench_marcher: no DOF %s in the model\n", label.c_str());
    std::exit(2);
  }
  return *i;
}

struct Run {
  MarcherSummary summary;
  double peak_disk = 0.0;      // largest |disk radial displacement|, m
  double peak_casing = 0.0;    // largest casing node radial displacement, m
  std::vector<double> disk_x;  // disk.x sampled every 10 ms
  double cpu_s = 0.0;          // processor time of the run (the machine may be shared)
};

using bench::ring_node;

Run run(const LinearModel& model, const std::vector<const Element*>& elements,
        const SpeedSchedule& schedule, const MarcherOptions& options, double duration,
        int ring_nodes = 24) {
  Marcher marcher(model, elements, schedule, options);
  marcher.set_state(0.0, Eigen::VectorXd::Zero(model.size()), Eigen::VectorXd::Zero(model.size()));
  const Index dx = dof(model, "disk.x"), dy = dof(model, "disk.y");
  const Index c0 = dof(model, ring_node(1, ring_nodes) + ".x");
  Run r;
  double next_sample = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  r.summary = marcher.advance_to(duration, [&](const MarchPoint& from, const MarchPoint& to) {
    const Eigen::VectorXd& q = *to.q;
    r.peak_disk = std::max(r.peak_disk, std::hypot(q[dx], q[dy]));
    for (Index i = 0; i < ring_nodes; ++i)
      r.peak_casing = std::max(r.peak_casing, std::hypot(q[c0 + 2 * i], q[c0 + 2 * i + 1]));
    // Linear interpolation within the step at the sampling instants.
    while (next_sample <= to.instant.t) {
      const double s = (next_sample - from.instant.t) / (to.instant.t - from.instant.t);
      r.disk_x.push_back((1.0 - s) * (*from.q)[dx] + s * q[dx]);
      next_sample += 0.01;
    }
  });
  r.summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.cpu_s = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  return r;
}

// The case's elements on a model with the paper's rotor labels and a casing
// ring of `ring_nodes` evenly spaced nodes.
struct Elements {
  std::vector<std::unique_ptr<Element>> owned;
  std::vector<const Element*> all;
};

Elements make_elements(const LinearModel& model, int ring_nodes) {
  Elements out;
  out.owned.push_back(make_rayleigh_damping({.alpha = 2.0, .beta = 2.0e-5}, model));
  out.owned.push_back(make_gyroscopic(
      {.dof_rx = dof(model, "disk.rx"), .dof_ry = dof(model, "disk.ry"), .polar_inertia = 0.6}));
  out.owned.push_back(make_unbalance(
      {.dof_x = dof(model, "disk.x"), .dof_y = dof(model, "disk.y"), .me = 2.0e-4}));
  AnnularSnubParams snub;
  snub.rotor_x = dof(model, "disk.x");
  snub.rotor_y = dof(model, "disk.y");
  snub.blades = 12;
  snub.stiffness = 2.0e6;
  snub.clearance = 5.0e-4;
  snub.friction = 0.15;
  CasingProfileParams ramp;
  ramp.kind = ProfileKind::ramp;
  ramp.angle = 0.0;
  ramp.width = 0.35;   // rad: rises over 20 degrees
  ramp.height = 6.0e-4;  // m: 0.1 mm past the clearance at its top
  ramp.fall = 0.05;
  snub.profiles.push_back(ramp);
  for (int i = 0; i < ring_nodes; ++i) {
    const std::string name = ring_node(i + 1, ring_nodes);
    snub.ring_x.push_back(dof(model, name + ".x"));
    snub.ring_y.push_back(dof(model, name + ".y"));
    snub.ring_angles.push_back(2.0 * pi * i / ring_nodes);
  }
  out.owned.push_back(make_annular_snub(snub));
  for (const auto& e : out.owned) out.all.push_back(e.get());
  return out;
}

// Largest difference of disk.x (the 10 ms samples) between two runs, and the peak
// of `scale`'s disk.x it is measured against.
struct Deviation {
  double max = 0.0, peak = 0.0;
  double relative() const { return peak > 0.0 ? max / peak : 0.0; }
};
Deviation deviation(const Run& a, const Run& b, const Run& scale) {
  Deviation d;
  for (size_t i = 0; i < std::min(a.disk_x.size(), b.disk_x.size()); ++i) {
    d.max = std::max(d.max, std::abs(a.disk_x[i] - b.disk_x[i]));
    d.peak = std::max(d.peak, std::abs(scale.disk_x[i]));
  }
  return d;
}

// Sparse against dense Jacobians of the annular snub: per-step cost and ratio.
// False when the two runs did not take the same steps.
bool compare_jacobians(const char* name, const Run& sparse, const Run& dense) {
  const MarcherSummary &s = sparse.summary, &d = dense.summary;
  const double steps = double(std::max(s.steps, 1L));
  std::printf("%s: per step sparse %.1f us (cpu %.1f us), dense %.1f us (cpu %.1f us); ratio "
              "dense / sparse: wall %.2f, cpu %.2f; steps %ld / %ld, Newton iterations %ld / "
              "%ld; disk.x differs by %.1e of its peak\n",
              name, 1e6 * s.wall_time_s / steps, 1e6 * sparse.cpu_s / steps,
              1e6 * d.wall_time_s / steps, 1e6 * dense.cpu_s / steps,
              d.wall_time_s / s.wall_time_s, dense.cpu_s / sparse.cpu_s, s.steps, d.steps,
              s.newton_iterations, d.newton_iterations, deviation(sparse, dense, dense).relative());
  return s.steps == d.steps && s.rejected_steps == d.rejected_steps;
}

void report(const char* name, const Run& r) {
  const MarcherSummary& s = r.summary;
  std::printf("%-17s %-5s wall %7.3f s  cpu %7.3f s  steps %7ld  rejected %6ld  Newton/step %5.2f  "
              "factorisations %7ld  contact events %6ld\n",
              name, s.status.c_str(), s.wall_time_s, r.cpu_s, s.steps, s.rejected_steps,
              s.steps ? double(s.newton_iterations) / double(s.steps) : 0.0, s.factorizations,
              s.contact_events);
  if (!s.message.empty()) std::printf("%-18s %s\n", "", s.message.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  const double duration = argc > 1 ? std::atof(argv[1]) : 5.0;
  const std::string dir = RUB_PAPER_ROTOR_DIR;
  ModelFiles files;
  files.mass = dir + "/M.mtx";
  files.stiffness = dir + "/K.mtx";
  files.dofs = dir + "/dofs.csv";
  const LinearModel model = read_model(files);
  const Modes modes = modal_analysis(model, {});
  std::printf("model: %ld DOFs (%s); natural frequencies (Hz):", long(model.size()), dir.c_str());
  for (int i = 0; i < 8; ++i) std::printf(" %.1f", modes.frequency_hz[i]);
  std::printf(" ... %.0f\n", modes.frequency_hz[model.size() - 1]);

  const Elements paper = make_elements(model, 24);
  const std::vector<const Element*>& elements = paper.all;
  const auto schedule = ramp_speed(2.0 * pi * 40.0, 2.0 * pi * 68.0, 5.0);
  const double revolutions = schedule->at(duration).theta / (2.0 * pi);
  std::printf("case: 12 blades, casing ramp, friction 0.15, speed ramp 40 -> 68 Hz, %.2f s "
              "simulated, %.0f revolutions\n",
              duration, revolutions);

  // Benchmark settings: tolerance 1e-3 on displacement with a 10 micron
  // absolute floor (2 % of the clearance), contact onsets located to 50 us.
  MarcherOptions options;
  options.scheme = Scheme::generalized_alpha;
  options.rho_inf = 0.8;
  options.tolerance = 1e-3;
  options.displacement_scale = 1e-5;
  options.dt_max = 2e-4;
  options.dt_event = 5e-5;
  options.dt_min = 1e-9;
  options.newton_tolerance = 1e-8;
  // The reference: 100 times tighter, contact onsets to 6 us.
  MarcherOptions reference_options = options;
  reference_options.tolerance = 1e-5;
  reference_options.dt_max = 1e-4;
  reference_options.dt_event = 6.25e-6;
  const bool skip_full = std::getenv("BENCH_SKIP_FULL") != nullptr;
  std::printf("options: generalised-alpha rho_inf %.2f, tolerance %.0e (floor %.0e m), dt_max "
              "%.0e s, dt_event %.0e s; reference: tolerance %.0e, dt_max %.0e s, dt_event %.2e s\n",
              options.rho_inf, options.tolerance, options.displacement_scale, options.dt_max,
              options.dt_event, reference_options.tolerance, reference_options.dt_max,
              reference_options.dt_event);

  const Run reference = run(model, elements, *schedule, reference_options, duration);
  report("reference", reference);
  const Run condensed = run(model, elements, *schedule, options, duration);
  report("condensed Newton", condensed);
  MarcherOptions full_options = options;
  full_options.condensed_newton = false;
  const Run full = skip_full ? condensed : run(model, elements, *schedule, full_options, duration);
  if (!skip_full) report("full Newton", full);

  if (!skip_full)
    std::printf("ratio full / condensed: wall time %.1f, cpu time %.1f, factorisations %.0f\n",
                full.summary.wall_time_s / condensed.summary.wall_time_s,
                full.cpu_s / condensed.cpu_s,
                double(full.summary.factorizations) / double(condensed.summary.factorizations));
  // Accuracy: against the reference, disk.x every 10 ms and the peaks.
  std::printf("reference response: peak disk radial %.4e m, peak casing radial %.4e m\n",
              reference.peak_disk, reference.peak_casing);
  for (const auto& [name, r] : {std::pair<const char*, const Run*>{"condensed", &condensed},
                                {"full", &full}}) {
    if (skip_full && r == &full) continue;
    std::printf("%-9s vs reference: peak disk radial %+.2f %%, peak casing radial %+.2f %%, "
                "disk.x (10 ms samples) within %.2f %% of its peak\n",
                name, 100.0 * (r->peak_disk / reference.peak_disk - 1.0),
                100.0 * (r->peak_casing / reference.peak_casing - 1.0), 100.0 * deviation(*r, reference, reference).relative());
  }
  const Deviation cf = deviation(condensed, full, condensed);
  if (!skip_full)
    std::printf("condensed vs full Newton: disk.x (10 ms samples) differs by %.2e m (%.2e of its "
                "peak)\n",
                cf.max, cf.relative());
  std::printf("paper: ~6 minutes for a 102-DOF 5 s run; target here < 1 s on one core\n");

  // The annular snub's Jacobians: triplets (the default, above) against dense.
  MarcherOptions dense_options = options;
  dense_options.sparse_jacobians = false;
  const Run dense = run(model, elements, *schedule, dense_options, duration);
  report("dense Jacobians", dense);
  bool same_steps = compare_jacobians("paper case, 24-node ring (50 snub DOFs)", condensed, dense);
  // A finer casing ring, over the first part of the ramp.
  const LinearModel fine = bench::rotor_with_ring(model, kFineRingNodes);
  const Elements fine_elements = make_elements(fine, kFineRingNodes);
  const double fine_duration = std::min(duration, kFineDuration);
  std::printf("fine ring: %ld DOFs, %d ring nodes (%d snub DOFs), %.2f s simulated\n",
              long(fine.size()), kFineRingNodes, 2 + 2 * kFineRingNodes, fine_duration);
  const Run fine_sparse =
      run(fine, fine_elements.all, *schedule, options, fine_duration, kFineRingNodes);
  report("fine, sparse", fine_sparse);
  const Run fine_dense =
      run(fine, fine_elements.all, *schedule, dense_options, fine_duration, kFineRingNodes);
  report("fine, dense", fine_dense);
  char name[64];
  std::snprintf(name, sizeof name, "fine ring, %d nodes", kFineRingNodes);
  same_steps = compare_jacobians(name, fine_sparse, fine_dense) && same_steps;

  const bool ok = reference.summary.ok() && condensed.summary.ok() && full.summary.ok() &&
                  dense.summary.ok() && fine_sparse.summary.ok() && fine_dense.summary.ok() &&
                  same_steps &&
                  std::abs(condensed.peak_disk - reference.peak_disk) <= 0.05 * reference.peak_disk;
  return ok ? 0 : 1;
}
