#pragma once
// The one contact kernel (issue 9 item 3): the penalty normal law and the
// regularised Coulomb friction direction, shared by centreline_snub, the
// blade-tip contact element (tip_contact.hpp, and through it annular_snub) and
// the liner, so no element carries its own copy of the friction law.
//
// Normal (paper eqs 3-5 per contact): P = k max(E, 0), F_T = mu P.
// Friction (paper eqs 5-7 with the sign DESIGN.md corrects): the tangential force
// on the moving body (the rotor, a blade tip) is
//   F_fr = -F_T (s_t t + s_a a),
// t the tangent in the direction of rotation, a the second tangent of the contact
// surface (axial, or the cone's generator), s the friction direction:
//   sliding (default where the radius is known, PHYSICS.md 11(d)): regularised
//     Coulomb on the sliding velocity v = (v_t, v_a) of the body relative to the
//     surface, s = tanh(|v| / v_reg) v / |v| (smooth; in one dimension exactly
//     tanh(v_t / v_reg), the law of the earlier elements);
//   rotation (NLRGAP's fixed sense): s = (sign(Omega), 0).
// PenaltyLaw is the TipNormalLaw of a tip without a liner.

#include <string>

#include "rub/elements/tip_normal_law.hpp"

namespace rub {

// P = k max(E, 0) and F_T = mu P, with their derivatives d/dE.
struct PenaltyLoad {
  bool contact = false;
  double load = 0.0, friction = 0.0;    // N
  double dload = 0.0, dfriction = 0.0;  // N/m
};
PenaltyLoad penalty_load(double stiffness, double friction, double incursion);

enum class FrictionSense { sliding, rotation };

struct FrictionParams {
  FrictionSense sense = FrictionSense::sliding;
  double slip_velocity = 1e-3;  // v_reg, m/s, > 0
};

// The friction direction s and its derivatives with respect to (v_t, v_a).
struct FrictionDirection {
  double t = 0.0, a = 0.0;
  double dt_dvt = 0.0, dt_dva = 0.0, da_dvt = 0.0, da_dva = 0.0;
};
FrictionDirection friction_direction(const FrictionParams& p, double omega, double v_t,
                                     double v_a);

// The penalty as a TipNormalLaw (history-free): k per contact point, mu.
class PenaltyLaw final : public TipNormalLaw {
 public:
  // Throws InputError naming `where` and the key when k <= 0 or mu < 0.
  PenaltyLaw(double stiffness, double friction, const std::string& where = {});
  Status evaluate(const Step& step, const TipKinematics& in, const History* committed,
                  History* trial, TipLoad* out) const override;
  std::string describe() const override { return "penalty"; }
  // P = k max(E, 0): E <= 0 is open, and the penalty has no state.
  double open_below() const override { return 0.0; }
  double stiffness() const { return k_; }
  double friction() const { return mu_; }

 private:
  double k_, mu_;
};

}  // namespace rub
