// Marcher: state, step loop, commits and checkpoints. The pieces live in
// scheme.*, linear_part.* (matrices, factorisation cache), condensed_newton.*
// (the step's Newton solvers) and step_controller.* (step sizes).

#include "rub/timedomain/marcher.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "condensed_newton.hpp"
#include "contact_tracker.hpp"
#include "linear_part.hpp"
#include "rub/elements/discontinuities.hpp"
#include "rub/model/error.hpp"
#include "scheme.hpp"
#include "step_controller.hpp"

namespace rub {

using detail::ElementSlot;
using detail::SlotKind;

namespace {
// "1.234567e-05" style, enough digits to tell steps apart.
std::string seconds(double t) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", t);
  return b;
}
}  // namespace

struct Marcher::Impl {
  Impl(const LinearModel& m, std::vector<const Element*> elements, const SpeedSchedule& s,
       MarcherOptions o)
      : model(m),
        schedule(s),
        opt(std::move(o)),
        coef(detail::SchemeCoefficients::from(opt.scheme, opt.rho_inf)),
        slots(elements.size()),
        cache(opt.cache_size),
        controller(opt) {
    for (size_t i = 0; i < elements.size(); ++i) {
      RUB_DEMAND(elements[i] != nullptr, "null element given to the marcher");
      slots[i].element = elements[i];
    }
    linear = std::make_unique<detail::LinearPart>(model, slots, opt.dense_limit);
    for (ElementSlot& e : slots) {
      const Index m = e.size();
      e.q.setZero(m);
      e.v.setZero(m);
      e.f.setZero(m);
      e.f_committed.setZero(m);
      if (e.kind == SlotKind::nonlinear && opt.sparse_jacobians)
        e.sparse = dynamic_cast<const SparseJacobian*>(e.element);
      if (e.sparse) {
        // Triplets instead of the dense m x m matrices; reserved so that no
        // evaluation allocates.
        const auto cap = static_cast<size_t>(e.sparse->max_jacobian_entries());
        e.dfdq_t.reserve(cap);
        e.dfdv_t.reserve(cap);
        e.touched.reserve(4 * cap);
        continue;
      }
      e.dfdq.setZero(m, m);
      e.dfdv.setZero(m, m);
      e.jac.setZero(m, m);
    }
    solver = std::make_unique<detail::StepSolver>(*linear, slots);
    contacts = std::make_unique<detail::ContactTracker>(slots);
    mass_ldlt.compute(model.mass());
    RUB_DEMAND(mass_ldlt.info() == Eigen::Success, "the mass matrix is not positive definite");
    const Index n = model.size();
    for (Eigen::VectorXd* x : {&q, &v, &a, &q_prev, &v_prev, &a_prev, &l_c, &f_c, &p_next,
                               &err_vec, &e_trial})
      x->setZero(n);
    g_c.setZero(linear->nb());
    if (opt.locate_discontinuities) {
      for (ElementSlot& e : slots)
        if (const auto* d = dynamic_cast<const Discontinuities*>(e.element))
          d->discontinuities(&jump_times, &jump_angles);
      const std::vector<double> corners = schedule.corner_times();
      jump_times.insert(jump_times.end(), corners.begin(), corners.end());
      std::sort(jump_times.begin(), jump_times.end());
      jump_times.erase(std::unique(jump_times.begin(), jump_times.end()), jump_times.end());
    }
    set_state(0.0, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
  }

  // The separation kept from a located discontinuity: a landing step ends this
  // far before it and the restart evaluates the forces this far after it (small
  // against any step, large against the round-off of t and theta).
  double jump_gap(double at) const { return std::max(1e-10 * opt.dt_max, 1e-13 * std::abs(at)); }

  // The first discontinuity (jump_times, jump_angles met by the schedule's theta)
  // in (from.t, to.t], later than `passed`; +infinity when none.
  double next_jump(const Instant& from, const Instant& to) const {
    double first = std::numeric_limits<double>::infinity();
    const double lo = std::max(from.t, passed);
    if (lo >= to.t) return first;
    const auto it = std::upper_bound(jump_times.begin(), jump_times.end(), lo);
    if (it != jump_times.end() && *it <= to.t) first = *it;
    if (jump_angles.empty()) return first;
    // Angle marks met in (lo, to.t]: from the instant at lo (past a mark just restarted at).
    const Instant start = lo > from.t ? schedule.at(lo) : from;
    constexpr double kTwoPi = 2.0 * std::numbers::pi;
    const AngleMark* best = nullptr;
    double best_target = 0.0, best_guess = first;
    for (const AngleMark& m : jump_angles) {
      const double p0 = start.theta - m.speed * start.t - m.angle;
      const double p1 = to.theta - m.speed * to.t - m.angle;
      const double k0 = std::floor(p0 / kTwoPi), k1 = std::floor(p1 / kTwoPi);
      if (k0 == k1 || p1 == p0) continue;
      const double target = kTwoPi * (p1 > p0 ? k0 + 1.0 : k0);  // theta - speed t - angle
      const double guess = start.t + (to.t - start.t) * (target - p0) / (p1 - p0);
      if (guess < best_guess) best = &m, best_target = target, best_guess = guess;
    }
    if (best) {
      // Newton on psi(t) = theta(t) - speed t - angle - target, kept in [from.t, to.t].
      double a = start.t, b = to.t, t = best_guess;
      const double sign = to.theta - best->speed * to.t > start.theta - best->speed * start.t ? 1.0 : -1.0;
      for (int i = 0; i < 60; ++i) {
        const Instant at = schedule.at(t);
        const double psi = at.theta - best->speed * t - best->angle - best_target;
        if (sign * psi < 0.0) a = t; else b = t;
        const double slope = at.omega - best->speed;
        double next = slope != 0.0 ? t - psi / slope : 0.5 * (a + b);
        if (!(next > a && next < b)) next = 0.5 * (a + b);
        if (std::abs(next - t) <= 1e-15 * std::max(1.0, std::abs(t)) || b - a <= 0.0) {
          t = next;
          break;
        }
        t = next;
      }
      if (t > passed && t < first) first = t;
    }
    return first;
  }

  // Restarts the committed forces and the acceleration at a located
  // discontinuity: the forces on its far side (evaluated at `right`) with the
  // state q, v unchanged, M a = F - L again, as at set_state(). The step that
  // follows then integrates the new force law from its start.
  Status restart_at(const Instant& right, std::string* message) {
    const Step step{right, right};
    const auto& b = linear->b_dofs();
    Eigen::VectorXd z(linear->nb()), vb(linear->nb());
    for (Index i = 0; i < linear->nb(); ++i) {
      z[i] = q[b[static_cast<size_t>(i)]];
      vb[i] = v[b[static_cast<size_t>(i)]];
    }
    Status st = loads(step, p_next, message);
    if (st == Status::ok) st = solver->evaluate_b(step, z, vb, true, 0.0, g_c, message);
    if (st != Status::ok) return st;
    element_forces(p_next, f_c);
    linear->constant_force(q, v, right.omega, l_c);
    a = mass_ldlt.solve(f_c - l_c);
    for (ElementSlot& e : slots) {
      if (e.kind == SlotKind::folded || e.kind == SlotKind::refreshed) continue;
      e.f_committed = e.f;
      e.active_committed = e.active;
      e.peak_force = std::max(e.peak_force, e.f.lpNorm<Eigen::Infinity>());
    }
    contacts->judge(step);
    contacts->commit(true);
    controller.set_hint(contacts->step_hint(step));
    ++restarts;
    return Status::ok;
  }

  void reset_histories() {
    for (ElementSlot& e : slots) {
      e.committed = e.element->initial_history();
      e.trial = e.committed ? e.committed->clone() : nullptr;
    }
  }

  // Loads at step.to into p (global).
  Status loads(const Step& step, Eigen::VectorXd& p, std::string* message) {
    p.setZero();
    for (ElementSlot& e : slots) {
      if (e.kind != SlotKind::load) continue;
      e.q.setZero();
      e.v.setZero();
      const Status st = e.element->evaluate(step, e.q, e.v, e.committed.get(), e.f, nullptr,
                                            nullptr, e.trial.get());
      if (st != Status::ok || !e.f.allFinite()) {
        *message = slot_trouble(e, st);
        return st == Status::fatal ? Status::fatal : Status::retry;
      }
      for (Index i = 0; i < e.size(); ++i) p[e.dofs[static_cast<size_t>(i)]] += e.f[i];
    }
    return Status::ok;
  }

  // F = loads + the element forces (slots' f) on their DOFs.
  void element_forces(const Eigen::VectorXd& p, Eigen::VectorXd& f) const {
    f = p;
    for (const ElementSlot& e : slots)
      if (e.kind == SlotKind::nonlinear || e.kind == SlotKind::speed_linear)
        for (Index i = 0; i < e.size(); ++i) f[e.dofs[static_cast<size_t>(i)]] += e.f[i];
  }

  void set_state(double t0, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0) {
    const Index n = model.size();
    RUB_DEMAND(q0.size() == n && v0.size() == n, "set_state: state size differs from the model");
    t = t0;
    passed = -std::numeric_limits<double>::infinity();
    restarts = 0;
    instant = schedule.at(t0);
    q = q0;
    v = v0;
    reset_histories();
    err_vec.setZero(n);
    steps = rejected = newton = factorizations = 0;
    contacts->reset_counts();
    wall = 0.0;
    init_status = Status::ok;
    init_message.clear();
    controller.reset(t0);
    if (linear->needs_refresh(instant.omega, opt.omega_refresh)) refresh(instant.omega);
    // Forces at the initial state (histories as initialised), then M a0 = F - L.
    const Step step{instant, instant};
    const auto& b = linear->b_dofs();
    Eigen::VectorXd z(linear->nb()), vb(linear->nb());
    for (Index i = 0; i < linear->nb(); ++i) {
      z[i] = q[b[static_cast<size_t>(i)]];
      vb[i] = v[b[static_cast<size_t>(i)]];
    }
    Status st = loads(step, p_next, &init_message);
    if (st == Status::ok) st = solver->evaluate_b(step, z, vb, true, 0.0, g_c, &init_message);
    if (st != Status::ok) {
      init_status = st;
      a.setZero();
      return;
    }
    element_forces(p_next, f_c);
    linear->constant_force(q, v, instant.omega, l_c);
    a = mass_ldlt.solve(f_c - l_c);
    for (ElementSlot& e : slots) {
      e.f_committed = e.f;
      e.active_committed = e.active;
      e.peak_force = e.f.lpNorm<Eigen::Infinity>();
    }
    contacts->judge(step);
    contacts->commit(false);
    controller.set_hint(contacts->step_hint(step));
    // The error weights' floor starts at the displacement the initial
    // acceleration gives over one longest step, so that a start from rest under
    // suddenly applied forces is not measured against zero.
    // In the error weights (not Newton's), with the rotor turning, the floor is at least the motion that acceleration
    // gives over a radian of the turn, |a| / omega^2 (the size of a response forced
    // at the speed): a run from rest at a tight tolerance with the error per unit
    // step (error_time) is otherwise measured against a vanishing motion, and its
    // first steps collapse.
    const double a0 = a.lpNorm<Eigen::Infinity>(), w0 = std::abs(instant.omega);
    peak_q = std::max(q.lpNorm<Eigen::Infinity>(), 0.5 * opt.dt_max * opt.dt_max * a0);
    error_floor = w0 > 0.0 && opt.error_time > 0.0 ? a0 / (w0 * w0) : 0.0;
  }

  void refresh(double omega) {
    linear->set_reference(omega, slots);
    cache.clear();
  }

  MarcherSummary summary(const std::string& status, const std::string& message) const {
    MarcherSummary s;
    s.status = status;
    s.message = message;
    s.steps = steps;
    s.rejected_steps = rejected;
    s.newton_iterations = newton;
    s.factorizations = factorizations;
    contacts->counts(&s.contact_points);
    s.contact_events = contacts->total_events();
    s.discontinuities = restarts;
    s.t_end = t;
    s.wall_time_s = wall;
    return s;
  }

  // The weighted norm of the error estimate e at the step end x: the
  // root-mean-square (or with max_norm_error the largest) of
  // e_i / (tolerance (|x_i| + q_ref)).
  double error_norm(const Eigen::VectorXd& e, const Eigen::VectorXd& x, double qref) const {
    double sum = 0.0, largest = 0.0;
    for (Index i = 0; i < x.size(); ++i) {
      const double r = std::abs(e[i]) / std::max(opt.tolerance * (std::abs(x[i]) + qref), 1e-300);
      sum += r * r;
      largest = std::max(largest, r);
    }
    return opt.max_norm_error ? largest : std::sqrt(sum / static_cast<double>(x.size()));
  }

  MarcherSummary advance_to(double t_end, const StepObserver& on_step,
                            const std::atomic<bool>* stop);
  // Commits the solved step; factor: the factorisation it used (null: full Newton),
  // input: the step's input.
  void accept(const Step& step, double t_next, bool quiet,
              const Eigen::VectorXd& q1, const Eigen::VectorXd& v1, const Eigen::VectorXd& a1,
              const detail::Factorization* factor, const detail::StepInput& input);

  const LinearModel& model;
  const SpeedSchedule& schedule;
  MarcherOptions opt;
  detail::SchemeCoefficients coef;
  std::vector<ElementSlot> slots;
  std::unique_ptr<detail::LinearPart> linear;
  std::unique_ptr<detail::StepSolver> solver;
  std::unique_ptr<detail::ContactTracker> contacts;
  detail::FactorCache cache;
  detail::StepController controller;
  Eigen::SimplicialLDLT<SparseMatrix> mass_ldlt;

  double t = 0.0;
  Instant instant;
  Eigen::VectorXd q, v, a, q_prev, v_prev, a_prev;
  Eigen::VectorXd l_c, f_c, g_c, p_next;  // committed L_n, F_n, B-space g; loads at n+1
  Eigen::VectorXd q1, v1, a1, err_vec, e_trial;  // err_vec: estimate of the last accepted step
  double peak_q = 0.0;
  double error_floor = 0.0;  // |a(t0)| / omega(t0)^2: the error weights' floor from the start
  std::vector<double> jump_times;      // located discontinuities (sorted), s
  std::vector<AngleMark> jump_angles;  // ... and rotor-angle marks
  double passed = -std::numeric_limits<double>::infinity();  // restarts done up to here
  long restarts = 0;
  long steps = 0, rejected = 0, newton = 0, factorizations = 0;
  double wall = 0.0;
  Status init_status = Status::ok;
  std::string init_message;
};

void Marcher::Impl::accept(const Step& step, double t_next, bool quiet,
                           const Eigen::VectorXd& qn, const Eigen::VectorXd& vn,
                           const Eigen::VectorXd& an, const detail::Factorization* factor,
                           const detail::StepInput& input) {
  q_prev.swap(q);
  v_prev.swap(v);
  a_prev.swap(a);
  q = qn;
  v = vn;
  a = an;
  for (ElementSlot& e : slots) {
    if (e.kind == SlotKind::folded || e.kind == SlotKind::refreshed) continue;
    if (e.committed && e.trial) std::swap(e.committed, e.trial);
    if (e.kind == SlotKind::load) continue;
    e.f_committed = e.f;
    e.active_committed = e.active;
    e.peak_force = std::max(e.peak_force, e.f.lpNorm<Eigen::Infinity>());
  }
  element_forces(p_next, f_c);
  if (factor)
    solver->linear_force_at_solution(input, *factor, l_c);
  else
    linear->constant_force(q, v, step.to.omega, l_c);
  g_c = solver->g();
  peak_q = std::max(peak_q, q.lpNorm<Eigen::Infinity>());
  ++steps;
  contacts->commit(true);
  controller.on_accept(t_next, quiet);
  controller.set_hint(contacts->step_hint(step));
  t = t_next;
  instant = step.to;
}

MarcherSummary Marcher::Impl::advance_to(double t_end, const StepObserver& on_step,
                                         const std::atomic<bool>* stop) {
  const auto start = std::chrono::steady_clock::now();
  auto finish = [&](const std::string& status, const std::string& message) {
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return summary(status, message);
  };
  if (init_status != Status::ok)
    return finish("element failure", "at the initial state: " + init_message);
  detail::StepInput in;
  in.c = coef;
  in.q = &q;
  in.v = &v;
  in.a = &a;
  in.l_committed = &l_c;
  in.f_committed = &f_c;
  in.p = &p_next;
  in.g_guess = &g_c;
  in.tolerance = opt.newton_tolerance;
  in.max_iterations = opt.max_newton_iterations;
  if (opt.condensed_sparse_above >= 0) in.sparse_above = opt.condensed_sparse_above;
  const double ca_scale = coef.error;
  while (t < t_end) {
    double t_next = t_end;
    double h = controller.propose(t, t_end, &t_next);
    Step step{instant, schedule.at(t_next)};
    // A located discontinuity inside the step: land just before it (the step
    // then ends on its near side), restart on its far side after acceptance.
    double jump = std::numeric_limits<double>::infinity();
    if (!jump_times.empty() || !jump_angles.empty()) {
      jump = next_jump(instant, step.to);
      if (jump <= t_next) {
        const double gap = jump_gap(jump);
        // Already at it (a restored checkpoint), or so close that a step to it would
        // be a sliver whose acceleration is round-off: restart here.
        if (jump - t <= std::max(2.0 * gap, 1e-3 * h)) {
          std::string message;
          if (restart_at(schedule.at(jump + gap), &message) == Status::fatal)
            return finish("element failure", message);
          passed = jump + gap;
          continue;
        }
        t_next = jump - gap;
        h = t_next - t;
        step.to = schedule.at(t_next);
      } else {
        jump = std::numeric_limits<double>::infinity();
      }
    }
    if (linear->needs_refresh(step.to.omega, opt.omega_refresh)) refresh(step.to.omega);
    in.h = h;
    in.step = step;
    in.q_ref = std::max(opt.displacement_scale, peak_q);
    std::string message;
    const Status load_status = loads(step, p_next, &message);
    detail::StepResult r;
    const detail::Factorization* factor = nullptr;
    if (load_status == Status::fatal) return finish("element failure", message);
    if (load_status == Status::retry) {
      r.outcome = detail::StepOutcome::retry;
    } else if (opt.condensed_newton) {
      // A landing step is off the ladder: its factorisation is not kept.
      factor = cache.get(h, coef, *linear, opt.dense_limit, &factorizations, !std::isfinite(jump));
      if (factor) {
        r = solver->solve_condensed(in, *factor);
      } else {
        r.outcome = detail::StepOutcome::no_convergence;
        r.message = "singular effective matrix";
      }
    } else {
      r = solver->solve_full(in, opt.dense_limit);
    }
    newton += r.iterations;
    factorizations += r.factorizations;
    if (r.outcome == detail::StepOutcome::fatal)
      return finish("element failure", r.message + " at t = " + seconds(t));
    if (r.outcome != detail::StepOutcome::converged) {
      ++rejected;
      if (!controller.on_failure())
        return finish("step collapse", "at t = " + seconds(t) + " s: " + r.message +
                                           " with the step at dt_min");
      continue;
    }
    // The step end.
    const Eigen::VectorXd& x = solver->x();
    const double ca = 1.0 / (coef.beta * h * h);
    a1 = ca * (x - solver->qa());
    v1 = v + h * ((1.0 - coef.gamma) * a + coef.gamma * a1);
    const int new_events = contacts->judge(step);
    bool force_jump = false;
    for (const ElementSlot& e : slots) {
      if (e.kind != SlotKind::nonlinear || e.traits.smooth) continue;
      if (opt.force_change > 0.0 && e.peak_force > 0.0 &&
          (e.f - e.f_committed).lpNorm<Eigen::Infinity>() > opt.force_change * e.peak_force)
        force_jump = true;
    }
    bool quiet = new_events == 0;
    if (!opt.adaptive) e_trial = (ca_scale * h * h) * (a1 - a);
    if (opt.adaptive) {
      const double qref =
          std::max({opt.displacement_scale, peak_q, error_floor, x.lpNorm<Eigen::Infinity>()});
      e_trial = (ca_scale * h * h) * (a1 - a);
      // Error per unit step: the local error scaled to error_time of simulated time.
      // Not in a step where a contact point opens or closes or a non-smooth force
      // jumps: there the estimate measures the jump of the contact force inside the
      // step (its error ~ h^2, not h^3), which the event rules (dt_event,
      // force_change) bound by locating the event; scaled per unit step it would
      // drive the step to dt_min at every impact.
      const bool event = new_events > 0 || force_jump;
      const double per_time =
          opt.error_time > 0.0 && !event ? std::max(1.0, opt.error_time / h) : 1.0;
      const double err = per_time * error_norm(e_trial, x, qref);
      using Limit = detail::StepController::Limit;
      bool ok = true;
      Limit why = Limit::error;
      if (!(err <= 1.0)) {
        ok = false;
      } else if (new_events > 0 && !controller.event_allowed(h)) {
        ok = false;
        why = Limit::contact_state;
      } else if (force_jump && !controller.event_allowed(h)) {
        ok = false;
        why = Limit::force_change;
      }
      if (!ok) {
        ++rejected;
        if (!controller.on_rejection(why, std::isfinite(err) ? err : 1e30))
          return finish("step collapse", "at t = " + seconds(t) +
                                             " s the step fell below dt_min = " +
                                             seconds(opt.dt_min) + " s");
        continue;
      }
      quiet = quiet && !force_jump && err <= 1.0 / 16.0;
    }
    q1 = x;
    err_vec.swap(e_trial);
    const Instant from = instant;
    accept(step, t_next, quiet, q1, v1, a1, factor, in);
    if (on_step) on_step(MarchPoint{from, &q_prev, &v_prev, &a_prev}, MarchPoint{instant, &q, &v, &a});
    if (std::isfinite(jump)) {
      const double gap = jump_gap(jump);
      std::string message;
      if (restart_at(schedule.at(jump + gap), &message) == Status::fatal)
        return finish("element failure", message + " at t = " + seconds(jump));
      passed = jump + gap;
    }
    if (stop && stop->load()) return finish("interrupted", "stopped at t = " + seconds(t));
  }
  return finish("ok", "");
}

Marcher::Marcher(const LinearModel& model, std::vector<const Element*> elements,
                 const SpeedSchedule& schedule, MarcherOptions options) {
  options.validate();
  impl_ = std::make_unique<Impl>(model, std::move(elements), schedule, std::move(options));
}

Marcher::~Marcher() = default;

void Marcher::set_state(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  impl_->set_state(t, q, v);
}

MarcherSummary Marcher::advance_to(double t_end, const StepObserver& on_step,
                                   const std::atomic<bool>* stop) {
  return impl_->advance_to(t_end, on_step, stop);
}

double Marcher::time() const { return impl_->t; }
const Eigen::VectorXd& Marcher::error_estimate() const { return impl_->err_vec; }
const Eigen::VectorXd& Marcher::q() const { return impl_->q; }
const Eigen::VectorXd& Marcher::v() const { return impl_->v; }
const Eigen::VectorXd& Marcher::a() const { return impl_->a; }

const History* Marcher::history(size_t element) const {
  RUB_DEMAND(element < impl_->slots.size(), "history: element index out of range");
  return impl_->slots[element].committed.get();
}

namespace {
constexpr double kCheckpointVersion = 3.0;
void put(std::vector<double>& out, const Eigen::VectorXd& x) {
  out.insert(out.end(), x.data(), x.data() + x.size());
}
}  // namespace

std::vector<double> Marcher::save() const {
  const Impl& m = *impl_;
  std::vector<double> out;
  out.push_back(kCheckpointVersion);
  out.push_back(static_cast<double>(m.model.size()));
  out.push_back(static_cast<double>(m.linear->nb()));
  out.push_back(static_cast<double>(m.slots.size()));
  out.insert(out.end(), {m.t, m.instant.t, m.instant.theta, m.instant.omega, m.instant.omega_dot});
  for (const Eigen::VectorXd* x : {&m.q, &m.v, &m.a, &m.l_c, &m.f_c, &m.g_c}) put(out, *x);
  out.insert(out.end(), {m.peak_q, m.linear->omega_ref(), static_cast<double>(m.steps),
                         static_cast<double>(m.rejected), static_cast<double>(m.newton),
                         static_cast<double>(m.factorizations), m.wall, m.error_floor});
  m.controller.save(&out);
  out.push_back(static_cast<double>(m.contacts->size()));
  m.contacts->save(&out);
  std::vector<double> h;
  for (const ElementSlot& e : m.slots) {
    out.push_back(e.active_committed ? 1.0 : 0.0);
    out.push_back(e.peak_force);
    put(out, e.f_committed);
    h.clear();
    if (e.committed) e.committed->save(&h);
    out.push_back(e.committed ? static_cast<double>(h.size()) : -1.0);
    out.insert(out.end(), h.begin(), h.end());
  }
  return out;
}

void Marcher::restore(std::span<const double> s) {
  Impl& m = *impl_;
  size_t k = 0;
  auto take = [&]() {
    if (k >= s.size()) throw InputError("checkpoint: truncated");
    return s[k++];
  };
  auto take_vec = [&](Eigen::VectorXd& x) {
    for (Index i = 0; i < x.size(); ++i) x[i] = take();
  };
  if (take() != kCheckpointVersion) throw InputError("checkpoint: not a marcher checkpoint of this version");
  const double n_dofs = take(), n_b = take(), n_slots = take();
  if (n_dofs != static_cast<double>(m.model.size()) ||
      n_b != static_cast<double>(m.linear->nb()) ||
      n_slots != static_cast<double>(m.slots.size()))
    throw InputError("checkpoint: written for another model or element set");
  m.t = take();
  m.instant.t = take();
  m.instant.theta = take();
  m.instant.omega = take();
  m.instant.omega_dot = take();
  for (Eigen::VectorXd* x : {&m.q, &m.v, &m.a, &m.l_c, &m.f_c, &m.g_c}) take_vec(*x);
  m.peak_q = take();
  const double omega_ref = take();
  m.steps = static_cast<long>(take());
  m.rejected = static_cast<long>(take());
  m.newton = static_cast<long>(take());
  m.factorizations = static_cast<long>(take());
  m.wall = take();
  m.error_floor = take();
  if (!(m.error_floor >= 0.0 && std::isfinite(m.error_floor)))
    throw InputError("checkpoint: the error weights' floor is out of range");
  const size_t nc = detail::StepController::kSavedSize;
  if (k + nc > s.size()) throw InputError("checkpoint: truncated");
  m.controller.load(s.data() + k);
  k += nc;
  if (take() != static_cast<double>(m.contacts->size()))
    throw InputError("checkpoint: written for another set of contact points");
  const size_t np = 2 * static_cast<size_t>(m.contacts->size());
  if (k + np > s.size()) throw InputError("checkpoint: truncated");
  m.contacts->load(s.data() + k);
  k += np;
  m.reset_histories();
  for (ElementSlot& e : m.slots) {
    e.active_committed = take() != 0.0;
    e.active = e.active_committed;
    e.peak_force = take();
    take_vec(e.f_committed);
    e.f = e.f_committed;
    const double len = take();
    if (!(len >= -1.0 && len <= static_cast<double>(s.size())))
      throw InputError("checkpoint: damaged history length of " + e.element->describe());
    if ((len >= 0.0) != (e.committed != nullptr))
      throw InputError("checkpoint: element histories differ from " + e.element->describe());
    if (len > 0.0) {
      const size_t n = static_cast<size_t>(len);
      if (k + n > s.size()) throw InputError("checkpoint: truncated");
      e.committed->load(s.subspan(k, n));
      k += n;
    }
  }
  if (k != s.size()) throw InputError("checkpoint: trailing data");
  m.init_status = Status::ok;
  if (m.linear->speed_dependent() && m.linear->omega_ref() != omega_ref) m.refresh(omega_ref);
}

}  // namespace rub
