// One HB point and pseudo-arclength continuation over speed (see continuation.hpp).

#include "rub/harmonic/continuation.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "rub/harmonic/jacobian.hpp"
#include "rub/harmonic/stability.hpp"

namespace rub {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string number(double x) {
  std::ostringstream s;
  s.precision(8);
  s << x;
  return s.str();
}

void finish(HarmonicSummary* s, HarmonicSystem& system, Clock::time_point t0) {
  s->wall_time_s = seconds_since(t0);
  s->samples = system.samples();
  s->aft_time_s = system.stats().aft_s;
  s->linear_time_s = system.stats().linear_s;
  s->receptance = system.linear_part().method_name();
  s->linear_setup_s = system.linear_part().setup_seconds();
  s->residual_evaluations = system.stats().residuals;
  s->jacobian_evaluations = system.stats().jacobians;
}

// Unit tangent in z = (kappa x, omega) at a point, oriented along `previous`: the
// solution of [[J / kappa, dr/domega], [previous^T]] t = (0, 1), i.e. the bordered
// [[J, kappa dr/domega], [previous^T]] of the structured Jacobian (jacobian.hpp),
// regular at turning points.
bool tangent_at(HarmonicSystem& system, const Eigen::VectorXd& x, double omega, double kappa,
                const Eigen::VectorXd& previous, Eigen::VectorXd* tangent) {
  const Index dim = system.unknowns();
  Eigen::VectorXd r(dim), dw(dim);
  Eigen::Ref<Eigen::VectorXd> dwr(dw);
  HbJacobian jac;
  if (!system.evaluate_structured(x, omega, r, &jac, &dwr)) return false;
  const Eigen::VectorXd border = kappa * dw, px = previous.head(dim);
  if (!jac.factorize(&border, &px, previous[dim])) return false;
  Eigen::VectorXd t(dim + 1);
  double tw = 0.0;
  jac.solve(Eigen::VectorXd::Zero(dim), t.head(dim), 1.0, &tw);
  t[dim] = tw;
  if (!t.allFinite() || t.norm() == 0.0) return false;
  t.normalize();
  if (t.dot(previous) < 0.0) t = -t;
  *tangent = t;
  return true;
}

// A corner: a non-smooth turning point where two branches meet at an angle (a
// contact branch closing onto the free orbit at grazing), where the arclength
// hyperplane ahead of the last tangent t no longer cuts the branch. The mirrored
// predictor t_m = (t_x, -t_omega) keeps the trend of the coefficients and
// reverses the speed; a point is accepted when the corrector converges on the
// hyperplane orthogonal to t_m and the point is not back on the branch just
// followed. Steps from `ds` down to `ds_min` are tried.
bool pass_corner(HarmonicSystem& system, const Eigen::VectorXd& x, double omega,
                 const Eigen::VectorXd& tangent, double kappa, double ds, double ds_min,
                 double force_scale, const HarmonicOptions& options, Eigen::VectorXd* xn,
                 double* wn, Eigen::VectorXd* tn, double* step, CorrectorResult* cn) {
  const Index dim = system.unknowns();
  Eigen::VectorXd z(dim + 1);
  z.head(dim) = kappa * x;
  z[dim] = omega;
  Eigen::VectorXd mirror = tangent;
  mirror[dim] = -tangent[dim];
  mirror.normalize();
  for (double s = ds; s >= ds_min; s *= 0.5) {
    const Eigen::VectorXd zp = z + s * mirror;
    *xn = zp.head(dim) / kappa;
    *wn = zp[dim];
    if (!(*wn > 0.0)) continue;
    *cn = correct_arclength(system, xn, wn, mirror, zp, kappa, s, force_scale, options);
    if (!cn->converged) continue;
    Eigen::VectorXd d(dim + 1);
    d.head(dim) = kappa * *xn - z.head(dim);
    d[dim] = *wn - omega;
    const double len = d.norm();
    // Back on the branch just followed: d along -t.
    if (!(len > 0.0) || -d.dot(tangent) > 0.9 * len) continue;
    if (!tangent_at(system, *xn, *wn, kappa, d / len, tn)) continue;
    *step = s;
    return true;
  }
  return false;
}

}  // namespace

Solution make_solution(HarmonicSystem& system, const Eigen::VectorXd& x, double omega,
                       const CorrectorResult& corrector, const HarmonicOptions& options) {
  Solution s;
  s.omega = omega;
  s.harmonics = system.harmonics();
  s.nu = system.nu();
  s.coefficients = system.full_coefficients(x, omega);
  s.residual_norm = corrector.residual_norm;
  s.residual_scale = corrector.residual_scale;
  s.iterations = corrector.iterations;
  StabilityResult st;
  const StabilityMethod method = options.stability;
  if (method == StabilityMethod::hill || method == StabilityMethod::both)
    st = hill_stability(system, x, omega, options);
  if (method == StabilityMethod::shooting || (method == StabilityMethod::both && !st.computed))
    st = shooting_stability(system, s, options);
  s.stability_computed = st.computed;
  s.stable = st.computed ? st.stable : true;
  s.stability_method = st.computed ? st.method : "";
  s.floquet_multipliers = st.multipliers;
  s.floquet_exponents = st.exponents;
  return s;
}

// Fractions of a point's speed from which solve_point follows the branch up when
// the linear guess does not converge.
constexpr double kFallbackFractions[] = {0.5, 0.25};

HarmonicSummary solve_point(HarmonicSystem& system, double omega, const HarmonicOptions& options,
                            const PointCallback& on_point, const Eigen::VectorXd* start) {
  const auto t0 = Clock::now();
  HarmonicSummary summary;
  Eigen::VectorXd x = start ? *start : system.linear_start(omega);
  if (!system.prepare(omega, false)) {
    summary.status = "singular linear part";
    summary.message = system.message();
    finish(&summary, system, t0);
    return summary;
  }
  CorrectorResult c = correct_point(system, omega, &x, options);
  summary.corrector_iterations = c.iterations;
  std::string via;
  if (!c.converged && !start && system.unknowns() > 0) {
    // From the linear guess a strong rub point may not converge (the guess has the
    // free orbit's phase): follow the branch up from a fraction of the speed, where
    // the linear guess is closer, without stability on the way.
    HarmonicOptions path = options;
    path.stability = StabilityMethod::none;
    path.to_omega = omega;
    for (double fraction : kFallbackFractions) {
      path.from_omega = fraction * omega;
      Eigen::VectorXd end;
      const HarmonicSummary p = continuation(system, path, nullptr, &end);
      summary.corrector_iterations += p.corrector_iterations;
      if (!p.reached_end) continue;
      x = end;
      if (!system.prepare(omega, false)) break;
      const CorrectorResult cc = correct_point(system, omega, &x, options);
      summary.corrector_iterations += cc.iterations;
      if (!cc.converged) continue;
      c = cc;
      via = "reached by continuation from " + number(path.from_omega) + " rad/s (" +
            std::to_string(p.points) + " points, " + std::to_string(p.turning_points) +
            " turning points): the linear guess did not converge";
      break;
    }
  }
  if (!c.converged) {
    summary.status = "not converged";
    summary.message = "the point at omega = " + number(omega) + " rad/s did not converge: " +
                      c.message;
    if (!start && system.unknowns() > 0)
      summary.message += " (nor by continuation from " + number(kFallbackFractions[0]) + " and " +
                         number(kFallbackFractions[1]) + " of the speed)";
    finish(&summary, system, t0);
    return summary;
  }
  const auto ts = Clock::now();
  const Solution s = make_solution(system, x, omega, c, options);
  summary.stability_time_s = seconds_since(ts);
  if (on_point) on_point(s);
  summary.points = 1;
  summary.reached_end = true;
  summary.message = via;
  finish(&summary, system, t0);
  return summary;
}

HarmonicSummary continuation(HarmonicSystem& system, const HarmonicOptions& options,
                             const PointCallback& on_point, Eigen::VectorXd* last) {
  options.validate();
  const auto t0 = Clock::now();
  HarmonicSummary summary;
  const double from = options.from_omega, to = options.to_omega;
  const double range = std::abs(to - from);
  const double dir = to >= from ? 1.0 : -1.0;
  if (range == 0.0) return solve_point(system, from, options, on_point);
  const double ds0 = options.step > 0.0 ? options.step : range / 100.0;
  const double ds_max = options.max_step > 0.0 ? options.max_step : std::max(range / 10.0, ds0);
  const double ds_min = options.min_step > 0.0 ? options.min_step : ds0 / 1000.0;

  double stability_s = 0.0;
  auto emit = [&](const Eigen::VectorXd& x, double omega, const CorrectorResult& c) {
    const auto ts = Clock::now();
    const Solution s = make_solution(system, x, omega, c, options);
    stability_s += seconds_since(ts);
    if (on_point) on_point(s);
    ++summary.points;
  };
  auto stop = [&](const std::string& status, const std::string& message) {
    summary.status = status;
    summary.message = message;
    summary.stability_time_s = stability_s;
    finish(&summary, system, t0);
    return summary;
  };

  // The first point: the linear solution at from_omega, corrected at fixed speed.
  Eigen::VectorXd x = system.linear_start(from);
  if (!system.prepare(from, true)) return stop("singular linear part", system.message());
  CorrectorResult c = correct_point(system, from, &x, options);
  summary.corrector_iterations += c.iterations;
  if (!c.converged)
    return stop("not converged", "the first point at omega = " + number(from) +
                                     " rad/s did not converge: " + c.message);
  emit(x, from, c);
  double omega = from;
  double force_scale = c.residual_scale;

  const Index dim = system.unknowns();
  double amp = options.amplitude_scale;
  if (amp <= 0.0 && dim > 0) {
    // The largest coefficient of the linear response at nine speeds over the range.
    amp = x.cwiseAbs().maxCoeff();
    for (int i = 1; i <= 8; ++i) {
      const double w = from + (to - from) * i / 8.0;
      if (w > 0.0) amp = std::max(amp, system.linear_start(w).cwiseAbs().maxCoeff());
    }
  }
  if (!(amp > 0.0)) amp = 1.0;
  const double kappa = range / amp;

  Eigen::VectorXd guess = Eigen::VectorXd::Zero(dim + 1), tangent;
  guess[dim] = dir;
  if (!tangent_at(system, x, omega, kappa, guess, &tangent))
    return stop("continuation lost", "no tangent at the first point: " + system.message());

  double ds = std::min(ds0, ds_max);
  double ds_ok = ds;  // the last step that was accepted
  const double cos_max = std::cos(options.max_tangent_angle);
  Eigen::VectorXd z(dim + 1), zp(dim + 1), xn, tn;
  while (summary.points < options.max_points) {
    z.head(dim) = kappa * x;
    z[dim] = omega;
    zp = z + ds * tangent;
    xn = zp.head(dim) / kappa;
    double wn = zp[dim];
    CorrectorResult cn;
    bool ok = wn > 0.0;
    if (ok) {
      cn = correct_arclength(system, &xn, &wn, tangent, zp, kappa, ds, force_scale, options);
      summary.corrector_iterations += cn.iterations;
      ok = cn.converged && tangent_at(system, xn, wn, kappa, tangent, &tn);
      // A sharp turn is retried with a shorter step, unless the step cannot be
      // halved any more: the discrete AFT residual of a non-smooth law has real
      // kinks (a sample entering contact), where the tangent jumps at any step.
      if (ok && tn.dot(tangent) < cos_max && 0.5 * ds >= ds_min) ok = false;
    }
    bool corner = false;
    if (!ok) {
      ds *= 0.5;
      if (ds >= ds_min) continue;
      corner = pass_corner(system, x, omega, tangent, kappa, ds_ok, ds_min, force_scale, options,
                           &xn, &wn, &tn, &ds, &cn);
      if (!corner)
        return stop("continuation lost",
                    "the branch was lost after omega = " + number(omega) + " rad/s (step below "
                    "min_step = " + number(ds_min) + "): " + (cn.message.empty() ? system.message()
                                                                                 : cn.message));
      summary.corrector_iterations += cn.iterations;
    }
    const bool turned =
        corner || ((tn[dim] > 0.0) != (tangent[dim] > 0.0) && tn[dim] != 0.0);
    if ((wn - to) * dir > 0.0) {
      // Passed the end: land on to_omega at fixed speed from the interpolated state.
      const double f = (to - omega) / (wn - omega);
      Eigen::VectorXd xe = x + f * (xn - x);
      CorrectorResult ce = correct_point(system, to, &xe, options);
      summary.corrector_iterations += ce.iterations;
      if (ce.converged) emit(xe, to, ce);
      if (ce.converged && last) *last = xe;
      summary.reached_end = ce.converged;
      return stop("ok", ce.converged ? "" : "the last point at to_omega did not converge");
    }
    if ((wn - from) * dir < 0.0)
      return stop("ok", "the branch turned back below from_omega = " + number(from) + " rad/s");
    if (turned) {
      // omega where the tangent's omega-component vanishes, by linear interpolation
      // (at a corner: the last point before it).
      const double wt =
          corner ? omega : omega + (wn - omega) * tangent[dim] / (tangent[dim] - tn[dim]);
      ++summary.turning_points;
      if (corner) ++summary.corners;
      summary.turning_point_omegas.push_back(wt);
      summary.turning_point_indices.push_back(summary.points);
    }
    emit(xn, wn, cn);
    x = xn;
    omega = wn;
    tangent = tn;
    force_scale = std::max(cn.residual_scale, 1e-300);
    ds_ok = ds;
    const double grow = static_cast<double>(options.target_iterations) / std::max(cn.iterations, 1);
    ds = std::clamp(ds * std::clamp(grow, 0.5, 2.0), ds_min, ds_max);
  }
  return stop("ok", "stopped at max_points = " + std::to_string(options.max_points) +
                        " before to_omega");
}

HarmonicSummary run_harmonic(const LinearModel& model, std::vector<const Element*> elements,
                             const HarmonicOptions& options, const PointCallback& on_point) {
  HarmonicSystem system(model, std::move(elements), options);
  if (!options.is_continuation()) return solve_point(system, options.from_omega, options, on_point);
  return continuation(system, options, on_point);
}

}  // namespace rub
