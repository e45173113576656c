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

// The value of a string key among named choices; an unknown name is an error
// naming the key and the choices. The default is recorded under its name.
template <class Enum, size_t N>
Enum choice(const TomlParams& p, std::string_view key, Enum fallback,
            const std::pair<const char*, Enum> (&names)[N]) {
  const char* fallback_name = names[0].first;
  for (const auto& [name, value] : names)
    if (value == fallback) fallback_name = name;
  const std::string text = p.string_or(key, fallback_name);
  std::string list;
  for (size_t i = 0; i < N; ++i) {
    if (text == names[i].first) return names[i].second;
    list += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(names[i].first);
  }
  throw p.error(key, "must be " + list);
}

constexpr std::pair<const char*, CorrectorMethod> kCorrectors[] = {
    {"newton", CorrectorMethod::newton}, {"ceres", CorrectorMethod::ceres}};
constexpr std::pair<const char*, CorrectorSolver> kCorrectorSolvers[] = {
    {"auto", CorrectorSolver::automatic},
    {"dense_qr", CorrectorSolver::dense_qr},
    {"dense_normal_cholesky", CorrectorSolver::dense_normal_cholesky},
    {"sparse_normal_cholesky", CorrectorSolver::sparse_normal_cholesky}};
constexpr std::pair<const char*, StabilityMethod> kStabilityMethods[] = {
    {"hill", StabilityMethod::hill},
    {"shooting", StabilityMethod::shooting},
    {"both", StabilityMethod::both},
    {"none", StabilityMethod::none}};
constexpr std::pair<const char*, HillSorting> kHillSortings[] = {
    {"imaginary", HillSorting::imaginary}, {"symmetric", HillSorting::symmetric}};
constexpr std::pair<const char*, HillSolver> kHillSolvers[] = {
    {"automatic", HillSolver::automatic}, {"dense", HillSolver::dense}, {"arnoldi", HillSolver::arnoldi}};
constexpr std::pair<const char*, ReceptanceMethod> kReceptances[] = {
    {"automatic", ReceptanceMethod::automatic}, {"modal", ReceptanceMethod::modal},
    {"factorised", ReceptanceMethod::factorised}, {"sparse_lu", ReceptanceMethod::sparse_lu}};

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
  // Tuning; the marcher's validate() checks the ranges.
  o->newton_tolerance = p.number_or("newton_tolerance", o->newton_tolerance);
  o->displacement_scale = p.number_or("displacement_scale", o->displacement_scale);
  o->dt_event = p.number_or("dt_event", o->dt_event);
  o->force_change = p.number_or("force_change", o->force_change);
  o->locate_discontinuities = p.boolean_or("locate_discontinuities", o->locate_discontinuities);
  o->quiet_steps = at_least(p, "quiet_steps", p.integer_or("quiet_steps", o->quiet_steps), 1);
  o->omega_refresh = p.number_or("omega_refresh", o->omega_refresh);
  o->cache_size = at_least(p, "cache_size", p.integer_or("cache_size", o->cache_size), 1);
  o->dense_limit = at_least(p, "dense_limit", p.integer_or("dense_limit", static_cast<long>(o->dense_limit)), 0);
  *duration = 0.0;
  if (purpose == CasePurpose::transient || p.has("duration")) {
    *duration = p.number("duration");
    positive(p, "duration", *duration);
  }
  // error_time: seconds, or "duration" (the default): the tolerance then bounds the
  // error accumulated over the whole run, the run's global error relative to the peak.
  // Without a duration (rubhb, whose shooting uses fixed steps) the marcher's default.
  const toml::node* et = p.node("error_time");
  if (et != nullptr && !et->is_string()) {
    o->error_time = p.number("error_time");
  } else if (p.string_or("error_time", "duration") != "duration") {
    throw p.error("error_time", "expected a time in seconds (0: error per step) or \"duration\"");
  } else if (*duration > 0.0) {
    o->error_time = *duration;
  }
  try {
    o->validate();
  } catch (const InputError& e) {
    // "[timedomain] key = value: what": locate the key.
    const std::string m = e.what();
    const std::string prefix = "[timedomain] ";
    if (m.rfind(prefix, 0) == 0) {
      const std::string key = m.substr(prefix.size(), m.find(' ', prefix.size()) - prefix.size());
      throw InputError(p.locate(key) + ": " + m);
    }
    throw p.table_error(m);
  }
}

void bind_harmonic(const TomlParams& p, double omega0, HarmonicOptions* h) {
  const HarmonicOptions d;
  auto integer = [&](std::string_view key, int fallback) {
    const long x = p.integer_or(key, fallback);
    if (x < -1000000000L || x > 1000000000L) throw p.error(key, "is out of range");
    return static_cast<int>(x);
  };
  h->harmonics = integer("harmonics", d.harmonics);
  h->samples = integer("samples", d.samples);
  // AFT work arrays are samples x non-linear DOFs: bound them before any allocation.
  if (h->samples > (1L << 20)) throw p.error("samples", "must be <= 1048576 (2^20) per period");
  h->nu = integer("nu", d.nu);
  h->tolerance = p.number_or("tolerance", d.tolerance);
  h->absolute_tolerance = p.number_or("absolute_tolerance", d.absolute_tolerance);
  h->max_iterations = integer("max_iterations", d.max_iterations);
  h->corrector = choice(p, "corrector", d.corrector, kCorrectors);
  h->linear_solver = choice(p, "linear_solver", d.linear_solver, kCorrectorSolvers);
  h->sparse_jacobians = p.boolean_or("sparse_jacobians", d.sparse_jacobians);
  h->receptance = choice(p, "receptance", d.receptance, kReceptances);
  h->max_points = integer("max_points", d.max_points);
  h->target_iterations = integer("target_iterations", d.target_iterations);
  h->max_tangent_angle = p.number_or("max_tangent_angle", d.max_tangent_angle);
  h->amplitude_scale = p.number_or("amplitude_scale", d.amplitude_scale);
  h->stability = choice(p, "stability", d.stability, kStabilityMethods);
  h->hill_sorting = choice(p, "hill_sorting", d.hill_sorting, kHillSortings);
  h->hill_solver = choice(p, "hill_solver", d.hill_solver, kHillSolvers);
  h->hill_max_size = integer("hill_max_size", d.hill_max_size);
  h->hill_eigenvalues = integer("hill_eigenvalues", d.hill_eigenvalues);
  h->shooting_steps = integer("shooting_steps", d.shooting_steps);
  h->stability_tolerance = p.number_or("stability_tolerance", d.stability_tolerance);

  // A speed range: exactly one pair of from_/to_ keys in Hz, rad/s or rpm;
  // step, min_step, max_step (0: automatic) are in the unit of the range.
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
    if (unit)
      throw p.error(u.from, std::string("give one speed range only (already ") + unit->from + ")");
    unit = &u;
  }
  if (unit) {
    const double from = p.number(unit->from), to = p.number(unit->to);
    non_negative(p, unit->from, from);
    non_negative(p, unit->to, to);
    if (from == to) throw p.error(unit->to, std::string("must differ from ") + unit->from);
    h->from_omega = from * unit->to_rad_s;
    h->to_omega = to * unit->to_rad_s;
    h->step = p.number_or("step", 0.0) * unit->to_rad_s;
    h->min_step = p.number_or("min_step", 0.0) * unit->to_rad_s;
    h->max_step = p.number_or("max_step", 0.0) * unit->to_rad_s;
  } else {
    for (const char* key : {"step", "min_step", "max_step"})
      if (p.has(key))
        throw p.error(key, "only meaningful with a speed range (from_hz/to_hz, "
                           "from_omega/to_omega or from_rpm/to_rpm)");
    h->from_omega = h->to_omega = omega0;
  }
  try {
    h->validate();
  } catch (const InputError& e) {
    // "[harmonic] key = value: what": locate the key.
    const std::string m = e.what();
    const std::string prefix = "[harmonic] ";
    std::string key;
    if (m.rfind(prefix, 0) == 0) key = m.substr(prefix.size(), m.find(' ', prefix.size()) - prefix.size());
    const bool ranged = key == "step" || key == "min_step" || key == "max_step" ||
                        key == "from_omega" || key == "to_omega";
    throw InputError((key.empty() || (ranged && unit && unit->to_rad_s != 1.0) ? p.locate_table()
                                                                               : p.locate(key)) +
                     ": " + m);
  }
}

}  // namespace rub::detail
