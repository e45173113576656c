// Speed schedules: constant, ramp, sweep (linear or exponential), monotone table.

#include "rub/elements/schedule.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "element_support.hpp"
#include "rub/model/error.hpp"
#include "rub/model/modal.hpp"
#include "table_file.hpp"

namespace rub {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

class ConstantSpeed final : public SpeedSchedule {
 public:
  ConstantSpeed(double omega, double phase) : omega_(omega), phase_(phase) {}
  Instant at(double t) const override { return {t, phase_ + omega_ * t, omega_, 0.0}; }
  std::string describe() const override {
    return "constant " + detail::format_number(omega_) + " rad/s";
  }
  bool constant() const override { return true; }

 private:
  double omega_, phase_;
};

// Omega = w0 before t0, w0 + a (t - t0) on [t0, t1], w1 after; theta(0) = phase.
class LinearRamp final : public SpeedSchedule {
 public:
  LinearRamp(double w0, double w1, double t0, double duration, double phase, std::string what,
             std::optional<SweepReference> reference = std::nullopt)
      : w0_(w0), w1_(w1), t0_(t0), t1_(t0 + duration), a_((w1 - w0) / duration),
        what_(std::move(what)), reference_(std::move(reference)) {
    theta_offset_ = phase - integral(0.0);
  }
  std::optional<SweepReference> sweep_reference() const override { return reference_; }
  bool constant() const override { return w0_ == w1_; }
  std::vector<double> corner_times() const override { return {t0_, t1_}; }
  Instant at(double t) const override {
    const double omega = t < t0_ ? w0_ : (t < t1_ ? w0_ + a_ * (t - t0_) : w1_);
    const double omega_dot = (t >= t0_ && t < t1_) ? a_ : 0.0;
    return {t, theta_offset_ + integral(t), omega, omega_dot};
  }
  std::string describe() const override {
    std::string text = what_ + " " + detail::format_number(w0_) + " -> " +
                       detail::format_number(w1_) + " rad/s over " + detail::format_number(t0_) +
                       " .. " + detail::format_number(t1_) + " s";
    if (reference_)
      text += ", " + detail::format_number(reference_->rate) + " /s of " +
              detail::format_number(reference_->omega) + " rad/s (" + reference_->source + ")";
    return text;
  }

 private:
  // Integral of Omega from t0 to t (negative before t0).
  double integral(double t) const {
    if (t <= t0_) return w0_ * (t - t0_);
    if (t <= t1_) {
      const double s = t - t0_;
      return w0_ * s + 0.5 * a_ * s * s;
    }
    const double d = t1_ - t0_;
    return w0_ * d + 0.5 * a_ * d * d + w1_ * (t - t1_);
  }
  double w0_, w1_, t0_, t1_, a_;
  double theta_offset_ = 0.0;
  std::string what_;
  std::optional<SweepReference> reference_;
};

// Omega = w0 exp(r (t - t0)) on [t0, t1], held outside.
class ExponentialSweep final : public SpeedSchedule {
 public:
  ExponentialSweep(double w0, double rate, double t0, double duration, double phase)
      : w0_(w0), r_(rate), t0_(t0), t1_(t0 + duration), w1_(w0 * std::exp(rate * duration)) {
    theta_offset_ = phase - integral(0.0);
  }
  std::vector<double> corner_times() const override { return {t0_, t1_}; }
  Instant at(double t) const override {
    if (t < t0_) return {t, theta_offset_ + integral(t), w0_, 0.0};
    if (t < t1_) {
      const double w = w0_ * std::exp(r_ * (t - t0_));
      return {t, theta_offset_ + integral(t), w, r_ * w};
    }
    return {t, theta_offset_ + integral(t), w1_, 0.0};
  }
  std::string describe() const override {
    return "exponential sweep " + detail::format_number(w0_) + " -> " + detail::format_number(w1_) +
           " rad/s at " + detail::format_number(r_) + " /s";
  }

 private:
  double integral(double t) const {
    if (t <= t0_) return w0_ * (t - t0_);
    const double s = std::min(t, t1_) - t0_;
    // w0 (exp(r s) - 1) / r, written with expm1 for small r s.
    double value = w0_ * std::expm1(r_ * s) / r_;
    if (t > t1_) value += w1_ * (t - t1_);
    return value;
  }
  double w0_, r_, t0_, t1_, w1_;
  double theta_offset_ = 0.0;
};

// Fritsch-Carlson monotone cubic Hermite through (t_i, w_i).
class TableSpeed final : public SpeedSchedule {
 public:
  TableSpeed(std::vector<double> t, std::vector<double> w, double phase, std::string source)
      : t_(std::move(t)), w_(std::move(w)), source_(std::move(source)) {
    const size_t n = t_.size();
    if (n < 2 || w_.size() != n)
      throw InputError(source_ + ": a speed table needs at least two (t, omega) rows");
    for (size_t i = 0; i < n; ++i) {
      if (!std::isfinite(t_[i]) || !std::isfinite(w_[i]))
        throw InputError(source_ + ": row " + std::to_string(i + 1) + " is not finite");
      if (i > 0 && !(t_[i] > t_[i - 1]))
        throw InputError(source_ + ": times must increase strictly (row " +
                         std::to_string(i + 1) + ")");
    }
    // Secant slopes and Fritsch-Carlson tangents.
    std::vector<double> delta(n - 1);
    for (size_t i = 0; i + 1 < n; ++i) delta[i] = (w_[i + 1] - w_[i]) / (t_[i + 1] - t_[i]);
    m_.assign(n, 0.0);
    m_[0] = delta[0];
    m_[n - 1] = delta[n - 2];
    for (size_t i = 1; i + 1 < n; ++i)
      m_[i] = (delta[i - 1] * delta[i] <= 0.0) ? 0.0 : 0.5 * (delta[i - 1] + delta[i]);
    for (size_t i = 0; i + 1 < n; ++i) {
      if (delta[i] == 0.0) {
        m_[i] = m_[i + 1] = 0.0;
        continue;
      }
      const double a = m_[i] / delta[i], b = m_[i + 1] / delta[i];
      const double s = a * a + b * b;
      if (s > 9.0) {
        const double tau = 3.0 / std::sqrt(s);
        m_[i] = tau * a * delta[i];
        m_[i + 1] = tau * b * delta[i];
      }
    }
    // Exact integrals of each segment, cumulated at the knots (from t_0).
    cumulative_.assign(n, 0.0);
    for (size_t i = 0; i + 1 < n; ++i)
      cumulative_[i + 1] = cumulative_[i] + segment_integral(i, 1.0);
    theta_offset_ = phase - integral(0.0);
  }

  std::vector<double> corner_times() const override { return t_; }
  Instant at(double t) const override {
    const size_t n = t_.size();
    if (t <= t_[0]) return {t, theta_offset_ + integral(t), w_[0], 0.0};
    if (t >= t_[n - 1]) return {t, theta_offset_ + integral(t), w_[n - 1], 0.0};
    const size_t i = segment(t);
    const double h = t_[i + 1] - t_[i];
    const double s = (t - t_[i]) / h;
    const double s2 = s * s, s3 = s2 * s;
    const double omega = (2 * s3 - 3 * s2 + 1) * w_[i] + (s3 - 2 * s2 + s) * h * m_[i] +
                         (-2 * s3 + 3 * s2) * w_[i + 1] + (s3 - s2) * h * m_[i + 1];
    const double omega_dot = ((6 * s2 - 6 * s) * w_[i] + (-6 * s2 + 6 * s) * w_[i + 1]) / h +
                             (3 * s2 - 4 * s + 1) * m_[i] + (3 * s2 - 2 * s) * m_[i + 1];
    return {t, theta_offset_ + integral(t), omega, omega_dot};
  }
  std::string describe() const override {
    return "table of " + std::to_string(t_.size()) + " points (" + source_ + ")";
  }

 private:
  size_t segment(double t) const {
    const auto it = std::upper_bound(t_.begin(), t_.end(), t);
    return static_cast<size_t>(it - t_.begin()) - 1;
  }
  // Integral over segment i from t_i to t_i + s h, s in [0, 1]: the Hermite
  // basis integrated in closed form.
  double segment_integral(size_t i, double s) const {
    const double h = t_[i + 1] - t_[i];
    const double s2 = s * s, s3 = s2 * s, s4 = s3 * s;
    const double i00 = s - s3 + 0.5 * s4;
    const double i10 = 0.5 * s2 - 2.0 * s3 / 3.0 + 0.25 * s4;
    const double i01 = s3 - 0.5 * s4;
    const double i11 = -s3 / 3.0 + 0.25 * s4;
    return h * (i00 * w_[i] + i10 * h * m_[i] + i01 * w_[i + 1] + i11 * h * m_[i + 1]);
  }
  // Integral of Omega from t_0 to t (held constant outside the table).
  double integral(double t) const {
    const size_t n = t_.size();
    if (t <= t_[0]) return w_[0] * (t - t_[0]);
    if (t >= t_[n - 1]) return cumulative_[n - 1] + w_[n - 1] * (t - t_[n - 1]);
    const size_t i = segment(t);
    return cumulative_[i] + segment_integral(i, (t - t_[i]) / (t_[i + 1] - t_[i]));
  }

  std::vector<double> t_, w_, m_, cumulative_;
  double theta_offset_ = 0.0;
  std::string source_;
};

// Reads one speed given as <prefix>omega | <prefix>rpm | <prefix>hz (exactly one).
// Returns false when none is present (and required is false).
bool read_speed(const Params& p, const std::string& prefix, bool required, double* omega) {
  const std::string k_omega = prefix + "omega", k_rpm = prefix + "rpm", k_hz = prefix + "hz";
  const int count = int(p.has(k_omega)) + int(p.has(k_rpm)) + int(p.has(k_hz));
  if (count > 1)
    throw p.error(p.has(k_omega) ? k_omega : k_rpm,
                  "give only one of " + k_omega + ", " + k_rpm + ", " + k_hz);
  if (count == 0) {
    if (required) throw p.error(k_hz, "is required (or " + k_omega + " or " + k_rpm + ")");
    return false;
  }
  std::string key;
  if (p.has(k_omega)) {
    key = k_omega;
    *omega = p.number(k_omega);
  } else if (p.has(k_rpm)) {
    key = k_rpm;
    *omega = p.number(k_rpm) * kTwoPi / 60.0;
  } else {
    key = k_hz;
    *omega = p.number(k_hz) * kTwoPi;
  }
  if (!std::isfinite(*omega)) throw p.error(key, "must be finite");
  return true;
}

double positive(const Params& p, const std::string& key) {
  const double x = p.number(key);
  if (!(x > 0.0) || !std::isfinite(x)) throw p.error(key, "must be > 0");
  return x;
}

double finite_or(const Params& p, const std::string& key, double fallback) {
  const double x = p.number_or(key, fallback);
  if (!std::isfinite(x)) throw p.error(key, "must be finite");
  return x;
}

}  // namespace

std::unique_ptr<SpeedSchedule> constant_speed(double omega) {
  return std::make_unique<ConstantSpeed>(omega, 0.0);
}
std::unique_ptr<SpeedSchedule> constant_speed(double omega, double phase) {
  return std::make_unique<ConstantSpeed>(omega, phase);
}

std::unique_ptr<SpeedSchedule> ramp_speed(double from_omega, double to_omega, double duration,
                                          double start, double phase) {
  RUB_DEMAND(duration > 0.0, "ramp duration must be > 0");
  return std::make_unique<LinearRamp>(from_omega, to_omega, start, duration, phase, "ramp");
}

std::unique_ptr<SpeedSchedule> sweep_speed(double from_omega, double rate, double reference_omega,
                                           double duration, SweepLaw law, double start,
                                           double phase, std::string reference_source) {
  RUB_DEMAND(duration > 0.0, "sweep duration must be > 0");
  if (law == SweepLaw::exponential)
    return std::make_unique<ExponentialSweep>(from_omega, rate, start, duration, phase);
  const double to = from_omega + rate * reference_omega * duration;
  if (reference_source.empty())
    reference_source = "reference_omega = " + detail::format_number(reference_omega);
  return std::make_unique<LinearRamp>(
      from_omega, to, start, duration, phase, "sweep",
      SweepReference{reference_omega, rate, std::move(reference_source)});
}

std::unique_ptr<SpeedSchedule> table_speed(std::vector<double> t, std::vector<double> omega,
                                           double phase, const std::string& source) {
  return std::make_unique<TableSpeed>(std::move(t), std::move(omega), phase, source);
}

std::unique_ptr<SpeedSchedule> read_speed_table(const std::filesystem::path& file, double phase) {
  auto table = detail::read_two_column_table(file, 2);
  double factor = 1.0;
  const std::string unit = table.header_y;
  if (unit == "rpm") factor = kTwoPi / 60.0;
  else if (unit == "hz" || unit == "Hz") factor = kTwoPi;
  else if (!unit.empty() && unit != "omega")
    throw input_error(file.string(), 1,
                      "second column '" + unit + "': expected omega, rpm or hz");
  for (double& w : table.y) w *= factor;
  return table_speed(std::move(table.x), std::move(table.y), phase, file.string());
}

// The reference of a linear sweep: a speed key, or reference_mode (with
// reference_order) resolved on the model; with both, they must agree (a resolved
// case carries both). Records reference_omega for the resolved case.
double sweep_reference(const Params& speed, const LinearModel* model, std::string* source) {
  double given = 0.0;
  const bool has_speed = read_speed(speed, "reference_", false, &given);
  const std::string speed_key = speed.has("reference_hz")    ? "reference_hz"
                                : speed.has("reference_rpm") ? "reference_rpm"
                                                             : "reference_omega";
  if (!speed.has("reference_mode")) {
    if (speed.has("reference_order"))
      throw speed.error("reference_order", "only meaningful with reference_mode");
    if (!has_speed)
      throw speed.error("reference_hz",
                        "is required for a linear sweep: its rate is normalised to a reference "
                        "(the paper: the resonance frequency); give reference_hz, reference_omega "
                        "or reference_rpm, or reference_mode = k for the speed where engine order "
                        "reference_order meets mode k of the model");
    if (!(given > 0.0)) throw speed.error(speed_key, "the reference speed must be > 0");
    *source = speed_key + " = " + detail::format_number(speed.number(speed_key));
    return given;
  }
  const long mode = speed.integer("reference_mode");
  if (mode < 1) throw speed.error("reference_mode", "must be >= 1 (modes counted from 1)");
  const double order = speed.number_or("reference_order", 1.0);
  if (!(order > 0.0) || !std::isfinite(order)) throw speed.error("reference_order", "must be > 0");
  if (!model) throw speed.error("reference_mode", "needs the model (not available here)");
  double hz = 0.0;
  double omega = 0.0;
  try {
    omega = mode_crossing_speed(*model, static_cast<int>(mode), order, speed.where(), &hz);
  } catch (const InputError& e) {
    std::string what = e.what();
    const std::string prefix = speed.where() + ": ";
    if (what.rfind(prefix, 0) == 0) what.erase(0, prefix.size());
    throw speed.error("reference_mode", what);
  }
  if (has_speed && std::abs(given - omega) > 1e-8 * omega)
    throw speed.error(speed_key, "disagrees with reference_mode = " + std::to_string(mode) +
                                     " (" + detail::format_number(omega) +
                                     " rad/s now: did the model change?); give one of the two");
  if (!has_speed) speed.used_default("reference_omega", omega);
  *source = "mode " + std::to_string(mode) + " (" + detail::format_number(hz) +
            " Hz) at engine order " + detail::format_number(order);
  return omega;
}

std::unique_ptr<SpeedSchedule> make_schedule(const Params& speed, const LinearModel* model) {
  const std::string kind = speed.string_or("schedule", "constant");
  const double phase = finite_or(speed, "phase", 0.0);
  if (kind == "constant") {
    double omega = 0.0;
    read_speed(speed, "", true, &omega);
    return constant_speed(omega, phase);
  }
  if (kind == "ramp") {
    double from = 0.0, to = 0.0;
    read_speed(speed, "from_", true, &from);
    read_speed(speed, "to_", true, &to);
    const double duration = positive(speed, "duration");
    const double start = finite_or(speed, "start", 0.0);
    return ramp_speed(from, to, duration, start, phase);
  }
  if (kind == "sweep") {
    double from = 0.0, to = 0.0, reference = 0.0;
    read_speed(speed, "from_", true, &from);
    const std::string law_name = speed.string_or("law", "linear");
    SweepLaw law = SweepLaw::linear;
    if (law_name == "exponential") law = SweepLaw::exponential;
    else if (law_name != "linear") throw speed.error("law", "must be linear or exponential");
    const double rate = speed.number("rate");
    if (!(rate != 0.0) || !std::isfinite(rate)) throw speed.error("rate", "must be non-zero");
    std::string source;
    if (law == SweepLaw::linear) {
      reference = sweep_reference(speed, model, &source);
    } else {
      for (const char* key : {"reference_hz", "reference_omega", "reference_rpm", "reference_mode",
                              "reference_order"})
        if (speed.has(key))
          throw speed.error(key, "is not used by an exponential sweep (its rate is a fraction of "
                                 "the current speed)");
    }
    const bool has_to = read_speed(speed, "to_", false, &to);
    const double start = finite_or(speed, "start", 0.0);
    if (has_to == speed.has("duration"))
      throw speed.error("duration", "give either duration or to_hz (to_omega, to_rpm)");
    double duration = 0.0;
    double r = rate;
    if (has_to) {
      // The direction follows to - from; the rate gives the pace.
      if (to == from) throw speed.error("to_hz", "must differ from from_hz");
      r = (to > from ? 1.0 : -1.0) * std::abs(rate);
      if (law == SweepLaw::linear) {
        duration = (to - from) / (r * reference);
      } else {
        if (!(from > 0.0 && to > 0.0))
          throw speed.error("from_hz", "an exponential sweep needs speeds > 0");
        duration = std::log(to / from) / r;
      }
    } else {
      duration = positive(speed, "duration");
    }
    return sweep_speed(from, r, reference, duration, law, start, phase, source);
  }
  if (kind == "table") return read_speed_table(speed.path("file"), phase);
  throw speed.error("schedule", "must be constant, ramp, sweep or table");
}

}  // namespace rub
