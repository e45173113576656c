#include "rub/elements/casing_profile.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "element_support.hpp"
#include "rub/elements/element_declaration.hpp"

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
    if (p.kind == ProfileKind::segment && !(p.taper >= 0.0 && p.taper <= 0.5 * p.width))
      detail::bad_param(w, type, "taper", p.taper, "must be in [0, width/2]");
    if (p.kind != ProfileKind::segment && p.taper != 0.0)
      detail::bad_param(w, type, "taper", p.taper, "applies to a segment only");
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

void CasingProfile::discontinuities(std::vector<double>* times,
                                    std::vector<AngleMark>* angles) const {
  for (const auto& p : profiles_) {
    if (p.kind == ProfileKind::offset) continue;
    if (p.has_rate && p.rate != 0.0) {
      times->push_back(p.start);
      if (std::isfinite(p.height)) times->push_back(p.start + p.height / p.rate);
    }
    auto mark = [&](double a) { angles->push_back({a, p.angular_speed}); };
    if (p.kind == ProfileKind::segment && p.taper <= 0.0 && p.width < kTwoPi) {
      mark(p.angle - 0.5 * p.width);
      mark(p.angle + 0.5 * p.width);
    }
    if (p.kind == ProfileKind::ramp && p.fall <= 0.0) mark(p.angle + p.width);
  }
}

double CasingProfile::reduction(double phi, double t) const {
  double sum = 0.0;
  for (const auto& p : profiles_) sum += one(p, phi, t, nullptr);
  return sum;
}

double CasingProfile::reduction(double phi, double t, double* slope) const {
  double sum = 0.0, dsum = 0.0;
  for (const auto& p : profiles_) {
    double d = 0.0;
    sum += one(p, phi, t, &d);
    dsum += d;
  }
  *slope = dsum;
  return sum;
}

double CasingProfile::one(const CasingProfileParams& p, double phi, double t, double* slope) {
  double unused = 0.0;
  double& ds = slope ? *slope : unused;
  ds = 0.0;
  if (p.kind == ProfileKind::offset) {
    const double ox = p.dx + p.vx * t, oy = p.dy + p.vy * t;
    ds = ox * std::sin(phi) - oy * std::cos(phi);
    return -ox * std::cos(phi) - oy * std::sin(phi);
  }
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
      ds = -h * (kPi / p.width) * std::sin(2.0 * kPi * d / p.width);
      return h * c * c;
    }
    case ProfileKind::ramp: {
      const double d = wrap_positive(phi - centre);
      if (d < p.width) {
        ds = h / p.width;
        return h * d / p.width;
      }
      if (d < p.width + p.fall) {
        ds = -h / p.fall;
        return h * (1.0 - (d - p.width) / p.fall);
      }
      return 0.0;
    }
    case ProfileKind::segment: {
      const double d = wrap_centred(phi - centre);
      const double edge = 0.5 * p.width - std::abs(d);  // how far inside the edge
      if (edge < 0.0) return 0.0;
      if (p.taper <= 0.0 || edge >= p.taper) return h;
      const double x = edge / p.taper;  // C1 taper S(x) = 3 x^2 - 2 x^3
      ds = -(d > 0.0 ? 1.0 : -1.0) * h * 6.0 * x * (1.0 - x) / p.taper;
      return h * x * x * (3.0 - 2.0 * x);
    }
    case ProfileKind::ovality:
      ds = -h * p.lobes * std::sin(p.lobes * (phi - centre));
      return h * std::cos(p.lobes * (phi - centre));
    case ProfileKind::offset:
      break;
  }
  return 0.0;
}

CasingProfileParams read_casing_profile(const DeclaredParams& p) {
  CasingProfileParams s;
  const std::string kind = p.string("kind");
  parse_profile_kind(kind, &s.kind);  // the declared choices are the kinds
  s.where = p.where();
  if (s.kind == ProfileKind::offset) {
    s.dx = p.number("dx");
    s.dy = p.number("dy");
    s.vx = p.number("vx");
    s.vy = p.number("vy");
    return s;
  }
  s.angle = p.number("angle");
  s.angular_speed = p.number("angular_speed");
  s.has_rate = p.has("rate");
  if (s.has_rate) {
    s.rate = p.number("rate");
    s.start = p.number("start");
  }
  const std::string height_key = s.kind == ProfileKind::ovality ? "amplitude" : "height";
  if (p.has(height_key)) s.height = p.number(height_key);
  else if (!s.has_rate) throw p.error(height_key, "is required (or a rate)");
  if (s.kind == ProfileKind::ovality) {
    s.lobes = static_cast<int>(p.integer("lobes"));
  } else {
    s.width = p.number("width");
    if (s.kind == ProfileKind::ramp) {
      s.fall = p.number("fall");
      if (s.width + s.fall > kTwoPi) throw p.error("fall", "width + fall must be <= 2 pi");
    }
    if (s.kind == ProfileKind::segment) {
      s.taper = p.number("taper");
      if (s.taper > 0.5 * s.width) throw p.error("taper", "must be <= width/2");
    }
  }
  return s;
}

const TableDeclaration& casing_profile_declaration() {
  static const TableDeclaration d{
      .name = "casing profile",
      .summary = "a prescribed reduction of the rigid casing's clearance, c(phi, t) = c0 - reduction",
      .header = "casing_profile.hpp",
      .keys = {{.name = "kind",
                .kind = KeyKind::string,
                .choices = {"high_spot", "ramp", "segment", "ovality", "offset"},
                .meaning = "the profile's shape (casing_profile.hpp)"},
               {.name = "angle",
                .kind = KeyKind::number,
                .fallback = decl::value(0.0),
                .unit = "rad",
                .range = decl::finite(),
                .meaning = "centre (high_spot, segment, ovality) or start (ramp) of the profile"},
               {.name = "width",
                .kind = KeyKind::number,
                .fallback = decl::absent("required for high_spot, ramp, segment"),
                .unit = "rad",
                .range = decl::between(0.0, kTwoPi, true, false, "in (0, 2 pi] rad"),
                .meaning = "angular width (high_spot, ramp, segment)"},
               {.name = "height",
                .kind = KeyKind::number,
                .fallback = decl::absent("required (or a rate): high_spot, ramp, segment"),
                .unit = "m",
                .range = decl::finite(),
                .meaning = "peak reduction; with a rate, the cap of its growth"},
               {.name = "amplitude",
                .kind = KeyKind::number,
                .fallback = decl::absent("required (or a rate): ovality"),
                .unit = "m",
                .range = decl::finite(),
                .meaning = "ovality: reduction amplitude cos(lobes (phi - angle))"},
               {.name = "fall",
                .kind = KeyKind::number,
                .fallback = decl::value(0.0),
                .unit = "rad",
                .range = decl::non_negative(),
                .meaning = "ramp: angle over which it falls back to 0 (0: a step)"},
               {.name = "taper",
                .kind = KeyKind::number,
                .fallback = decl::value(0.0),
                .unit = "rad",
                .range = decl::non_negative(),
                .meaning = "segment: width of each edge, falling C1 (3x^2 - 2x^3) to 0 at "
                           "width/2 (0: sharp); at least 2 liner cells"},
               {.name = "lobes",
                .kind = KeyKind::integer,
                .fallback = decl::value(2L),
                .range = decl::at_least(1),
                .meaning = "ovality: number of lobes n"},
               {.name = "angular_speed",
                .kind = KeyKind::number,
                .fallback = decl::value(0.0),
                .unit = "rad/s",
                .range = decl::finite(),
                .meaning = "the profile turns: angle(t) = angle + angular_speed t"},
               {.name = "rate",
                .kind = KeyKind::number,
                .fallback = decl::absent("none: constant height"),
                .unit = "m/s",
                .range = decl::finite(),
                .meaning = "the height grows as rate (t - start) from 0, capped at height if given"},
               {.name = "start",
                .kind = KeyKind::number,
                .fallback = decl::value(0.0, "0 (with rate)"),
                .unit = "s",
                .range = decl::finite(),
                .meaning = "time the growth starts (only with rate)"},
               {.name = "dx",
                .kind = KeyKind::number,
                .fallback = decl::value(0.0),
                .unit = "m",
                .range = decl::finite(),
                .meaning = "offset: x displacement of the casing centre"},
               {.name = "dy",
                .kind = KeyKind::number,
                .fallback = decl::value(0.0),
                .unit = "m",
                .range = decl::finite(),
                .meaning = "offset: y displacement of the casing centre"},
               {.name = "vx",
                .kind = KeyKind::number,
                .fallback = decl::value(0.0),
                .unit = "m/s",
                .range = decl::finite(),
                .meaning = "offset: x velocity of the casing centre"},
               {.name = "vy",
                .kind = KeyKind::number,
                .fallback = decl::value(0.0),
                .unit = "m/s",
                .range = decl::finite(),
                .meaning = "offset: y velocity of the casing centre"}},
      .rules = {"offset takes dx, dy, vx, vy only; the other kinds take angle, angular_speed, "
                "rate, start and their own keys",
                "width + fall <= 2 pi (ramp)"}};
  return d;
}

}  // namespace rub
