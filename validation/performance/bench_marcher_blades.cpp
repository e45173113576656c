// Benchmark (issue 9's performance point, issue 13 item 7): rubtm's cost per
// step against the number of blades and of contact points in contact.
//   model     the paper rotor (data/models/paper_rotor, 52 DOFs) with a generated
//             casing ring of 24 or 240 nodes (bench_marcher_blades_model.hpp):
//             100 or 532 DOFs
//   elements  Rayleigh damping (alpha 2, beta 2e-5), the disk's gyroscopic
//             couple, an unbalance of 2e-4 kg m at `disk`, and one tip_contact
//             stage at `disk` (x, y, rx, ry) of 12 or 120 rigid blades x 3
//             points (LE/MC/TE, +-2.9 degrees, +-15 mm axially, radius 0.35 m),
//             the exact geometry, friction 0.1 on the sliding velocity,
//             against the flexible ring
//   speed     constant 45 Hz (below the first critical speed, 52 Hz)
// Three operating points, by the casing profile: no contact (no profile, the
// clearance 0.5 mm above the orbit), a few points (a segment narrower than one
// blade pitch reaching 0.1 mm past the clearance: at most one blade's points
// under it), all points (the segment over the whole circle).
// Each run is timed with the thread CPU clock; the tip_contact stage is wrapped
// in a forwarding element that times its calls (evaluate, evaluate_sparse,
// contact_states, step_hint), so the time per step splits into the element and
// the rest (the linear part: factorisations, condensation, recovery; Newton and
// step control). The points in contact are counted after every accepted step
// (mean and largest), outside the timed figures.
// Every configuration runs twice in one process, side by side: the reference (the
// stage's broad phase off (TipContactParams::broad_phase) and the condensed Newton's dense solve at any number of touched
// DOFs: session 4's code paths) and the current code (broad phase on, the default
// sparse threshold); with every point in contact also the sparse tangent forced
// (condensed_sparse_above = 0), which with the reference's dense figures measures
// where the sparse path pays (the default threshold).
// Prints a table and the ratios current / reference, 120 / 12 blades and 240 / 24
// nodes. Never asserts timings; exits 1 only when a run fails, the operating points
// do not give the contacts they are meant to (none / a few / all), or the variants
// of a configuration disagree on the steps taken (they solve the same equations).
// Usage: bench_marcher_blades [revolutions]   (measured, default 1, after a quarter revolution)

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "bench_marcher_blades_model.hpp"
#include "rub/elements/contact_kernel.hpp"
#include "rub/elements/damping.hpp"
#include "rub/elements/gyroscopic.hpp"
#include "rub/elements/schedule.hpp"
#include "rub/elements/tip_contact.hpp"
#include "rub/elements/unbalance.hpp"
#include "rub/model/model_files.hpp"
#include "rub/timedomain/marcher.hpp"

using namespace rub;
using bench::thread_cpu_s;
using std::numbers::pi;

namespace {

// Forwards every call to a TipContact and adds the thread CPU time of the calls
// the marcher makes per step (the element's share of a step).
class TimedStage final : public Element, public SparseJacobian, public ContactPoints {
 public:
  explicit TimedStage(std::unique_ptr<TipContact> inner) : inner_(std::move(inner)) {}
  const TipContact& inner() const { return *inner_; }
  double seconds() const { return seconds_; }
  long calls() const { return calls_; }

  std::span<const Index> dofs() const override { return inner_->dofs(); }
  Traits traits() const override { return inner_->traits(); }
  std::unique_ptr<History> initial_history() const override { return inner_->initial_history(); }
  Status evaluate(const Step& step, ConstVec q, ConstVec v, const History* committed, Vec force,
                  Mat* dfdq, Mat* dfdv, History* trial) const override {
    const Timer t(this);
    return inner_->evaluate(step, q, v, committed, force, dfdq, dfdv, trial);
  }
  Index max_jacobian_entries() const override { return inner_->max_jacobian_entries(); }
  Status evaluate_sparse(const Step& step, ConstVec q, ConstVec v, const History* committed,
                         Vec force, std::vector<Triplet>* dfdq, std::vector<Triplet>* dfdv,
                         History* trial) const override {
    const Timer t(this);
    return inner_->evaluate_sparse(step, q, v, committed, force, dfdq, dfdv, trial);
  }
  std::string describe() const override { return inner_->describe(); }
  int contact_points() const override { return inner_->contact_points(); }
  std::string contact_point_name(int i) const override { return inner_->contact_point_name(i); }
  void contact_states(const Step& step, ConstVec q, ConstVec v, const History* committed,
                      std::span<unsigned char> in_contact) const override {
    const Timer t(this);
    inner_->contact_states(step, q, v, committed, in_contact);
  }
  double step_hint(const Step& step, ConstVec q, ConstVec v,
                   const History* committed) const override {
    const Timer t(this);
    return inner_->step_hint(step, q, v, committed);
  }

 private:
  struct Timer {
    explicit Timer(const TimedStage* s) : stage(s), start(thread_cpu_s()) {}
    ~Timer() {
      stage->seconds_ += thread_cpu_s() - start;
      ++stage->calls_;
    }
    const TimedStage* stage;
    double start;
  };
  std::unique_ptr<TipContact> inner_;
  mutable double seconds_ = 0.0;
  mutable long calls_ = 0;
};

// What runs: the reference (session 4's paths), the current code, and the current
// code with the sparse tangent forced.
enum class Variant { reference, current, sparse };
const char* name(Variant v) {
  return v == Variant::reference ? "ref" : v == Variant::current ? "now" : "sparse";
}

enum class Contact { none, few, all };
const char* name(Contact c) { return c == Contact::none ? "none" : c == Contact::few ? "few" : "all"; }

struct Case {
  std::vector<std::unique_ptr<Element>> owned;
  const TimedStage* stage = nullptr;
  std::vector<const Element*> all;
};

constexpr double kClearance = 5e-4;  // m
constexpr double kRadius = 0.35;     // m, the tip radius of every point

Case make_case(const LinearModel& model, int blades, int ring_nodes, Contact contact,
               bool broad_phase) {
  Case c;
  const auto row = [&model](const std::string& l) { return bench::dof_row(model, l); };
  c.owned.push_back(make_rayleigh_damping({.alpha = 2.0, .beta = 2.0e-5}, model));
  c.owned.push_back(make_gyroscopic(
      {.dof_rx = row("disk.rx"), .dof_ry = row("disk.ry"), .polar_inertia = 0.6}));
  c.owned.push_back(make_unbalance({.dof_x = row("disk.x"), .dof_y = row("disk.y"), .me = 2e-4}));
  TipContactParams p;
  p.blades = blades;
  p.points = {{.name = "LE", .angle = 0.0506, .axial = -0.015, .radius = kRadius},
              {.name = "MC", .angle = 0.0, .axial = 0.0, .radius = kRadius},
              {.name = "TE", .angle = -0.0506, .axial = 0.015, .radius = kRadius}};
  p.clearance = kClearance;
  p.rotor = RotorRows{.x = row("disk.x"), .y = row("disk.y"), .rx = row("disk.rx"),
                      .ry = row("disk.ry")};
  if (contact != Contact::none) {
    // A segment 0.1 mm past the clearance: narrower than one blade pitch (a few
    // points), or the whole circle (every point).
    const double width = contact == Contact::all ? 2 * pi : 0.9 * 2 * pi / blades;
    p.profiles.push_back({.kind = ProfileKind::segment, .angle = 1.0, .width = width,
                          .height = kClearance + 1e-4});
  }
  for (int i = 0; i < ring_nodes; ++i) {
    const std::string node = bench::ring_node(i + 1, ring_nodes);
    p.ring.push_back(NodeRows{.x = row(node + ".x"), .y = row(node + ".y")});
    p.ring_angles.push_back(2 * pi * i / ring_nodes);
  }
  p.law = std::make_shared<PenaltyLaw>(2e6, 0.1);
  p.broad_phase = broad_phase;
  p.friction.slip_velocity = 0.01;
  p.where = "bench_marcher_blades";
  auto stage = std::make_unique<TimedStage>(std::make_unique<TipContact>(p));
  c.stage = stage.get();
  c.owned.push_back(std::move(stage));
  for (const auto& e : c.owned) c.all.push_back(e.get());
  return c;
}

struct Figures {
  int blades = 0, nodes = 0, points = 0;
  Contact contact = Contact::none;
  Variant variant = Variant::reference;
  long dofs = 0, steps = 0, rejected = 0, newton = 0, factorisations = 0, events = 0;
  double mean_in_contact = 0.0;
  int max_in_contact = 0;
  double cpu_s = 0.0, element_s = 0.0;  // the run's thread CPU, the stage's share
  bool ok = false;
  double per_step_us() const { return 1e6 * cpu_s / double(std::max(steps, 1L)); }
  double element_us() const { return 1e6 * element_s / double(std::max(steps, 1L)); }
  double rest_us() const { return per_step_us() - element_us(); }
};

Figures measure(const LinearModel& paper, int blades, int nodes, Contact contact, Variant variant,
                double omega, double warmup, double duration) {
  const LinearModel model = bench::rotor_with_ring(paper, nodes);
  const Case c = make_case(model, blades, nodes, contact, variant != Variant::reference);
  const auto schedule = constant_speed(omega);
  MarcherOptions o;
  o.scheme = Scheme::generalized_alpha;
  o.rho_inf = 0.8;
  o.tolerance = 1e-3;
  o.displacement_scale = 1e-5;
  o.dt_max = 2e-4;
  o.dt_event = 5e-5;
  o.dt_min = 1e-9;
  o.newton_tolerance = 1e-8;
  o.condensed_sparse_above = variant == Variant::reference ? std::numeric_limits<Index>::max()
                             : variant == Variant::sparse  ? 0
                                                           : MarcherOptions{}.condensed_sparse_above;
  Marcher marcher(model, c.all, *schedule, o);
  marcher.set_state(0.0, Eigen::VectorXd::Zero(model.size()), Eigen::VectorXd::Zero(model.size()));

  // Points in contact after every accepted step (not timed).
  const TipContact& tip = c.stage->inner();
  const std::span<const Index> rows = tip.dofs();
  Eigen::VectorXd ql(rows.size()), vl(rows.size());
  std::vector<unsigned char> in(static_cast<size_t>(tip.contact_points()));
  long samples = 0, sum = 0;
  int largest = 0;
  double observer_s = 0.0;
  const auto observe = [&](const MarchPoint& from, const MarchPoint& to) {
    const double t0 = thread_cpu_s();
    for (size_t i = 0; i < rows.size(); ++i) ql[Index(i)] = (*to.q)[rows[i]], vl[Index(i)] = (*to.v)[rows[i]];
    tip.contact_states(Step{from.instant, to.instant}, ql, vl, nullptr, in);
    int n = 0;
    for (unsigned char b : in) n += b;
    sum += n, ++samples, largest = std::max(largest, n);
    observer_s += thread_cpu_s() - t0;
  };
  // A warm-up (the start transient, the first factorisations) not counted.
  const MarcherSummary w = marcher.advance_to(warmup);
  const double element0 = c.stage->seconds();
  const double start = thread_cpu_s();
  MarcherSummary s = marcher.advance_to(warmup + duration, observe);
  Figures f;
  f.cpu_s = thread_cpu_s() - start - observer_s;
  f.element_s = c.stage->seconds() - element0;
  s.steps -= w.steps, s.rejected_steps -= w.rejected_steps;
  s.newton_iterations -= w.newton_iterations, s.factorizations -= w.factorizations;
  s.contact_events -= w.contact_events;
  if (!w.ok()) s = w;
  f.blades = blades, f.nodes = nodes, f.points = tip.contact_points(), f.contact = contact;
  f.variant = variant;
  f.dofs = long(model.size()), f.steps = s.steps, f.rejected = s.rejected_steps;
  f.newton = s.newton_iterations, f.factorisations = s.factorizations, f.events = s.contact_events;
  f.mean_in_contact = samples ? double(sum) / double(samples) : 0.0;
  f.max_in_contact = largest;
  f.ok = s.ok();
  if (!s.ok()) std::printf("run failed: %s\n", s.brief().c_str());
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  const double revolutions = argc > 1 ? std::atof(argv[1]) : 1.0;
  const double omega = 2 * pi * 45.0;
  const double duration = revolutions * 2 * pi / omega;
  const double warmup = 0.25 * 2 * pi / omega;  // a quarter revolution, not measured
  const std::string dir = RUB_PAPER_ROTOR_DIR;
  ModelFiles files;
  files.mass = dir + "/M.mtx";
  files.stiffness = dir + "/K.mtx";
  files.dofs = dir + "/dofs.csv";
  const LinearModel paper = read_model(files);
  std::printf("bench_marcher_blades: tip_contact, 3 points per blade, constant 45 Hz, %.3f s "
              "(%.2f revolutions) measured per run after a quarter revolution; thread CPU time\n"
              "options: generalised-alpha rho_inf 0.8, tolerance 1e-3 (floor 1e-5 m), dt_max "
              "2e-4 s, dt_event 5e-5 s\n",
              duration, revolutions);
  std::printf("%6s %5s %5s %7s %6s %10s %6s %7s %5s %6s %7s %9s %9s %9s %6s\n", "blades",
              "ring", "DOFs", "contact", "run", "in (mean)", "(max)", "steps", "rej", "Newton",
              "events", "us/step", "element", "rest", "elem%");
  std::vector<Figures> all;
  bool ok = true;
  for (int nodes : {24, 240})
    for (int blades : {12, 120})
      for (Contact contact : {Contact::none, Contact::few, Contact::all})
        for (Variant variant : {Variant::reference, Variant::current, Variant::sparse}) {
          if (variant == Variant::sparse && contact != Contact::all) continue;
          const Figures f =
              measure(paper, blades, nodes, contact, variant, omega, warmup, duration);
          std::printf(
              "%6d %5d %5ld %7s %6s %10.2f %6d %7ld %5ld %6.2f %7ld %9.1f %9.1f %9.1f %5.0f%%\n",
              f.blades, f.nodes, f.dofs, name(f.contact), name(f.variant), f.mean_in_contact,
              f.max_in_contact, f.steps, f.rejected,
              f.steps ? double(f.newton) / double(f.steps) : 0.0, f.events, f.per_step_us(),
              f.element_us(), f.rest_us(), 100.0 * f.element_s / f.cpu_s);
          std::fflush(stdout);
          const bool contacts_as_meant =
              f.contact == Contact::none   ? f.max_in_contact == 0
              : f.contact == Contact::few  ? f.max_in_contact > 0 && f.max_in_contact <= 6
                                           : f.max_in_contact == f.points;
          if (!contacts_as_meant)
            std::printf("    the %s operating point did not give the contacts meant\n",
                        name(f.contact));
          // The broad phase is exact: with a few or no contacts (the dense solve in
          // both) the current code takes the reference's steps; with all in contact
          // the sparse tangent's round-off may move a step.
          const bool same = variant != Variant::current || contact == Contact::all ||
                            all.back().steps == f.steps;
          if (!same) std::printf("    the variants took different steps\n");
          ok = ok && f.ok && contacts_as_meant && same;
          all.push_back(f);
        }
  const auto find = [&all](int blades, int nodes, Contact c, Variant v) -> const Figures& {
    for (const Figures& f : all)
      if (f.blades == blades && f.nodes == nodes && f.contact == c && f.variant == v) return f;
    std::exit(1);
  };
  const auto ratio3 = [](const Figures& a, const Figures& b) {
    std::printf("   %6.2f / %5.2f / %5.2f", a.per_step_us() / b.per_step_us(),
                a.element_us() / b.element_us(), a.rest_us() / b.rest_us());
  };
  std::printf("\nratios of the cost per step (total / element / rest), side by side:\n");
  std::printf("%-36s %22s %22s %22s\n", "", "none", "few", "all");
  for (int nodes : {24, 240})
    for (int blades : {12, 120}) {
      std::printf("now / ref, %3d blades, %3d-node ring  ", blades, nodes);
      for (Contact c : {Contact::none, Contact::few, Contact::all})
        ratio3(find(blades, nodes, c, Variant::current), find(blades, nodes, c, Variant::reference));
      std::printf("\n");
    }
  for (Variant v : {Variant::reference, Variant::current})
    for (int nodes : {24, 240}) {
      std::printf("%-3s 120 / 12 blades, %3d-node ring  ", name(v), nodes);
      for (Contact c : {Contact::none, Contact::few, Contact::all})
        ratio3(find(120, nodes, c, v), find(12, nodes, c, v));
      std::printf("\n");
    }
  for (Variant v : {Variant::reference, Variant::current})
    for (int blades : {12, 120}) {
      std::printf("%-3s 240 / 24 nodes, %3d blades       ", name(v), blades);
      for (Contact c : {Contact::none, Contact::few, Contact::all})
        ratio3(find(blades, 240, c, v), find(blades, 24, c, v));
      std::printf("\n");
    }
  std::printf("all in contact, sparse tangent / dense condensed solve (total / element / rest):\n");
  for (int nodes : {24, 240})
    for (int blades : {12, 120}) {
      std::printf("    %3d blades, %3d-node ring         ", blades, nodes);
      ratio3(find(blades, nodes, Contact::all, Variant::sparse),
             find(blades, nodes, Contact::all, Variant::reference));
      std::printf("\n");
    }
  std::printf("factorisations in the measured stretch:");
  for (const Figures& f : all) std::printf(" %ld", f.factorisations);
  std::printf(" (rows of the table in order)\n");
  std::printf("element time per point in contact and step (all in contact, now): ");
  for (int nodes : {24, 240})
    for (int blades : {12, 120}) {
      const Figures& f = find(blades, nodes, Contact::all, Variant::current);
      const double per_eval = f.element_s / double(std::max(f.newton + f.steps, 1L));
      std::printf(" %d/%d %.0f ns", blades, nodes, 1e9 * per_eval / f.mean_in_contact);
    }
  std::printf("  (per evaluation: Newton iterations + steps)\n");
  return ok ? 0 : 1;
}
