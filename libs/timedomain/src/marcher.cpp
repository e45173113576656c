// Marcher: the step loop (advance_to, accept) and the public API. The state and the step
// live in marcher_impl.hpp; checkpoints in marcher_checkpoint.cpp; the pieces in scheme.*,
// linear_part.* (matrices, factorisation cache), condensed_newton.* (the step's Newton
// solvers) and step_controller.* (step sizes).

#include "marcher_impl.hpp"

namespace rub {

namespace {
// "1.234567e-05" style, enough digits to tell steps apart.
std::string seconds(double t) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", t);
  return b;
}
}  // namespace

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
  l_c_stale = factor && detail::StepSolver::uses_propagator(*factor);
  if (l_c_stale) {
    ++propagated;  // L_n: not needed by a next step by the propagator; settle_linear_force()
  } else if (factor) {
    solver->linear_force_at_solution(input, *factor, l_c);
  } else {
    linear->constant_force(q, v, step.to.omega, l_c);
  }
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
  in.sparse_above = opt.condensed_sparse_above;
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
          if (restart_past(jump, &message) == Status::fatal)
            return finish("element failure", message);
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
      // A landing step is off the ladder: its factorisation is not kept. Only the
      // ladder's steps, which recur, get a propagator (2 n^3 on top of the
      // factorisation's n^3 / 3; a step cut to land on t_end would not repay it).
      factor = cache.get(h, coef, *linear, opt.dense_limit, &factorizations, !std::isfinite(jump),
                         opt.linear_propagator && h == controller.ladder_step());
      if (factor) {
        if (!detail::StepSolver::uses_propagator(*factor)) settle_linear_force();
        r = solver->solve_condensed(in, *factor);
      } else {
        r.outcome = detail::StepOutcome::no_convergence;
        r.message = "singular effective matrix";
      }
    } else {
      settle_linear_force();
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
          std::max({opt.displacement_scale, peak_q, floor_at(t), x.lpNorm<Eigen::Infinity>()});
      e_trial = (ca_scale * h * h) * (a1 - a);
      // Error per unit step: the local error scaled to error_time of simulated time,
      // in a step where a contact point opens or closes too: a contact force is
      // continuous there (a kink inside the step), so the estimate still falls as
      // h^3, and judged per step the event steps' error, held only by dt_event,
      // did not follow the tolerance (liner_segment: 4.2e-5 at 1e-4 and 1e-5 alike,
      // 2.5e-6 at 1e-5 with dt_event / 4). Not in a step where a non-smooth force
      // jumps (force_change): there the estimate measures the jump itself (~ h^2),
      // which dt_event bounds; scaled per unit step it would drive the step to
      // dt_min at every jump.
      const double per_time =
          opt.error_time > 0.0 && !force_jump ? std::max(1.0, opt.error_time / h) : 1.0;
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
      std::string message;
      if (restart_past(jump, &message) == Status::fatal)
        return finish("element failure", message + " at t = " + seconds(jump));
    } else if (opt.adaptive && opt.error_time > 0.0 && (new_events > 0 || force_jump)) {
      // After a step in which a contact opened or closed or a force jumped, the
      // scheme's acceleration keeps a memory of the jump (the alpha weighting of
      // a_n and F_n) that the next steps' estimate h^2 (a1 - a) reads as an error
      // independent of h; per unit step (x error_time / h) that drove the step to
      // dt_min just after a blade left a casing ramp (paper_rotor12_ramp). The
      // acceleration restarts from the forces at the step end, M a = F - L, as at
      // a located discontinuity.
      restart_acceleration();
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

}  // namespace rub
