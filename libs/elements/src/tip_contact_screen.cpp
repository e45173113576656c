// TipContact's broad phase: per evaluation, bounds of the rotor, casing and
// blade motion, from which a point is proved open -- its free incursion E cannot
// exceed the law's open_below() -- without its kinematics or the law, so the
// cost of an evaluation follows the points in or near contact (tip_contact.hpp).
//
// The bound (tip_contact.hpp's E, point p of blade k, d its tip displacement
// relative to the casing centre, u the rotor node's in-plane displacement less the
// centre node's, r = |h_p| |(rx, ry)| + sum_n |W_pn| |u_kn| the rest of d_xy):
//   e_r . d <= e_r . u + r,  |d_xy| <= |u| + r  (e_r = e_r(phi_kp))
//   rho - R_p = (2 R_p e_r . d + |d_xy|^2) / (rho + R_p) <= max(0, e_r . d + |d_xy|^2 / (2 R_p))
//     (the numerator >= 0 means rho >= R_p; the projection: e_r . d itself)
//   |d_z|  <= |z_rotor| + R_p |(rx, ry)| + sum_n |W_pn| |u_kn| + |z_centre|
//     (the blade map Rot Lambda Q is a rotation: |T_B q_B| <= sum |W_pn| |u_kn|)
//   -w_c <= max over ring nodes |u_xy| (the ring weights are convex), u_c,z likewise
//   h(phi_c, t) <= the sum over the profiles of their largest reduction, a localised
//     one (high_spot, ramp, segment) only where its support comes within the
//     point's angular reach |phi_c - phi_kp| <= asin(|d_xy| / R_p) <= (pi / 2) |d_xy| / R_p
//   E <= |d_xy| - clearance + h + max|u_c,xy| + |tan alpha| (max|u_c,z| + |d_z|).
// A point is skipped when that bound plus a round-off margin is <= open_below();
// the law's answer there is TipLoad{} with nothing written (tip_normal_law.hpp),
// exactly what the full path gives, so forces, Jacobians, history and probes are
// bit-identical. A law with open_below() = -infinity (a liner's cursors) turns the
// broad phase off, and so does TipContactParams::broad_phase = false.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "rub/elements/tip_contact.hpp"
#include "tip_contact_work.hpp"

namespace rub {

using detail::TipAngles;
using detail::TipScreen;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kReachMargin = 1e-6;  // rad added to every angular reach
constexpr double kRelativeMargin = 1e-9;
constexpr double kAbsoluteMargin = 1e-12;  // m

inline double value(Index j, ConstVec x) { return j >= 0 ? x[j] : 0.0; }
inline double norm_xy(const NodeRows& n, ConstVec x) { return std::hypot(value(n.x, x), value(n.y, x)); }
inline double norm3(const NodeRows& n, ConstVec x) {
  const double a = value(n.x, x), b = value(n.y, x), c = value(n.z, x);
  return std::sqrt(a * a + b * b + c * c);
}

}  // namespace

void TipContact::screen(const Step& step, ConstVec q, TipScreen* s) const {
  s->on = false;
  const double open = law_->open_below();
  if (!broad_phase_ || !(open > -std::numeric_limits<double>::infinity())) return;
  const double t = step.to.t;
  s->ux = s->uy = s->rotor_z = s->tilt = 0.0;
  if (has_rotor_) {
    s->ux = value(rotor_.x, q), s->uy = value(rotor_.y, q);
    s->rotor_z = std::abs(value(rotor_.z, q));
    s->tilt = std::hypot(value(rotor_.rx, q), value(rotor_.ry, q));
  }
  if (centre_local_) {
    s->ux -= value(centre_local_->x, q), s->uy -= value(centre_local_->y, q);
    s->rotor_z += std::abs(value(centre_local_->z, q));
  }
  s->u = std::hypot(s->ux, s->uy);
  double ring_xy = 0.0, ring_z = 0.0;
  for (const NodeRows& n : ring_local_) {
    ring_xy = std::max(ring_xy, norm_xy(n, q));
    ring_z = std::max(ring_z, std::abs(value(n.z, q)));
  }
  s->casing = ring_xy + std::abs(tan_hade_) * ring_z;
  // The largest blade tip displacement bounds every point's angular reach.
  double blade = 0.0;
  for (const NodeRows& n : tip_local_) blade = std::max(blade, norm3(n, q));
  const double dxy = s->u + max_axial_ * s->tilt + max_weight_sum_ * blade;
  const double reach =
      min_radius_ == std::numeric_limits<double>::infinity()
          ? 0.0
          : (dxy >= min_radius_ ? kPi : 0.5 * kPi * dxy / min_radius_) + kReachMargin;
  s->everywhere = 0.0;
  s->windows = 0;
  double scale = dxy + clearance_ + s->casing;
  for (const CasingProfileParams& p : profile_.params()) {
    double height = 0.0, centre = 0.0, half = kPi;
    if (p.kind == ProfileKind::offset) {
      height = std::hypot(p.dx + p.vx * t, p.dy + p.vy * t);
    } else {
      const double h = CasingProfile::height_at(p, t);
      if (!std::isfinite(h)) return;  // no bound: evaluate every point
      centre = p.angle + p.angular_speed * t;
      switch (p.kind) {
        case ProfileKind::high_spot:
        case ProfileKind::segment:
          height = std::max(h, 0.0), half = 0.5 * p.width;
          break;
        case ProfileKind::ramp:
          height = std::max(h, 0.0), half = 0.5 * (p.width + p.fall), centre += half;
          break;
        case ProfileKind::ovality:
        case ProfileKind::offset:
          height = std::abs(h);
          break;
      }
    }
    scale += height;
    if (height == 0.0) continue;
    const double window = half + reach;
    if (window >= kPi || s->windows == detail::kTipMaxWindows) {
      s->everywhere += height;
      continue;
    }
    TipScreen::Window& w = s->window[s->windows++];
    w.c = std::cos(centre), w.s = std::sin(centre);
    w.cos_reach = std::cos(window);
    w.height = height;
  }
  s->threshold = open - kAbsoluteMargin - kRelativeMargin * scale;
  s->on = std::isfinite(s->threshold) && std::isfinite(scale);
}

bool TipContact::clear(const TipScreen& s, const TipAngles& a, ConstVec q, int i) const {
  if (!s.on) return false;
  const Point& pt = points_[size_t(i)];
  double blade = 0.0;
  if (tip_nodes_ > 0) {
    const int k = pt.blade;
    for (int n = 0; n < tip_nodes_; ++n) {
      const double wgt = weights_[size_t(pt.track * tip_nodes_ + n)];
      if (wgt != 0.0) blade += std::abs(wgt) * norm3(tip_local_[size_t(k * tip_nodes_ + n)], q);
    }
  }
  const double rest = std::abs(pt.axial) * s.tilt + blade;
  const double cp = a.c * pt.cos_offset - a.s * pt.sin_offset;
  const double sp = a.s * pt.cos_offset + a.c * pt.sin_offset;
  const double dr = cp * s.ux + sp * s.uy + rest, dxy = s.u + rest;
  const double gap = pt.projection ? dr : std::max(0.0, dr + dxy * dxy / (2.0 * pt.radius));
  // The projection has no tilt arm (no rotor rx, ry), so R_p |(rx, ry)| is 0 there.
  const double dz = s.rotor_z + (pt.projection ? 0.0 : pt.radius * s.tilt) + blade;
  double bound = gap - clearance_ + s.casing + std::abs(tan_hade_) * dz + s.everywhere;
  if (bound > s.threshold) return false;
  for (int j = 0; j < s.windows; ++j) {
    const TipScreen::Window& w = s.window[j];
    if (cp * w.c + sp * w.s >= w.cos_reach) bound += w.height;
  }
  return bound <= s.threshold;
}

}  // namespace rub

namespace rub {

int TipContact::proved_open(const Step& step, ConstVec q, std::span<unsigned char> open) const {
  detail::TipScreen s;
  screen(step, q, &s);
  const TipAngles a(step);
  int n = 0;
  for (int i = 0; i < contact_points(); ++i) {
    open[size_t(i)] = clear(s, a, q, i) ? 1 : 0;
    n += open[size_t(i)];
  }
  return n;
}

}  // namespace rub
