// Casing profiles seen by harmonic balance (casing_profile.hpp, periodicity.hpp):
// which profile moves in time, and the profiles held at a given time.

#include <cmath>

#include "element_support.hpp"
#include "rub/elements/casing_profile.hpp"

namespace rub {
namespace {

std::string key_of(const CasingProfileParams& p, const char* key) {
  return (p.where.empty() ? std::string("profile") : p.where) + "." + key;
}

}  // namespace

double CasingProfile::height_at(const CasingProfileParams& p, double t) {
  if (!p.has_rate) return p.height;
  const double grown = p.rate * std::max(0.0, t - p.start);
  return std::isnan(p.height) ? grown
                              : (p.rate >= 0.0 ? std::min(grown, p.height) : std::max(grown, p.height));
}

std::string CasingProfile::aperiodic_reason() const {
  using detail::format_number;
  for (const CasingProfileParams& p : profiles_) {
    if (p.kind == ProfileKind::offset) {
      if (p.vx != 0.0 || p.vy != 0.0)
        return key_of(p, p.vx != 0.0 ? "vx" : "vy") + " = " +
               format_number(p.vx != 0.0 ? p.vx : p.vy) + " m/s: the casing centre moves in time";
      continue;
    }
    if (p.angular_speed != 0.0)
      return key_of(p, "angular_speed") + " = " + format_number(p.angular_speed) +
             " rad/s: the profile turns at its own speed, not with the rotor angle";
    if (p.has_rate && p.rate != 0.0)
      return key_of(p, "rate") + " = " + format_number(p.rate) + " m/s: the profile " +
             (p.kind == ProfileKind::segment ? "advances" : "grows") + " in time";
  }
  return {};
}

CasingProfile CasingProfile::frozen_at(double t) const {
  std::vector<CasingProfileParams> held = profiles_;
  for (CasingProfileParams& p : held) {
    if (p.kind == ProfileKind::offset) {
      p.dx += p.vx * t, p.dy += p.vy * t;
      p.vx = p.vy = 0.0;
      continue;
    }
    p.height = height_at(p, t);
    p.has_rate = false;
    p.rate = 0.0;
    p.angle += p.angular_speed * t;
    p.angular_speed = 0.0;
  }
  return CasingProfile(std::move(held));
}

}  // namespace rub
