// Scheme coefficients, option checks and the summary's one-line form.

#include "scheme.hpp"

#include <cmath>
#include <sstream>

#include "rub/model/error.hpp"

namespace rub {
namespace detail {

SchemeCoefficients SchemeCoefficients::from(Scheme scheme, double rho) {
  SchemeCoefficients c;
  switch (scheme) {
    case Scheme::generalized_alpha:
      c.am = (2.0 * rho - 1.0) / (rho + 1.0);
      c.af = rho / (rho + 1.0);
      break;
    case Scheme::hht:
      c.am = 0.0;
      c.af = (1.0 - rho) / (1.0 + rho);
      break;
    case Scheme::newmark:
      c.am = 0.0;
      c.af = 0.0;
      break;
  }
  c.gamma = 0.5 - c.am + c.af;
  const double s = 1.0 - c.am + c.af;
  c.beta = 0.25 * s * s;
  c.error = c.beta - 0.5 * c.gamma + 1.0 / 12.0;
  return c;
}

const char* scheme_name(Scheme scheme) {
  switch (scheme) {
    case Scheme::generalized_alpha: return "generalized-alpha";
    case Scheme::hht: return "hht";
    case Scheme::newmark: return "newmark";
  }
  return "?";
}

}  // namespace detail

namespace {

std::string number(double x) {
  std::ostringstream s;
  s.precision(12);
  s << x;
  return s.str();
}

[[noreturn]] void bad(const char* key, double value, const std::string& what) {
  throw InputError(std::string("[timedomain] ") + key + " = " + number(value) + ": " + what);
}

}  // namespace

void MarcherOptions::validate() const {
  if (!(rho_inf >= 0.0 && rho_inf <= 1.0)) bad("rho_inf", rho_inf, "must be in [0, 1]");
  if (scheme == Scheme::hht && rho_inf < 0.5)
    bad("rho_inf", rho_inf, "must be in [0.5, 1] for the hht scheme (alpha in [0, 1/3])");
  if (!(tolerance > 0.0) || !std::isfinite(tolerance)) bad("tolerance", tolerance, "must be > 0");
  if (!(dt_max > 0.0) || !std::isfinite(dt_max)) bad("dt_max", dt_max, "must be > 0");
  if (!(dt_min > 0.0) || !(dt_min <= dt_max)) bad("dt_min", dt_min, "must be > 0 and <= dt_max");
  if (!(dt_initial >= 0.0) || !(dt_initial <= dt_max))
    bad("dt_initial", dt_initial, "must be >= 0 and <= dt_max (0: dt_max / 16)");
  if (max_newton_iterations < 1)
    bad("max_newton_iterations", max_newton_iterations, "must be >= 1");
  if (!(newton_tolerance > 0.0) || !(newton_tolerance < 1.0))
    bad("newton_tolerance", newton_tolerance, "must be in (0, 1)");
  if (!(displacement_scale >= 0.0) || !std::isfinite(displacement_scale))
    bad("displacement_scale", displacement_scale, "must be >= 0");
  if (!(dt_event >= 0.0) || !(dt_event <= dt_max))
    bad("dt_event", dt_event, "must be >= 0 and <= dt_max (0: dt_max / 8)");
  if (!(force_change >= 0.0) || !std::isfinite(force_change))
    bad("force_change", force_change, "must be >= 0 (0: no limit)");
  if (!(error_time >= 0.0) || !std::isfinite(error_time))
    bad("error_time", error_time, "must be >= 0 (0: error per step)");
  if (quiet_steps < 1) bad("quiet_steps", quiet_steps, "must be >= 1");
  if (!(omega_refresh > 0.0) || !std::isfinite(omega_refresh))
    bad("omega_refresh", omega_refresh, "must be > 0");
  if (cache_size < 1) bad("cache_size", cache_size, "must be >= 1");
  if (dense_limit < 0) bad("dense_limit", static_cast<double>(dense_limit), "must be >= 0");
  if (condensed_sparse_above < 0)
    bad("condensed_sparse_above", static_cast<double>(condensed_sparse_above), "must be >= 0");
}

std::string MarcherSummary::brief() const {
  std::ostringstream s;
  s << status;
  if (!message.empty()) s << " (" << message << ")";
  s << ": t = " << t_end << " s, " << steps << " steps, " << rejected_steps << " rejected, "
    << newton_iterations << " Newton iterations, " << factorizations << " factorisations, "
    << wall_time_s << " s";
  return s.str();
}

}  // namespace rub
