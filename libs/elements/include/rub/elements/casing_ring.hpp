#pragma once
// CasingRing: the flexible casing of the tip-contact element (paper "Enhanced
// Snubbing Model", Fig 2) as a ring of M casing nodes at given angles. The
// casing displacement at a contact angle phi is the linear interpolation between
// the nearest pair of nodes bracketing phi (cyclic),
//   u_c(phi) = N_a(phi) u_a + N_b(phi) u_b,   N_a = 1 - w, N_b = w,
//   w = (phi - alpha_a) / (alpha_b - alpha_a),
// and the casing forces go back with the same weights (the transpose, so the
// coupling conserves virtual work). The pair is found by index arithmetic on a
// bucket table built at construction: O(1) per lookup, no allocation, so the
// cost per contact does not grow with the ring size.

#include <string>
#include <vector>

#include "rub/elements/element.hpp"

namespace rub {

// The interpolation at one angle: node positions a, b (0-based, in the order
// given), weights N_a, N_b and dN_b/dphi = -dN_a/dphi = 1 / (alpha_b - alpha_a).
struct RingWeights {
  Index a = -1, b = -1;
  double wa = 0.0, wb = 0.0;
  double dw = 0.0;  // 1/rad
};

class CasingRing {
 public:
  CasingRing() = default;
  // angles (rad, any values, distinct modulo 2 pi), >= 3 nodes. Throws InputError
  // naming `where`, `type` and the key "ring_angles" otherwise.
  CasingRing(const std::vector<double>& angles, const std::string& where, const std::string& type);
  Index size() const { return static_cast<Index>(angle_.size()); }
  bool empty() const { return angle_.empty(); }
  // The pair and weights at phi (rad, any value). Requires !empty().
  RingWeights weights(double phi) const;

 private:
  std::vector<double> angle_;  // sorted, relative to origin_, in [0, 2 pi)
  std::vector<Index> order_;   // original positions of the sorted nodes
  double origin_ = 0.0;
  std::vector<Index> bucket_;
  double bucket_width_ = 1.0;
};

}  // namespace rub
