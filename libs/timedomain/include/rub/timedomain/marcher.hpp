#pragma once
// Marcher: the adaptive implicit time marcher of rubtm (DESIGN.md, "The time
// marcher"). Generalised-alpha (Chung & Hulbert) with HHT-alpha and Newmark
// average acceleration as parameter choices, for
//   M a + C(omega) v + K(omega) q = sum of element forces,
// where the linear elements (damping, gyroscopics) are folded into C and K, and
// Newton iterates on the DOFs of the non-linear elements only.
//
// Public API used by rubtm (through libs/cases) and by libs/harmonic (for the
// monodromy matrix by shooting). Nothing here knows an element class by name.
//
// How it works (the pieces are in src/):
//  - scheme.hpp: coefficients from rho_inf; element forces and loads are blended
//    as the stiffness forces, (1-af) f(n+1) + af f(n), f(n) the committed force
//    of the last accepted step; elements are evaluated at the step end with
//    Step{instant at t_n, instant at t_{n+1}} (theta from the schedule, exact).
//  - linear_part.hpp: the model and the linear elements' matrices (speed-
//    independent ones folded in exactly; speed-dependent ones, e.g. gyroscopics,
//    and the model's K(omega) held at a reference speed refreshed when omega
//    moves by omega_refresh), S(h) factorised once per step size on the ladder
//    dt_max 2^(-k/2) and cached (LRU) with W = S^-1 B.
//  - condensed_newton.hpp: the exact residual and Newton on the non-linear DOFs
//    only (a small dense solve on the DOFs of the elements in contact), the
//    full state recovered by one product; condensed_newton = false gives the
//    full Newton reference.
//    Elements with the SparseJacobian capability (annular_snub on a ring) give
//    their Jacobians as triplets; sparse_jacobians = false forces their dense
//    evaluate() instead (tests, benchmark).
//  - step_controller.hpp: the local error estimate's norm, contact limits,
//    rejection, halving and growth; fixed steps on a grid when !adaptive.
// Counters in MarcherSummary (steps, rejected_steps, newton_iterations,
// factorizations, contact_events, wall_time_s) accumulate from set_state() and
// are part of save()/restore(). Element histories are committed only on
// accepted steps. With adaptive = false, set_state() restarts the marcher
// cheaply (the factorisations are kept) and the steps land exactly on
// t0 + k dt_max, a step that fails being redone as halves.

#include <Eigen/Core>
#include <atomic>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "rub/elements/element.hpp"
#include "rub/elements/schedule.hpp"
#include "rub/model/linear_model.hpp"

namespace rub {

enum class Scheme { generalized_alpha, hht, newmark };

struct MarcherOptions {
  Scheme scheme = Scheme::generalized_alpha;
  double rho_inf = 0.9;      // spectral radius at infinite frequency, [0, 1]
  // Error tolerance on displacement (relative + absolute; with error_time > 0 the
  // error accumulated over error_time, about the run's global error relative to the
  // peak response; README "Work-precision"). 1e-3: on the issue-13 rub case a
  // history error of 8e-4 at 1.5x the steps of the former per-step default 1e-6,
  // whose error was 3e-3.
  double tolerance = 1e-3;
  double dt_max = 1e-4;      // s
  double dt_min = 1e-10;     // s: below this the run stops with "step collapse"
  double dt_initial = 0.0;   // s; 0: dt_max / 16
  bool adaptive = true;      // false: fixed step dt_max (used for shooting)
  bool condensed_newton = true;  // false: full Newton, a factorisation per iteration (benchmark)
  bool sparse_jacobians = true;  // false: dense Jacobians even from SparseJacobian elements
                                 // (tests, benchmark)
  // Dense models whose linear part does not depend on the speed: the linear part
  // of each step by one product with P = S^-1 [K C E_F] kept with each ladder
  // factorisation (F: the loaded and non-linear DOFs), instead of the residual's
  // products and the triangular solves (the same equations, other round-off;
  // README "Peers"). false: the residual and the solve (tests, benchmark).
  bool linear_propagator = true;
  int max_newton_iterations = 25;
  // Tuning (defaults suit most runs; rubtm binds the ones a case file may set):
  double newton_tolerance = 1e-10;  // Newton converged: |residual_i| <= this * (|q_i| + q_ref)
  double displacement_scale = 0.0;  // m: floor of q_ref in the error weights (0: none)
  // The error estimate e is measured as the root mean square of
  // e_i / (tolerance (|q_i| + q_ref)), as SUNDIALS' WRMS norm, with q_ref the largest
  // of displacement_scale, the peak |q|_inf so far and dt_max^2 |a(t0)|_inf / 2 (the
  // motion the initial acceleration gives over one longest step); with error_time > 0
  // and the rotor turning, also |(K + omega^2 M)^-1 M a(t0)|_inf (at most
  // |a(t0)|_inf / omega(t0)^2) while the rotor turns its first radian;
  // max_norm_error = true: the largest such ratio instead (stricter).
  bool max_norm_error = false;
  // Error per unit step (tolerance proportionality): the step's weighted error is
  // multiplied by error_time / h (not below 1) before it is compared with 1, so that
  // the tolerance bounds the relative error accumulated over error_time seconds of
  // simulated time rather than the error of one step. The accepted steps then follow
  // h^2 ~ tolerance and the global error of a run falls in proportion to the
  // tolerance (a step's local error ~ h^3 adds up over duration / h steps);
  // 0: error per step (the step follows h^3 ~ tolerance and the global error
  // tolerance^(2/3), until dt_max caps the step). Case files default to the run's
  // duration (`error_time = "duration"`: the tolerance bounds the run's global error);
  // 0.1 s is the library's default for a march whose length it does not know. With
  // error_time > 0, steps in which a contact point opens or closes are judged per
  // unit step too (and held to dt_event); a step in which a non-smooth force jumps
  // (force_change) is judged per step. A step with a contact event or a force jump
  // restarts the acceleration at its end (M a = F - L); the weighted error always
  // leaves out the estimate's own round-off (marcher_impl.hpp, error_norm).
  double error_time = 0.1;   // s
  // Discontinuities in time (issue 16 item 6): the times and rotor angles that
  // elements (the Discontinuities capability: casing profiles' sharp edges, table
  // corners) and the schedule (corner_times: a ramp's ends) report; a step that
  // would cross one ends just before it, and the forces and acceleration restart
  // on its far side, so that the result does not depend on where the ladder's
  // steps fall. false: the jumps are left to the event rules below (tests).
  bool locate_discontinuities = true;
  double dt_event = 0.0;     // s: a step in which a contact point opens or closes must
                             // be <= dt_event (0: dt_max / 8)
  double force_change = 0.5;  // within a step > dt_event a non-smooth element's force may
                              // change by at most this fraction of its peak so far (0: off)
  int quiet_steps = 4;        // accepted quiet steps before the step grows (by sqrt 2)
  double omega_refresh = 0.05;  // relative speed change that refreshes the factorised matrices
  int cache_size = 6;           // factorisations kept (least recently used dropped)
  Index dense_limit = 200;      // models up to this size use dense factorisations
  // Condensed Newton: DOFs touched by the contacts above which a correction solves
  // the full sparse tangent instead of the dense condensed system (120: measured
  // with bench_marcher_blades, README; 0: always sparse; benchmarks compare the two).
  Index condensed_sparse_above = 120;
  void validate() const;     // throws InputError naming the [timedomain] key
};

// Contact events of one contact point over the accepted steps (see MarcherSummary).
struct ContactCount {
  size_t element = 0;  // index into the marcher's `elements`
  std::string point;   // ContactPoints::contact_point_name ("blade3"), "contact" for an
                       // element without the capability
  long events = 0;     // openings plus closings
};

struct MarcherSummary {
  // "ok" | "step collapse" | "interrupted" | "element failure" ("diverged" is reserved:
  // a Newton failure halves the step, and at dt_min it is a step collapse).
  std::string status = "ok";
  std::string message;
  long steps = 0;
  long rejected_steps = 0;
  long newton_iterations = 0;
  long factorizations = 0;
  // Accepted steps whose linear part came from the linear propagator
  // (MarcherOptions::linear_propagator), counted by this marcher object since its
  // set_state() or restore() (not kept in checkpoints).
  long propagated_steps = 0;
  // Contact points opening or closing, over accepted steps: every point of an
  // element with the ContactPoints capability (a blade of an annular snub), one
  // point per other non-smooth element. contact_events is their sum.
  long contact_events = 0;
  long discontinuities = 0;  // located discontinuities the marcher restarted at
  std::vector<ContactCount> contact_points;
  double t_end = 0.0;
  double wall_time_s = 0.0;
  bool ok() const { return status == "ok"; }
  std::string brief() const;
};

// One accepted state, handed to observers after each accepted step.
struct MarchPoint {
  Instant instant;
  const Eigen::VectorXd* q;
  const Eigen::VectorXd* v;
  const Eigen::VectorXd* a;
};

class Marcher {
 public:
  // model, elements and schedule must outlive the marcher.
  Marcher(const LinearModel& model, std::vector<const Element*> elements,
          const SpeedSchedule& schedule, MarcherOptions options);
  ~Marcher();

  // Sets the state at time t; element histories restart from initial_history(),
  // counters from zero, and the acceleration is computed from M a = f - C v - K q.
  // An element failing at this state is reported by the next advance_to().
  void set_state(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v);
  // Marches to t_end. `on_step` (may be empty) is called after every accepted
  // step with the state at the step's start and end, for output interpolation;
  // `stop` (may be null) is polled after each step: when set, returns with
  // status "interrupted" at the end of the current step.
  using StepObserver = std::function<void(const MarchPoint& from, const MarchPoint& to)>;
  MarcherSummary advance_to(double t_end, const StepObserver& on_step = {},
                            const std::atomic<bool>* stop = nullptr);

  double time() const;
  const Eigen::VectorXd& q() const;
  const Eigen::VectorXd& v() const;
  const Eigen::VectorXd& a() const;
  // Local displacement error estimate of the last accepted step (zero before
  // the first), e = c h^2 (a_{n+1} - a_n) with the scheme's constant c.
  const Eigen::VectorXd& error_estimate() const;
  // Committed history of element i (index into the constructor's `elements`;
  // null for a history-free element). The pointer is valid until the next
  // advance_to(), set_state() or restore(): commits swap trial and committed.
  const History* history(size_t element) const;

  // Complete marcher state (time, q, v, a, step size, histories, counters) for
  // checkpoints; restore() continues exactly where save() left off. restore()
  // throws InputError ("checkpoint: ...") for a state that is not a checkpoint of
  // a marcher on the same model and elements; the marcher is then unusable until
  // the next set_state().
  std::vector<double> save() const;
  void restore(std::span<const double> state);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rub
