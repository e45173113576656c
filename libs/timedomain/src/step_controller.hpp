#pragma once
// Step-size control of the marcher on the half-octave ladder h = dt_max 2^(-k/2)
// (error per unit step, error_time > 0) or the octave ladder dt_max 2^-k (per step).
//
// Adaptive: after a converged step the local error estimate (scheme.hpp) is
// measured in the weighted max norm err = max_i |e_i| / (tolerance (|q_i| + q_ref));
// multiplied by max(1, error_time / h) (error per unit step, MarcherOptions);
// err > 1 rejects the step and goes down enough levels for err (h'/h)^p <= 1/2
// (p = 2 per unit step, 3 per step);
// a Newton failure or a retry Status halves the step. A step in which a
// non-smooth element opens or closes is accepted only when h <= dt_event (else it
// is redone at the largest ladder step <= dt_event), and within a step longer
// than dt_event a non-smooth element's force may change by at most
// force_change times its peak force so far (else the step is halved): contact
// onsets and releases are thereby located to within dt_event. After
// quiet_steps accepted steps with err <= 1/16 and no contact event the step
// grows by one level (sqrt 2 or 2). A step below dt_min is a step collapse. An element's step hint caps
// the proposals at the deepest ladder step it allows (the error control's own
// level is kept; a rejection goes down from the level actually tried).
// Fixed (adaptive = false): steps of dt_max on the grid t0 + k dt_max; a failed
// step is redone as halves (recursively) that land on the same grid points.
// propose() is pure; on_*() update the controller's memory.

#include "rub/timedomain/marcher.hpp"

namespace rub::detail {

class StepController {
 public:
  explicit StepController(const MarcherOptions& options);

  void reset(double t0);
  // The next step from t (t_next <= t_end; the step is t_next - t).
  double propose(double t, double t_end, double* t_next) const;

  // A failed solve (retry, Newton failure, singular matrix): halves. False: collapse.
  bool on_failure();
  // A converged step judged too long: error err (> 1), or a contact limit.
  enum class Limit { error, contact_state, force_change };
  bool on_rejection(Limit why, double err);
  // An accepted step (t_next as proposed); quiet: err <= 1/16 and no contact event.
  void on_accept(double t_next, bool quiet);

  // The elements' wish for the next step (ContactPoints::step_hint, s; +infinity:
  // none): adaptive proposals stay at or below it (on the ladder) until the next
  // call. Ignored with fixed steps.
  void set_hint(double hint);

  // The ladder step propose() starts from (its result equals it unless the step is
  // cut to land on t_end or a grid point).
  double ladder_step() const { return step_at(o_.adaptive ? std::max(level_, hint_level_) : level_); }
  // Whether a step of length h may contain a contact event.
  bool event_allowed(double h) const { return h <= dt_event_ * (1.0 + 1e-12); }
  double dt_event() const { return dt_event_; }
  int level() const { return level_; }

  // Checkpoint state (kSavedSize numbers); load() throws InputError for numbers no
  // save() gives.
  static constexpr size_t kSavedSize = 5;
  void save(std::vector<double>* out) const;
  void load(const double* in);

 private:
  double step_at(int level) const;
  MarcherOptions o_;
  double dt_event_;
  int per_octave_;   // ladder levels per halving: 2 (error per unit step), 1 (per step)
  int max_level_;    // deepest level with h >= dt_min
  int event_level_;  // shallowest level with h <= dt_event
  int level_ = 0;
  int hint_level_ = 0;  // shallowest level the hint allows
  int quiet_ = 0;
  double grid_ = 0.0;  // fixed step: index of the last grid point reached
  double t0_ = 0.0;
};

}  // namespace rub::detail
