#include "rub/elements/load_balance.hpp"

#include <algorithm>
#include <cmath>

#include "element_support.hpp"

namespace rub {

CutLaw::CutLaw(const CurveTable& table) : hard_(false) {
  if (table.x.empty() || table.y.empty()) throw table.source.error("the cut law needs rows");
  if (table.y.front() != 0.0)
    throw table.source.error(0, "the first row must have cut depth 0 (its load is the threshold)");
  if (table.x.front() < 0.0) throw table.source.error(0, "the threshold load must be >= 0");
  curve_ = MonotoneSpline(table, Monotonicity::increasing);
  p0_ = curve_.x_front();
}

CutLaw CutLaw::linear(double threshold, double stiffness, const std::string& where) {
  detail::require_non_negative(where, "cut law", "threshold", threshold);
  detail::require_positive(where, "cut law", "stiffness", stiffness);
  CutLaw law;
  law.hard_ = false;
  law.p0_ = threshold;
  const double depth = 1e-3;  // any: two rows give a straight line
  law.curve_ = MonotoneSpline({threshold, threshold + stiffness * depth}, {0.0, depth},
                              Monotonicity::increasing);
  return law;
}

double CutLaw::depth(double P, double* slope) const {
  if (hard_ || P <= p0_) {
    if (slope) *slope = 0.0;
    return 0.0;
  }
  return curve_.value(P, slope);
}

double CutLaw::load(double delta, double* slope) const {
  RUB_DEMAND(!hard_, "the load of a hard cut law");
  return curve_.inverse(std::max(0.0, delta), slope);
}

Status solve_load_balance(const RadialLaw& blade, const BladeLawState& state, double omega,
                          const CutLaw& cut, double E, double d, LoadBalance* out) {
  LoadBalance& b = *out;
  b = LoadBalance{};
  const double p = state.plastic;
  b.compression = p;
  if (!std::isfinite(E) || !std::isfinite(d)) return Status::retry;
  if (E <= p) return Status::ok;  // open

  // On the casing: the tip sits d below the liner surface.
  const auto on_casing = [&](double e) {
    b.regime = LinerRegime::casing;
    b.compression = e;
    b.load = blade.load(e, omega, state, &b.blade_stiffness);
    b.cut = std::max(0.0, d);
    b.load_E = b.blade_stiffness;
    b.load_d = -b.blade_stiffness;
    b.cut_d = 1.0;
    b.erosion_load = b.load, b.erosion_E = b.load_E, b.erosion_d = b.load_d;
    if (cut.hard()) return;
    double k_l = 0.0;
    const double p_d = cut.load(b.cut, &k_l);
    if (b.load > p_d) b.erosion_load = p_d, b.erosion_E = 0.0, b.erosion_d = k_l;
  };

  if (d <= 0.0) {
    on_casing(E);
    return std::isfinite(b.load) ? Status::ok : Status::retry;
  }
  double k_e = 0.0;
  const double load_e = blade.load(E, omega, state, &k_e);
  if (cut.hard() || load_e <= cut.threshold()) {
    b.regime = LinerRegime::threshold;
    b.compression = E;
    b.load = load_e;
    b.blade_stiffness = k_e;
    b.load_E = k_e;
    b.erosion_load = load_e, b.erosion_E = k_e;
    return std::isfinite(b.load) ? Status::ok : Status::retry;
  }
  if (E - d > p && cut.depth(blade.load(E - d, omega, state, nullptr)) >= d) {
    on_casing(E - d);
    return std::isfinite(b.load) ? Status::ok : Status::retry;
  }

  // Cutting: the root of r(e) = e + D(B(e)) - E in [max(p, E - d), E].
  const auto residual = [&](double e, double* slope) {
    double kb = 0.0, dp = 0.0;
    const double cut_depth = cut.depth(blade.load(e, omega, state, &kb), &dp);
    *slope = 1.0 + dp * kb;
    return e + cut_depth;
  };
  double e = 0.0;
  if (!solve_increasing(residual, E, std::max(p, E - d), E, &e)) return Status::retry;
  b.regime = LinerRegime::cutting;
  b.compression = e;
  b.load = blade.load(e, omega, state, &b.blade_stiffness);
  double dp = 0.0;
  cut.depth(b.load, &dp);
  const double rp = 1.0 + dp * b.blade_stiffness;
  if (!(rp > 0.0) || !std::isfinite(b.load)) return Status::retry;
  b.cut = std::clamp(E - e, 0.0, d);
  b.load_E = b.blade_stiffness / rp;
  b.cut_E = dp * b.blade_stiffness / rp;
  b.erosion_load = b.load, b.erosion_E = b.load_E;
  return Status::ok;
}

void require_unique_balance(const RadialLaw& blade, const CutLaw& cut, const std::string& where) {
  if (cut.hard() || !std::isfinite(blade.extent())) return;
  constexpr int kSamples = 400;
  const BladeLawState virgin{};
  for (double omega : {blade.omega_low(), blade.omega_high()}) {
    for (int i = 0; i <= kSamples; ++i) {
      const double e = blade.extent() * i / kSamples;
      double kb = 0.0, dp = 0.0;
      const double P = blade.load(e, omega, virgin, &kb);
      cut.depth(P, &dp);
      if (!(1.0 + dp * kb > 0.0))
        throw InputError(
            where + ": the blade loading curve falls faster (slope " + detail::format_number(kb) +
            " at e = " + detail::format_number(e) +
            ") than the liner's cut law can follow (1/D' = " + detail::format_number(1.0 / dp) +
            "): the load balance of eq 8 would have several roots");
    }
  }
}

}  // namespace rub
