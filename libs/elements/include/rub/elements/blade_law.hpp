#pragma once
// Radial laws of a blade contact point: the radial load P >= 0 a blade tip
// carries at a radial compression e (m, measured from the original unloaded
// length), for the tip-contact element and the liner's load balance (paper eq 8).
//
// - LinearPenaltyLaw: P = k max(0, e), history-free (the contact spring of a
//   dynamic blade, PHYSICS.md 11(b)).
// - PlasticRadialLaw: the paper's Fig 3 (PHYSICS.md section 1). A loading curve
//   P = L(e) (L(0) = 0; it may fall beyond yield) and one unloading curve
//   re-datumed to the origin, P = U(s) (U(0) = 0, strictly increasing, stiffer
//   than L at equal load on L's rising branch), both monotone C1 splines
//   (spline_table.hpp). The history holds the plastic set p (the zero-load
//   intercept of the current unload curve) and the peak compression e_peak:
//     e <= p:  P = 0 (the blade is p shorter);
//     else     P = min(L(e), U(e - p)).
//   Where L(e) <= U(e - p) the peak grows: the trial moves p to e - U^-1(L(e))
//   (the unload curve re-datumed through the new peak) and e_peak to e; elsewhere
//   the current unload curve serves rising and falling e alike and p is kept.
//   Two bounding speeds W0 < W1 with a curve pair each blend by the square law
//   s = (W^2 - W0^2)/(W1^2 - W0^2), clamped to [0, 1] (outside [W0, W1] the
//   nearest pair serves): L_W = (1 - s) L0 + s L1, U_W likewise at equal
//   deflection. p is material state: only the loading branch changes it (with
//   U_W^-1 at that moment); a change of speed never recomputes it. Tangents are
//   exact; k jumps at e_peak (where L and U meet) and at e = p.
// - Tip wear (optional, off by default) is a third history entry w_tip that the
//   liner subtracts from the incursion (liner_track.hpp says how it grows).
//
// Laws are immutable; their state lives in a BladeLawState owned by the caller.
// load() and advance() do not allocate.

#include <optional>
#include <string>

#include "rub/elements/spline_table.hpp"

namespace rub {

// History of one law instance (one blade contact point).
struct BladeLawState {
  double plastic = 0.0;   // p, m: zero-load intercept of the current unload curve
  double peak = 0.0;      // e_peak, m: largest compression reached on the loading curve
  double tip_wear = 0.0;  // w_tip, m: tip length lost to wear (liner_track.hpp)
};

class RadialLaw {
 public:
  virtual ~RadialLaw() = default;
  // Load P >= 0 at compression e and speed omega (rad/s) with the committed state;
  // *stiffness = dP/de when non-null.
  virtual double load(double e, double omega, const BladeLawState& committed,
                      double* stiffness) const = 0;
  // The state after a step that ends at compression e (the committed state when
  // e stays on the current unload curve or below p).
  virtual BladeLawState advance(double e, double omega, const BladeLawState& committed) const = 0;
  // True when advance() can change the state.
  virtual bool has_history() const = 0;
  // A compression past which the law is given by extrapolation only (the last
  // table row; infinity for a linear law): build checks sample [0, extent()].
  virtual double extent() const = 0;
  // Bounding speeds at which the law is given (equal for a single-speed law).
  virtual double omega_low() const { return 0.0; }
  virtual double omega_high() const { return 0.0; }
};

class LinearPenaltyLaw final : public RadialLaw {
 public:
  // stiffness > 0 (N/m); throws InputError naming `where` and "stiffness".
  explicit LinearPenaltyLaw(double stiffness, const std::string& where = "");
  double load(double e, double omega, const BladeLawState& committed,
              double* stiffness) const override;
  BladeLawState advance(double e, double omega, const BladeLawState& committed) const override {
    (void)e, (void)omega;
    return committed;
  }
  bool has_history() const override { return false; }
  double extent() const override;
  double stiffness() const { return k_; }

 private:
  double k_;
};

struct PlasticRadialLawParams {
  CurveTable loading, unloading;  // (e, P) and (s, P) at speed omega_0 (or the only speed)
  // A second pair at omega_1 > omega_0 for the square-law speed blend (both or neither).
  std::optional<CurveTable> loading_high{}, unloading_high{};
  double omega_0 = 0.0, omega_1 = 0.0;  // rad/s
  std::string where{};                  // "[element 3] blade_law" for messages
};

class PlasticRadialLaw final : public RadialLaw {
 public:
  // Build checks, each an InputError naming the table's file, line and key:
  // loading and unloading start at (0, 0); the unloading curve increases
  // strictly and its last row reaches at least the loading curve's largest load;
  // on the loading curve's rising branch the unloading curve is at least as stiff
  // at equal load (U' >= L'), else plasticity would shrink; omega_1 > omega_0 >= 0.
  explicit PlasticRadialLaw(const PlasticRadialLawParams& p);

  double load(double e, double omega, const BladeLawState& committed,
              double* stiffness) const override;
  BladeLawState advance(double e, double omega, const BladeLawState& committed) const override;
  bool has_history() const override { return true; }
  double extent() const override { return extent_; }
  double omega_low() const override { return w0_; }
  double omega_high() const override { return two_speeds_ ? w1_ : w0_; }

  // The blended curves at speed omega: L_W(e), U_W(s), U_W^-1(P) (P >= 0).
  double loading(double e, double omega, double* slope = nullptr) const;
  double unloading(double s, double omega, double* slope = nullptr) const;
  double unloading_inverse(double P, double omega) const;
  // Square-law weight s(omega) in [0, 1] (0 for a single-speed law).
  double speed_weight(double omega) const;

 private:
  struct Pair {
    MonotoneSpline loading, unloading;
  };
  static Pair build_pair(const CurveTable& loading, const CurveTable& unloading);
  // (1 - s) low(x) + s high(x) and its slope.
  static double blend(const MonotoneSpline& low, const MonotoneSpline& high, double s, double x,
                      double* slope);
  Pair low_, high_;
  bool two_speeds_ = false;
  double w0_ = 0.0, w1_ = 0.0, extent_ = 0.0;
};

}  // namespace rub
