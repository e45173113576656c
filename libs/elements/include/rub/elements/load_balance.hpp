#pragma once
// The liner's cut law and the radial load balance of paper eq 8 at one blade
// contact point (PHYSICS.md section 2).
//
// CutLaw: the liner characteristic "defining the incursion depth as a function
// of load", read as a cut DEPTH (never a rate times the solver's step:
// PHYSICS.md 11(a)): delta = D(P), 0 for P <= P0 (the no-wear threshold),
// strictly increasing above; from a table of (load, cut depth) rows whose first
// row (P0, 0) gives the threshold (a monotone spline, spline_table.hpp), or
// linear, delta = (P - P0)/k_L. A default-constructed CutLaw is infinitely hard
// (D = 0: the liner is never cut; the plain snub).
//
// Load balance: the free incursion E past the current (smoothed) liner surface
// is shared between the blade's compression e and the liner cut delta,
//   E = e + delta,  delta = min(D(B(e)), d),   P = B(e)
// (B: the blade's radial law with its committed state, blade_law.hpp; d: the
// remaining liner depth there). The unknown is e, the root of
//   r(e) = e + min(D(B(e)), d) - E,   r' = 1 + D'(B) B'(e) > 0,
// bracketed by [max(p, E - d), E], solved by safeguarded Newton
// (spline_table.hpp's solve_increasing). Regimes:
//   open       E <= p (the plastic set): P = 0;
//   threshold  B(E) <= P0: delta = 0, e = E, P = B(E);
//   cutting    delta = D(P) < d;
//   casing     D(B(E - d)) >= d: the tip sits on the casing, delta = d,
//              e = E - d, P = B(e); the erosion load ("calculated directly from
//              the residual depth") is P_L = min(P, D^-1(d)), the rest P - P_L
//              is direct casing load.
// The partial derivatives follow from the implicit function theorem on r = 0:
// dP/dE = k_b k_L/(k_b + k_L) when cutting (blade and liner in series, written
// k_b/(1 + D' k_b) so that D' = 0 is harmless), k_b at the threshold and on the
// casing, 0 open; dP/dd = -k_b on the casing (P = B(E - d)), 0 elsewhere.

#include "rub/elements/blade_law.hpp"
#include "rub/elements/element.hpp"
#include "rub/elements/spline_table.hpp"

namespace rub {

class CutLaw {
 public:
  // Infinitely hard: no cut at any load.
  CutLaw() = default;
  // Rows (P, delta): P >= 0 increasing strictly, delta increasing strictly from
  // 0 in the first row (its load is the threshold P0). Beyond the last row the
  // law continues with its end slope. Throws InputError naming the file, line and
  // key of a bad row.
  explicit CutLaw(const CurveTable& table);
  // delta = max(0, P - P0)/k_L; P0 >= 0, k_L > 0 (N/m).
  static CutLaw linear(double threshold, double stiffness, const std::string& where = "");

  bool hard() const { return hard_; }
  double threshold() const { return p0_; }
  // D(P) and D'(P) (0 at and below the threshold).
  double depth(double P, double* slope = nullptr) const;
  // D^-1(delta) for delta >= 0 (P0 at delta = 0) and its slope d P/d delta =
  // 1/D' (the liner stiffness k_L at that load). Not for a hard law.
  double load(double delta, double* slope = nullptr) const;

 private:
  bool hard_ = true;
  double p0_ = 0.0;
  MonotoneSpline curve_;  // delta(P) on [P0, ...)
};

enum class LinerRegime : unsigned char { open = 0, threshold = 1, cutting = 2, casing = 3 };

// Result of one load balance. Partials are with respect to E (the free
// incursion past the current liner surface) and d (the remaining depth there).
struct LoadBalance {
  LinerRegime regime = LinerRegime::open;
  double compression = 0.0;      // e, m (p when open: the unloaded blade)
  double load = 0.0;             // P, N
  double cut = 0.0;              // delta, m
  double erosion_load = 0.0;     // P_L, N (= P unless on the casing)
  double blade_stiffness = 0.0;  // k_b = B'(e)
  double load_E = 0.0, load_d = 0.0;
  double cut_E = 0.0, cut_d = 0.0;
  double erosion_E = 0.0, erosion_d = 0.0;
};

// Solves eq 8 for a blade with law `blade` (committed state `state`, speed
// omega) against a liner with law `cut` at free incursion E and remaining depth
// d >= 0. Return value: ok, or retry when Newton fails or a value is not finite.
// Does not allocate.
Status solve_load_balance(const RadialLaw& blade, const BladeLawState& state, double omega,
                          const CutLaw& cut, double E, double d, LoadBalance* out);

// Build check: the balance has one root for every incursion when r' > 0, which
// a falling blade curve can break (|B'| >= 1/D'). Samples the virgin law over
// [0, extent] at its bounding speeds; throws InputError naming `where` when
// 1 + D'(B) B' <= 0 somewhere.
void require_unique_balance(const RadialLaw& blade, const CutLaw& cut, const std::string& where);

}  // namespace rub
