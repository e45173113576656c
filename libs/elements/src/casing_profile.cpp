#include "rub/elements/casing_profile.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "element_support.hpp"

namespace rub {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// x wrapped into [0, 2 pi).
double wrap_positive(double x) {
  double y = std::fmod(x, kTwoPi);
  if (y < 0.0) y += kTwoPi;
  if (y >= kTwoPi) y = 0.0;
  return y;
}
// x wrapped into [-pi, pi).
double wrap_centred(double x) { return wrap_positive(x + kPi) - kPi; }

}  // namespace

bool parse_profile_kind(const std::string& name, ProfileKind* kind) {
  if (name == "high_spot") *kind = ProfileKind::high_spot;
  else if (name == "ramp") *kind = ProfileKind::ramp;
  else if (name == "segment") *kind = ProfileKind::segment;
  else if (name == "ovality") *kind = ProfileKind::ovality;
  else if (name == "offset") *kind = ProfileKind::offset;
  else return false;
  return true;
}

CasingProfile::CasingProfile(std::vector<CasingProfileParams> profiles)
    : profiles_(std::move(profiles)) {
  for (const auto& p : profiles_) {
    const std::string type = "profile";
    const std::string& w = p.where;
    detail::require_finite(w, type, "angle", p.angle);
    detail::require_finite(w, type, "angular_speed", p.angular_speed);
    detail::require_finite(w, type, "start", p.start);
    if (p.has_rate) detail::require_finite(w, type, "rate", p.rate);
    const bool needs_height = p.kind != ProfileKind::offset;
    if (needs_height && !p.has_rate && !std::isfinite(p.height))
      detail::bad_param(w, type, "height", p.height, "is required (or a rate)");
    if (needs_height && !std::isnan(p.height) && !std::isfinite(p.height))
      detail::bad_param(w, type, "height", p.height, "must be finite");
    if (p.kind == ProfileKind::high_spot || p.kind == ProfileKind::ramp ||
        p.kind == ProfileKind::segment) {
      if (!(p.width > 0.0 && p.width <= kTwoPi))
        detail::bad_param(w, type, "width", p.width, "must be in (0, 2 pi]");
    }
    if (p.kind == ProfileKind::ramp && (!(p.fall >= 0.0) || p.width + p.fall > kTwoPi))
      detail::bad_param(w, type, "fall", p.fall, "must be >= 0 with width + fall <= 2 pi");
    if (p.kind == ProfileKind::ovality && p.lobes < 1)
      detail::bad_param(w, type, "lobes", p.lobes, "must be >= 1");
    if (p.kind == ProfileKind::offset) {
      detail::require_finite(w, type, "dx", p.dx);
      detail::require_finite(w, type, "dy", p.dy);
      detail::require_finite(w, type, "vx", p.vx);
      detail::require_finite(w, type, "vy", p.vy);
    }
  }
}

double CasingProfile::reduction(double phi, double t) const {
  double sum = 0.0;
  for (const auto& p : profiles_) sum += one(p, phi, t);
  return sum;
}

double CasingProfile::one(const CasingProfileParams& p, double phi, double t) {
  if (p.kind == ProfileKind::offset)
    return -(p.dx + p.vx * t) * std::cos(phi) - (p.dy + p.vy * t) * std::sin(phi);
  double h = p.height;
  if (p.has_rate) {
    const double grown = p.rate * std::max(0.0, t - p.start);
    h = std::isnan(p.height) ? grown
                             : (p.rate >= 0.0 ? std::min(grown, p.height) : std::max(grown, p.height));
  }
  const double centre = p.angle + p.angular_speed * t;
  switch (p.kind) {
    case ProfileKind::high_spot: {
      const double d = wrap_centred(phi - centre);
      if (std::abs(d) >= 0.5 * p.width) return 0.0;
      const double c = std::cos(kPi * d / p.width);
      return h * c * c;
    }
    case ProfileKind::ramp: {
      const double d = wrap_positive(phi - centre);
      if (d < p.width) return h * d / p.width;
      if (d < p.width + p.fall) return h * (1.0 - (d - p.width) / p.fall);
      return 0.0;
    }
    case ProfileKind::segment: {
      const double d = wrap_centred(phi - centre);
      return std::abs(d) <= 0.5 * p.width ? h : 0.0;
    }
    case ProfileKind::ovality:
      return h * std::cos(p.lobes * (phi - centre));
    case ProfileKind::offset:
      break;
  }
  return 0.0;
}

}  // namespace rub
