// Marcher::Impl: the marcher's state and its step (predict, Newton, error, commit), shared
// by marcher.cpp (the step loop and the public API) and marcher_checkpoint.cpp (save and
// restore). Private to libs/timedomain.

#pragma once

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

  // The forces at `at` with the state q, v as it stands (the loads, the B-space
  // elements from their committed histories), then M a = F - L: the start of a
  // march (set_state) and the restart at a located discontinuity (restart_at).
  Status start_forces(const Instant& at, std::string* message) {
    const Step step{at, at};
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
    linear->constant_force(q, v, at.omega, l_c);
    l_c_stale = false;
    a = mass_ldlt.solve(f_c - l_c);
    return Status::ok;
  }

  // Restarts the committed forces and the acceleration at a located
  // discontinuity: the forces on its far side (evaluated at `right`) with the
  // state q, v unchanged, M a = F - L again, as at set_state(). The step that
  // follows then integrates the new force law from its start.
  Status restart_at(const Instant& right, std::string* message) {
    const Step step{right, right};
    if (const Status st = start_forces(right, message); st != Status::ok) return st;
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

  // restart_at() just past the located discontinuity at `jump` (jump_gap), which is
  // then passed (next_jump looks beyond it); a fatal status leaves it unpassed.
  Status restart_past(double jump, std::string* message) {
    const double right = jump + jump_gap(jump);
    const Status st = restart_at(schedule.at(right), message);
    if (st != Status::fatal) passed = right;
    return st;
  }

  // The acceleration from the committed forces at the step end, M a = F - L (the
  // forces accept() committed: no element is evaluated again), in place of the
  // scheme's, which keeps a memory of a force jump inside the step (advance_to).
  void restart_acceleration() {
    settle_linear_force();
    a = mass_ldlt.solve(f_c - l_c);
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
    steps = rejected = newton = factorizations = propagated = 0;
    contacts->reset_counts();
    wall = 0.0;
    init_status = Status::ok;
    init_message.clear();
    controller.reset(t0);
    if (linear->needs_refresh(instant.omega, opt.omega_refresh)) refresh(instant.omega);
    // Forces at the initial state (histories as initialised), then M a0 = F - L.
    const Step step{instant, instant};
    if (const Status st = start_forces(instant, &init_message); st != Status::ok) {
      init_status = st;
      a.setZero();
      return;
    }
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
    // In the error weights (not Newton's), with the rotor turning, the floor is
    // the size of the response to the initial force while the rotor turns its
    // first radian (start_scale): a run from rest at a tight tolerance with the
    // error per unit step (error_time) is otherwise measured against a vanishing
    // motion (~ a h^2 / 2, like its error estimate) and its first step collapses
    // (the issue-13 rotor at 1e-8). After that radian the motion reached (peak_q)
    // is the scale: a floor kept longer, or |a| / omega^2 where stiffness rules,
    // loosens the tolerance by its ratio to the motion (liner_lobes: 4e-4 m
    // against 1.1e-5 m; README, "The validation cases under the default control").
    const double a0 = a.lpNorm<Eigen::Infinity>(), w0 = std::abs(instant.omega);
    peak_q = std::max(q.lpNorm<Eigen::Infinity>(), 0.5 * opt.dt_max * opt.dt_max * a0);
    error_floor = opt.adaptive && w0 > 0.0 && opt.error_time > 0.0 && a0 > 0.0 ? start_scale(w0) : 0.0;
    error_floor_until = w0 > 0.0 ? t0 + 1.0 / w0 : t0;
  }

  // The committed linear force L_n = C_c v + K_c q, which a step by the propagator
  // does not need (StepSolver::uses_propagator) and so leaves stale: computed
  // where another path (or a checkpoint) reads it. Round-off apart, it is what
  // accept() would have computed.
  void linear_force(Eigen::VectorXd& out) const {
    if (l_c_stale)
      linear->constant_force(q, v, instant.omega, out);
    else
      out = l_c;
  }
  void settle_linear_force() {
    if (!l_c_stale) return;
    linear->constant_force(q, v, instant.omega, l_c);
    l_c_stale = false;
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
    s.propagated_steps = propagated;
    contacts->counts(&s.contact_points);
    s.contact_events = contacts->total_events();
    s.discontinuities = restarts;
    s.t_end = t;
    s.wall_time_s = wall;
    return s;
  }

  // The weighted norm of the error estimate e at the step end x: the
  // root-mean-square (or with max_norm_error the largest) of
  // e_i / (tolerance (|x_i| + q_ref)), less the estimate's own round-off: e carries
  // error / beta times the rounding of x - qa, ~eps |x| whatever the step, so a part of
  // e_i below 16 times that counts as none. Otherwise an error per unit step over a
  // long error_time at a tight tolerance (an error asked of one step near round-off)
  // would see the estimate grow as the step shrinks, and drive the step to dt_min.
  double error_norm(const Eigen::VectorXd& e, const Eigen::VectorXd& x, double qref) const {
    const double noise = 16.0 * std::numeric_limits<double>::epsilon() * std::abs(coef.error) / coef.beta;
    double sum = 0.0, largest = 0.0;
    for (Index i = 0; i < x.size(); ++i) {
      const double w = std::abs(x[i]) + qref;
      const double r = std::max(0.0, std::abs(e[i]) - noise * w) / std::max(opt.tolerance * w, 1e-300);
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
  bool l_c_stale = false;                 // l_c not computed (see linear_force())
  Eigen::VectorXd q1, v1, a1, err_vec, e_trial;  // err_vec: estimate of the last accepted step
  double peak_q = 0.0;
  double error_floor = 0.0;  // start_scale(omega(t0)): the error weights' floor at the start
  double error_floor_until = 0.0;  // s: ... until the rotor has turned a radian
  double floor_at(double time) const { return time < error_floor_until ? error_floor : 0.0; }
  // |(K + omega^2 M)^-1 F0|_inf with F0 = F - L = M a0 (start_forces): the response
  // to the initial force bounded by both the stiffness (F0 / k) and the inertia at
  // the speed (|a0| / omega^2); |a0| / omega^2 where the matrix cannot be factorised.
  double start_scale(double omega) const {
    const double inertia = a.lpNorm<Eigen::Infinity>() / (omega * omega);
    const detail::Factorization f(linear->effective(omega * omega, 0.0, 1.0),
                                  linear->size() <= opt.dense_limit, linear->symmetric(), {});
    if (!f.ok()) return inertia;
    Eigen::VectorXd u;
    f.solve(f_c - l_c, u);
    const double x = u.lpNorm<Eigen::Infinity>();
    return std::isfinite(x) ? std::min(x, inertia) : inertia;
  }
  std::vector<double> jump_times;      // located discontinuities (sorted), s
  std::vector<AngleMark> jump_angles;  // ... and rotor-angle marks
  double passed = -std::numeric_limits<double>::infinity();  // restarts done up to here
  long restarts = 0;
  long steps = 0, rejected = 0, newton = 0, factorizations = 0;
  long propagated = 0;  // MarcherSummary::propagated_steps
  double wall = 0.0;
  Status init_status = Status::ok;
  std::string init_message;
};

}  // namespace rub
