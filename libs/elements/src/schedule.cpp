#include "rub/elements/schedule.hpp"

namespace rub {
namespace {

class ConstantSpeed final : public SpeedSchedule {
 public:
  explicit ConstantSpeed(double omega) : omega_(omega) {}
  Instant at(double t) const override { return {t, omega_ * t, omega_, 0.0}; }
  std::string describe() const override { return "constant " + std::to_string(omega_) + " rad/s"; }

 private:
  double omega_;
};

}  // namespace

std::unique_ptr<SpeedSchedule> constant_speed(double omega) {
  return std::make_unique<ConstantSpeed>(omega);
}

std::unique_ptr<SpeedSchedule> make_schedule(const Params& speed) {
  const std::string kind = speed.string_or("schedule", "constant");
  if (kind != "constant") throw speed.error("schedule", "only 'constant' is available yet");
  return constant_speed(speed.number("omega"));
}

}  // namespace rub
