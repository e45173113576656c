// Step-size control on the ladder dt_max 2^-k (see step_controller.hpp).

#include "step_controller.hpp"

#include <algorithm>
#include <cmath>

#include "rub/model/error.hpp"

namespace rub::detail {

StepController::StepController(const MarcherOptions& options)
    : o_(options), per_octave_(options.error_time > 0.0 ? 2 : 1) {
  dt_event_ = std::max(o_.dt_event > 0.0 ? o_.dt_event : o_.dt_max / 8.0, o_.dt_min);
  max_level_ = 0;
  while (step_at(max_level_ + 1) >= o_.dt_min * (1.0 - 1e-12) && max_level_ < 1000) ++max_level_;
  event_level_ = 0;
  while (step_at(event_level_) > dt_event_ * (1.0 + 1e-12)) ++event_level_;
  reset(0.0);
}

// Error per unit step: the half-octave ladder h = dt_max 2^(-level/2) (the even
// levels exact halvings, the fixed-step grid; the odd ones those times 1/sqrt(2)).
// Error per step (error_time 0): the octave ladder h = dt_max 2^-level, the control
// as it was before the error per unit step (the same steps).
double StepController::step_at(int level) const {
  if (per_octave_ == 1) return std::ldexp(o_.dt_max, -level);
  const double h = std::ldexp(o_.dt_max, -(level / 2));
  return level % 2 == 0 ? h : h * 0.70710678118654752440;
}

void StepController::reset(double t0) {
  t0_ = t0;
  grid_ = 0.0;
  quiet_ = 0;
  level_ = 0;
  hint_level_ = 0;
  if (o_.adaptive) {
    const double dt0 = o_.dt_initial > 0.0 ? o_.dt_initial : o_.dt_max / 16.0;
    while (step_at(level_) > dt0 * (1.0 + 1e-12) && level_ < max_level_) ++level_;
  }
}

void StepController::set_hint(double hint) {
  hint_level_ = 0;
  if (!o_.adaptive || !(hint < o_.dt_max)) return;
  while (hint_level_ < max_level_ && step_at(hint_level_) > hint * (1.0 + 1e-12)) ++hint_level_;
}

double StepController::propose(double t, double t_end, double* t_next) const {
  const double h = step_at(o_.adaptive ? std::max(level_, hint_level_) : level_);
  double next = t + h;
  if (!o_.adaptive) {
    const double grid_next = t0_ + (grid_ + 1.0) * o_.dt_max;
    if (next >= grid_next - 1e-9 * h) next = grid_next;
  }
  if (next >= t_end - 1e-9 * h) {
    next = t_end;
  } else if (o_.adaptive && t_end - next < 0.25 * h) {
    // A full step would leave a sliver before t_end, whose acceleration
    // (x - qa) / (beta h^2) would be mostly round-off: two near-halves instead.
    next = t + 0.5 * (t_end - t);
  }
  *t_next = next;
  // A step that differs from the ladder's by round-off only (landing on a grid
  // point or t_end) uses the ladder's size, so that its factorisation is reused.
  const double step = next - t;
  return std::abs(step - h) <= 1e-9 * h ? h : step;
}

bool StepController::on_failure() {
  quiet_ = 0;
  level_ = std::max(level_, hint_level_);
  level_ += per_octave_;  // halves
  return level_ <= max_level_;
}

bool StepController::on_rejection(Limit why, double err) {
  quiet_ = 0;
  level_ = std::max(level_, hint_level_);
  switch (why) {
    case Limit::error: {
      // err ~ h^3 per step, ~ h^2 per unit step (error_time): levels for err <= 1/2.
      const double order = o_.error_time > 0.0 && step_at(level_) < o_.error_time ? 2.0 : 3.0;
      const double levels =
          std::ceil(per_octave_ * std::log2(std::pow(2.0 * err, 1.0 / order)));
      level_ += std::clamp(static_cast<int>(levels), 1, 8 * per_octave_);
      break;
    }
    case Limit::contact_state: level_ = std::max(level_ + 1, event_level_); break;
    case Limit::force_change: level_ += per_octave_; break;  // halves
  }
  return level_ <= max_level_;
}

void StepController::on_accept(double t_next, bool quiet) {
  if (!o_.adaptive) {
    // t_end may differ from the grid point by round-off (a chunk end k * interval):
    // it counts as the grid point, or the next step would be round-off long.
    const double grid_next = t0_ + (grid_ + 1.0) * o_.dt_max;
    if (std::abs(t_next - grid_next) <= 1e-9 * o_.dt_max) {
      grid_ += 1.0;
      level_ = 0;
    }
    return;
  }
  quiet_ = quiet ? quiet_ + 1 : 0;
  if (quiet_ >= o_.quiet_steps && level_ > 0) {
    --level_;
    quiet_ = 0;
  }
}

void StepController::save(std::vector<double>* out) const {
  out->push_back(level_);
  out->push_back(quiet_);
  out->push_back(grid_);
  out->push_back(t0_);
  out->push_back(hint_level_);
}

void StepController::load(const double* in) {
  // A checkpoint is outside input: a damaged one must not give a step off the ladder.
  if (!(in[0] >= 0.0 && in[0] <= max_level_ && in[0] == std::floor(in[0])) ||
      !(in[1] >= 0.0 && in[1] <= 1e9) || !(in[2] >= 0.0 && in[2] <= 1e18) || !std::isfinite(in[3]) ||
      !(in[4] >= 0.0 && in[4] <= max_level_ && in[4] == std::floor(in[4])))
    throw InputError("checkpoint: the step controller's state is out of range");
  level_ = static_cast<int>(in[0]);
  quiet_ = static_cast<int>(in[1]);
  grid_ = in[2];
  t0_ = in[3];
  hint_level_ = static_cast<int>(in[4]);
}

}  // namespace rub::detail
