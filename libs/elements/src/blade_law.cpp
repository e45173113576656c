#include "rub/elements/blade_law.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "element_support.hpp"

namespace rub {

LinearPenaltyLaw::LinearPenaltyLaw(double stiffness, const std::string& where) : k_(stiffness) {
  detail::require_positive(where, "blade law", "stiffness", stiffness);
}

double LinearPenaltyLaw::load(double e, double omega, const BladeLawState& committed,
                              double* stiffness) const {
  (void)omega, (void)committed;
  if (stiffness) *stiffness = e > 0.0 ? k_ : 0.0;
  return e > 0.0 ? k_ * e : 0.0;
}

double LinearPenaltyLaw::extent() const { return std::numeric_limits<double>::infinity(); }

PlasticRadialLaw::Pair PlasticRadialLaw::build_pair(const CurveTable& loading,
                                                    const CurveTable& unloading) {
  Pair pair{MonotoneSpline(loading, Monotonicity::any),
            MonotoneSpline(unloading, Monotonicity::increasing)};
  const MonotoneSpline& L = pair.loading;
  const MonotoneSpline& U = pair.unloading;
  if (L.x_front() != 0.0 || L.y_front() != 0.0)
    throw loading.source.error(0, "the loading curve must start at (0, 0)");
  for (std::size_t i = 0; i < L.rows(); ++i)
    if (L.y()[i] < 0.0) throw loading.source.error(i, "loads must be >= 0");
  if (U.x_front() != 0.0 || U.y_front() != 0.0)
    throw unloading.source.error(0, "the unloading curve (re-datumed) must start at (0, 0)");
  if (U.y_back() < L.y_max())
    throw unloading.source.error(
        U.rows() - 1, "the unloading curve must reach the largest load of the loading curve (" +
                          detail::format_number(L.y_max()) + ")");
  // Unloading stiffer than loading at equal load on the rising branch, sampled
  // at the rows and at 16 points inside every interval.
  constexpr int kSamples = 16;
  for (std::size_t i = 0; i + 1 < L.rows(); ++i) {
    for (int k = 0; k <= kSamples; ++k) {
      const double e = L.x()[i] + (L.x()[i + 1] - L.x()[i]) * k / kSamples;
      double dl = 0.0;
      const double P = L.value(e, &dl);
      if (!(dl > 0.0)) continue;
      double du = 0.0;
      const double s = U.inverse(P);
      U.value(s, &du);
      if (du < dl * (1.0 - 1e-9))
        throw unloading.source.error(
            U.nearest_row(s), "the unloading curve is softer than the loading curve at load " +
                                  detail::format_number(P) + " (slope " +
                                  detail::format_number(du) + " < " + detail::format_number(dl) +
                                  " of the loading curve at e = " + detail::format_number(e) +
                                  "): plasticity would shrink");
    }
  }
  return pair;
}

PlasticRadialLaw::PlasticRadialLaw(const PlasticRadialLawParams& p)
    : low_(build_pair(p.loading, p.unloading)), w0_(p.omega_0), w1_(p.omega_1) {
  const std::string type = "blade law";
  extent_ = low_.loading.x_back();
  if (p.loading_high.has_value() != p.unloading_high.has_value())
    throw InputError((p.where.empty() ? type : p.where) +
                     ": the second speed needs both a loading and an unloading curve");
  if (p.loading_high) {
    two_speeds_ = true;
    high_ = build_pair(*p.loading_high, *p.unloading_high);
    extent_ = std::max(extent_, high_.loading.x_back());
    detail::require_non_negative(p.where, type, "omega_0", w0_);
    detail::require_finite(p.where, type, "omega_1", w1_);
    if (!(w1_ > w0_)) detail::bad_param(p.where, type, "omega_1", w1_, "must be > omega_0");
  }
}

double PlasticRadialLaw::speed_weight(double omega) const {
  if (!two_speeds_) return 0.0;
  const double s = (omega * omega - w0_ * w0_) / (w1_ * w1_ - w0_ * w0_);
  return std::clamp(s, 0.0, 1.0);
}

double PlasticRadialLaw::blend(const MonotoneSpline& low, const MonotoneSpline& high, double s,
                               double x, double* slope) {
  if (s == 0.0) return low.value(x, slope);
  if (s == 1.0) return high.value(x, slope);
  double d0 = 0.0, d1 = 0.0;
  const double v = (1.0 - s) * low.value(x, &d0) + s * high.value(x, &d1);
  if (slope) *slope = (1.0 - s) * d0 + s * d1;
  return v;
}

double PlasticRadialLaw::loading(double e, double omega, double* slope) const {
  return blend(low_.loading, high_.loading, speed_weight(omega), e, slope);
}

double PlasticRadialLaw::unloading(double x, double omega, double* slope) const {
  return blend(low_.unloading, high_.unloading, speed_weight(omega), x, slope);
}

double PlasticRadialLaw::unloading_inverse(double P, double omega) const {
  const double s = speed_weight(omega);
  if (s == 0.0) return low_.unloading.inverse(P);
  if (s == 1.0) return high_.unloading.inverse(P);
  const double a = low_.unloading.inverse(P), b = high_.unloading.inverse(P);
  if (a == b) return a;
  double x = 0.0;
  solve_increasing([&](double y, double* d) { return unloading(y, omega, d); }, P, std::min(a, b),
                   std::max(a, b), &x);
  return x;
}

double PlasticRadialLaw::load(double e, double omega, const BladeLawState& committed,
                              double* stiffness) const {
  if (e <= committed.plastic) {
    if (stiffness) *stiffness = 0.0;
    return 0.0;
  }
  double dl = 0.0, du = 0.0;
  const double l = loading(e, omega, &dl);
  const double u = unloading(e - committed.plastic, omega, &du);
  double P = l, k = dl;
  if (u < l) P = u, k = du;
  if (P <= 0.0) P = 0.0, k = 0.0;
  if (stiffness) *stiffness = k;
  return P;
}

BladeLawState PlasticRadialLaw::advance(double e, double omega,
                                        const BladeLawState& committed) const {
  BladeLawState next = committed;
  if (e <= committed.plastic) return next;
  const double l = loading(e, omega);
  const double u = unloading(e - committed.plastic, omega);
  if (l > u) return next;  // on the current unload curve
  next.plastic = std::max(committed.plastic, e - unloading_inverse(std::max(0.0, l), omega));
  next.peak = std::max(committed.peak, e);
  return next;
}

}  // namespace rub
