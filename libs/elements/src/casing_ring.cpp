#include "rub/elements/casing_ring.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "element_support.hpp"

namespace rub {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double wrap_positive(double x) {
  double y = std::fmod(x, kTwoPi);
  if (y < 0.0) y += kTwoPi;
  if (y >= kTwoPi) y = 0.0;
  return y;
}

}  // namespace

CasingRing::CasingRing(const std::vector<double>& angles, const std::string& w,
                       const std::string& type) {
  const size_t m = angles.size();
  if (m < 3)
    detail::bad_param(w, type, "ring_nodes", static_cast<double>(m), "a ring needs at least 3 nodes");
  for (double a : angles) detail::require_finite(w, type, "ring_angles", a);
  // Sort the nodes by angle measured from the first node's angle.
  origin_ = angles[0];
  std::vector<double> rel(m);
  for (size_t i = 0; i < m; ++i) rel[i] = wrap_positive(angles[i] - origin_);
  order_.resize(m);
  std::iota(order_.begin(), order_.end(), Index{0});
  std::sort(order_.begin(), order_.end(),
            [&rel](Index a, Index b) { return rel[size_t(a)] < rel[size_t(b)]; });
  angle_.resize(m);
  for (size_t i = 0; i < m; ++i) angle_[i] = rel[size_t(order_[i])];
  for (size_t i = 1; i < m; ++i)
    if (!(angle_[i] - angle_[i - 1] > 1e-12))
      detail::bad_param(w, type, "ring_angles", angles[size_t(order_[i])],
                        "two ring nodes share an angle");
  if (!(kTwoPi - angle_[m - 1] > 1e-12))
    detail::bad_param(w, type, "ring_angles", angles[size_t(order_[m - 1])],
                      "two ring nodes share an angle");
  // Bucket table: bucket b covers [b h, (b + 1) h); it holds the last sorted node
  // at or below its start, so a lookup walks forward over at most the nodes
  // inside one bucket (one step at most for an evenly spaced ring).
  const size_t nb = 4 * m;
  bucket_width_ = kTwoPi / static_cast<double>(nb);
  bucket_.resize(nb);
  size_t node = 0;
  for (size_t b = 0; b < nb; ++b) {
    const double start = static_cast<double>(b) * bucket_width_;
    while (node + 1 < m && angle_[node + 1] <= start) ++node;
    bucket_[b] = static_cast<Index>(node);
  }
}

RingWeights CasingRing::weights(double phi) const {
  const Index m = size();
  const double psi = wrap_positive(phi - origin_);
  size_t bucket = static_cast<size_t>(psi / bucket_width_);
  if (bucket >= bucket_.size()) bucket = bucket_.size() - 1;
  Index i = bucket_[bucket];
  while (i + 1 < m && angle_[size_t(i + 1)] <= psi) ++i;
  const Index next = i + 1 < m ? i + 1 : 0;
  const double lo = angle_[size_t(i)];
  const double hi = next == 0 ? kTwoPi : angle_[size_t(next)];
  RingWeights r;
  r.dw = 1.0 / (hi - lo);
  const double w = (psi - lo) / (hi - lo);
  r.a = order_[size_t(i)];
  r.b = order_[size_t(next)];
  r.wa = 1.0 - w;
  r.wb = w;
  return r;
}

}  // namespace rub
