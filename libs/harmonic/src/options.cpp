// HarmonicOptions::validate and HarmonicSummary::brief.

#include <cmath>
#include <sstream>

#include "rub/harmonic/options.hpp"
#include "rub/model/error.hpp"

namespace rub {
namespace {

std::string number(double x) {
  std::ostringstream s;
  s.precision(12);
  s << x;
  return s.str();
}

[[noreturn]] void bad(const std::string& key, double value, const std::string& what) {
  throw InputError("[harmonic] " + key + " = " + number(value) + ": " + what);
}

void finite_non_negative(const std::string& key, double value) {
  if (!std::isfinite(value) || value < 0.0) bad(key, value, "must be finite and >= 0");
}

}  // namespace

int HarmonicOptions::resolved_samples(bool smooth) const {
  if (samples > 0) return samples;
  int n = 4;
  if (smooth) {
    while (n <= 4 * harmonics) n *= 2;
  } else {
    while (n < 16 * harmonics) n *= 2;
  }
  return n;
}

void HarmonicOptions::validate() const {
  if (harmonics < 1) bad("harmonics", harmonics, "must be >= 1");
  if (harmonics > 4096) bad("harmonics", harmonics, "must be <= 4096");
  if (samples != 0 && samples <= 2 * harmonics)
    bad("samples", samples, "must be 0 (automatic) or > 2 * harmonics = " +
                                std::to_string(2 * harmonics));
  if (nu < 1) bad("nu", nu, "must be >= 1");
  if (!(tolerance > 0.0) || !(tolerance < 1.0)) bad("tolerance", tolerance, "must be in (0, 1)");
  finite_non_negative("absolute_tolerance", absolute_tolerance);
  if (max_iterations < 1) bad("max_iterations", max_iterations, "must be >= 1");
  if (!std::isfinite(from_omega) || from_omega < 0.0)
    bad("from_omega", from_omega, "must be finite and >= 0");
  if (!std::isfinite(to_omega) || to_omega < 0.0)
    bad("to_omega", to_omega, "must be finite and >= 0");
  finite_non_negative("step", step);
  finite_non_negative("min_step", min_step);
  finite_non_negative("max_step", max_step);
  if (min_step > 0.0 && max_step > 0.0 && min_step > max_step)
    bad("min_step", min_step, "must be <= max_step = " + number(max_step));
  if (step > 0.0 && max_step > 0.0 && step > max_step)
    bad("step", step, "must be <= max_step = " + number(max_step));
  if (max_points < 1) bad("max_points", max_points, "must be >= 1");
  if (target_iterations < 1) bad("target_iterations", target_iterations, "must be >= 1");
  if (!(max_tangent_angle > 0.0) || max_tangent_angle > 3.14159)
    bad("max_tangent_angle", max_tangent_angle, "must be in (0, pi) rad");
  finite_non_negative("amplitude_scale", amplitude_scale);
  if (hill_max_size < 0) bad("hill_max_size", hill_max_size, "must be >= 0");
  if (hill_eigenvalues < 2) bad("hill_eigenvalues", hill_eigenvalues, "must be >= 2");
  if (shooting_steps < 0) bad("shooting_steps", shooting_steps, "must be >= 0 (0: 16 N)");
  finite_non_negative("stability_tolerance", stability_tolerance);
}

std::string HarmonicSummary::brief() const {
  std::ostringstream s;
  s << status << ": " << points << " point" << (points == 1 ? "" : "s") << ", " << turning_points
    << " turning point" << (turning_points == 1 ? "" : "s") << ", " << corrector_iterations
    << " corrector iterations, " << wall_time_s << " s";
  if (!message.empty()) s << " (" << message << ")";
  return s.str();
}

}  // namespace rub
