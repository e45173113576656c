// [timedomain], [harmonic], [output]: one binding function per settings struct
// (STYLE.md 6). Defaults are recorded through the *_or getters so that the
// resolved case shows them. Keys and defaults are documented in
// data/examples/README.md.

#include "settings.hpp"

#include <cmath>

namespace rub::detail {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

void positive(const TomlParams& p, std::string_view key, double x) {
  if (!(x > 0.0) || !std::isfinite(x)) throw p.error(key, "must be > 0");
}
void non_negative(const TomlParams& p, std::string_view key, double x) {
  if (!(x >= 0.0) || !std::isfinite(x)) throw p.error(key, "must be >= 0");
}
int at_least(const TomlParams& p, std::string_view key, long x, long lo) {
  if (x < lo) throw p.error(key, "must be >= " + std::to_string(lo));
  if (x > 1000000000L) throw p.error(key, "is too large");
  return static_cast<int>(x);
}

}  // namespace

void bind_timedomain(const TomlParams& p, CasePurpose purpose, MarcherOptions* o,
                     double* duration) {
  const std::string scheme = p.string_or("scheme", "generalized-alpha");
  if (scheme == "generalized-alpha") o->scheme = Scheme::generalized_alpha;
  else if (scheme == "hht") o->scheme = Scheme::hht;
  else if (scheme == "newmark") o->scheme = Scheme::newmark;
  else throw p.error("scheme", "expected one of generalized-alpha, hht, newmark");
  o->rho_inf = p.number_or("rho_inf", o->rho_inf);
  if (!(o->rho_inf >= 0.0 && o->rho_inf <= 1.0)) throw p.error("rho_inf", "must be in [0, 1]");
  o->tolerance = p.number_or("tolerance", o->tolerance);
  positive(p, "tolerance", o->tolerance);
  o->dt_max = p.number_or("dt_max", o->dt_max);
  positive(p, "dt_max", o->dt_max);
  o->dt_min = p.number_or("dt_min", o->dt_min);
  positive(p, "dt_min", o->dt_min);
  if (!(o->dt_min <= o->dt_max)) throw p.error("dt_min", "must be <= dt_max");
  o->dt_initial = p.number_or("dt_initial", o->dt_initial);
  non_negative(p, "dt_initial", o->dt_initial);
  if (o->dt_initial > o->dt_max) throw p.error("dt_initial", "must be <= dt_max");
  o->adaptive = p.boolean_or("adaptive", o->adaptive);
  o->condensed_newton = p.boolean_or("condensed_newton", o->condensed_newton);
  o->max_newton_iterations = at_least(
      p, "max_newton_iterations", p.integer_or("max_newton_iterations", o->max_newton_iterations), 1);
  *duration = 0.0;
  if (purpose == CasePurpose::transient || p.has("duration")) {
    *duration = p.number("duration");
    positive(p, "duration", *duration);
  }
  try {
    o->validate();
  } catch (const InputError& e) {
    throw p.table_error(e.what());
  }
}

void bind_harmonic(const TomlParams& p, HarmonicSettings* h) {
  h->harmonics = at_least(p, "harmonics", p.integer_or("harmonics", h->harmonics), 1);
  long smallest = 1;
  while (smallest < 4L * h->harmonics) smallest *= 2;
  h->samples = at_least(p, "samples", p.integer_or("samples", smallest), 2L * h->harmonics + 1);
  h->nu = at_least(p, "nu", p.integer_or("nu", h->nu), 1);

  // A speed range: exactly one pair of from_/to_ keys in Hz, rad/s or rpm.
  struct Unit {
    const char* from;
    const char* to;
    double to_rad_s;
  };
  const Unit units[] = {{"from_hz", "to_hz", kTwoPi}, {"from_omega", "to_omega", 1.0},
                        {"from_rpm", "to_rpm", kTwoPi / 60.0}};
  const Unit* unit = nullptr;
  for (const Unit& u : units) {
    const bool f = p.has(u.from), t = p.has(u.to);
    if (f != t) throw p.error(f ? u.from : u.to, std::string("needs ") + (f ? u.to : u.from));
    if (!f) continue;
    if (unit) throw p.error(u.from, std::string("give one speed range only (already ") + unit->from + ")");
    unit = &u;
  }
  h->continuation = unit != nullptr;
  if (unit) {
    const double from = p.number(unit->from), to = p.number(unit->to);
    non_negative(p, unit->from, from);
    non_negative(p, unit->to, to);
    if (from == to) throw p.error(unit->to, std::string("must differ from ") + unit->from);
    h->omega_from = from * unit->to_rad_s;
    h->omega_to = to * unit->to_rad_s;
    // step, min_step, max_step are in the unit of the range.
    const double step = p.number_or("step", std::abs(to - from) / 100.0);
    positive(p, "step", step);
    const double min_step = p.number_or("min_step", step / 1000.0);
    positive(p, "min_step", min_step);
    const double max_step = p.number_or("max_step", 10.0 * step);
    positive(p, "max_step", max_step);
    if (!(min_step <= step)) throw p.error("min_step", "must be <= step");
    if (!(max_step >= step)) throw p.error("max_step", "must be >= step");
    h->step = step * unit->to_rad_s;
    h->min_step = min_step * unit->to_rad_s;
    h->max_step = max_step * unit->to_rad_s;
  } else {
    for (const char* key : {"step", "min_step", "max_step"})
      if (p.has(key))
        throw p.error(key, "only meaningful with a speed range (from_hz/to_hz, "
                           "from_omega/to_omega or from_rpm/to_rpm)");
  }
  h->max_points = at_least(p, "max_points", p.integer_or("max_points", h->max_points), 1);
  h->tolerance = p.number_or("tolerance", h->tolerance);
  positive(p, "tolerance", h->tolerance);
  h->max_iterations =
      at_least(p, "max_iterations", p.integer_or("max_iterations", h->max_iterations), 1);
  h->stability = p.string_or("stability", h->stability);
  if (h->stability != "floquet" && h->stability != "hill" && h->stability != "none")
    throw p.error("stability", "expected one of floquet, hill, none");
}

}  // namespace rub::detail
