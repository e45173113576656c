#include "rub/elements/contact_kernel.hpp"

#include <cmath>

#include "element_support.hpp"

namespace rub {

PenaltyLoad penalty_load(double stiffness, double friction, double incursion) {
  PenaltyLoad out;
  if (!(incursion > 0.0)) return out;
  out.contact = true;
  out.load = stiffness * incursion;
  out.friction = friction * out.load;
  out.dload = stiffness;
  out.dfriction = friction * stiffness;
  return out;
}

FrictionDirection friction_direction(const FrictionParams& p, double omega, double v_t,
                                     double v_a) {
  FrictionDirection s;
  if (p.sense == FrictionSense::rotation) {
    s.t = omega > 0.0 ? 1.0 : (omega < 0.0 ? -1.0 : 0.0);
    return s;
  }
  const double eps = p.slip_velocity;
  const double r = std::hypot(v_t, v_a);
  const double x = r / eps;
  // h = tanh(x) / r and g = h'(r) / r, so that s = h v and ds/dv = h I + g v v^T.
  double h, g;
  if (x < 1e-3) {
    const double x2 = x * x;
    h = (1.0 - x2 / 3.0) / eps;
    g = (-2.0 / 3.0 + 8.0 / 15.0 * x2) / (eps * eps * eps);
  } else {
    const double th = std::tanh(x);
    h = th / r;
    g = (x * (1.0 - th * th) - th) / (x * x * x * eps * eps * eps);
  }
  if (v_a == 0.0) {
    // One dimension: exactly the tanh law (bitwise as the earlier elements had it).
    s.t = std::tanh(v_t / eps);
    s.dt_dvt = (1.0 - s.t * s.t) / eps;
    s.da_dva = h;
    return s;
  }
  s.t = h * v_t;
  s.a = h * v_a;
  s.dt_dvt = h + g * v_t * v_t;
  s.dt_dva = g * v_t * v_a;
  s.da_dvt = s.dt_dva;
  s.da_dva = h + g * v_a * v_a;
  return s;
}

PenaltyLaw::PenaltyLaw(double stiffness, double friction, const std::string& where)
    : k_(stiffness), mu_(friction) {
  detail::require_positive(where, "penalty", "stiffness", stiffness);
  detail::require_non_negative(where, "penalty", "friction", friction);
}

Status PenaltyLaw::evaluate(const Step&, const TipKinematics& in, const History*, History*,
                            TipLoad* out) const {
  const PenaltyLoad l = penalty_load(k_, mu_, in.incursion);
  *out = TipLoad{};
  out->contact = l.contact;
  out->load = l.load;
  out->friction = l.friction;
  out->dload_dE = l.dload;
  out->dfriction_dE = l.dfriction;
  return Status::ok;
}

}  // namespace rub
