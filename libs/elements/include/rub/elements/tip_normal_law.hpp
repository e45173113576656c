#pragma once
// TipNormalLaw: the per-contact-point normal law behind the blade-tip contact
// element (tip_contact.hpp), the interface the blade radial law (PHYSICS.md
// section 1, paper Fig 3), the abradable liner (section 2, eq 8) and wipeout
// (section 3, Fig 6) plug into.
//
// The element owns the kinematics: for every contact point (blade k, point p on
// the tip) it computes the free incursion past the ORIGINAL liner surface
//   E = rho - R_L0 + h(phi_c, t) - w_c(phi_c) - zeta tan(alpha)     (PHYSICS.md 0, 5)
// (R_L0 = R_p + clearance without a liner), the casing-frame contact angle phi_c,
// and their gradients with respect to the element's DOFs. It asks the law for the
// radial load P >= 0, the friction load F_T >= 0 (the magnitude of the tangential
// force per unit 1/cos(alpha), see below), the liner cut depth delta and the
// wipeout force, with their partial derivatives with respect to E and phi_c; the
// element chains them to the DOFs, turns them into the tip force
//   F = P (-e_r + tan(alpha) e_z) + F_fr + F_w,
//   F_fr = -(F_T / cos(alpha)) s(v_slip)   (the friction kernel, contact_kernel.hpp)
// and sends it to rotor, blade tip nodes and casing (the casing never gets F_w).
// Without a liner the law is the linear penalty P = k max(E, 0), F_T = mu P
// (PenaltyLaw in contact_kernel.hpp); with one, F_T = mu_w P_L + mu_c P_C.
//
// One law object serves the whole stage (N blades x P points): evaluate() is
// called for EVERY point at every element evaluation (in contact or not, in point
// order 0 .. N P - 1, point = k P + p), so a law with bookkeeping (the liner's
// angle and depth at the last accepted step) sees every point move -- except
// points the element proves to have E <= open_below() (a law without such
// bookkeeping says so; those points are skipped, see open_below()).
//
// History: the element's History is the law's (initial_history()); the element
// has no state of its own. The law owns its layout: per-point state (the blade
// law's plastic set, the liner's cell bookkeeping) and per-track state (a ring of
// wear cells per contact point p). The marcher swaps trial and committed on
// acceptance, so begin_trial() must make `trial` equal to `committed` before the
// points write their changes; a law with large arrays does that by copying only
// what differs (PHYSICS.md section 7: the trial holds the changed cells, never a
// copy of the cell array per evaluation).

#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "rub/elements/element.hpp"

namespace rub {

// What the element tells the law about one contact point at step.to.
struct TipKinematics {
  int point = 0;            // k * points + p, in [0, blades * points)
  int blade = 0;            // k, from 0
  int track = 0;            // p, the contact point on the tip (one liner track per p)
  double incursion = 0.0;   // E, m: free incursion past the original liner surface (> 0: into it)
  double angle = 0.0;       // phi_c, rad: casing-frame contact angle, continuous in time
                            // (unwrapped: follows theta, not folded into (-pi, pi])
  double radius = 0.0;      // R_p, m: the point's nominal tip radius
  double tip_speed = 0.0;   // |Omega| R_p, m/s: the wipeout speed V
};

// The law's answer for one point. Partial derivatives are with respect to E and
// phi_c at fixed t (the element adds the chain to the DOFs). All zero while open.
struct TipLoad {
  bool contact = false;     // the point touches (P > 0 or delta > 0): contact events, probes
  double load = 0.0;        // P >= 0, N: radial load on the tip along -e_r(phi_c)
  double friction = 0.0;    // F_T >= 0, N: mu P, or mu_w P_L + mu_c P_C with a liner
  double cut = 0.0;         // delta >= 0, m: liner cut depth (0 without a liner)
  double wipeout_t = 0.0;   // F_w . e_t(phi_c), N: wipeout on the blade (0 without a liner)
  double wipeout_a = 0.0;   // F_w . e_z, N
  double dload_dE = 0.0, dload_dphi = 0.0;          // N/m, N/rad
  double dfriction_dE = 0.0, dfriction_dphi = 0.0;
  double dcut_dE = 0.0, dcut_dphi = 0.0;
  double dwipeout_t_dE = 0.0, dwipeout_t_dphi = 0.0;
  double dwipeout_a_dE = 0.0, dwipeout_a_dphi = 0.0;
};

class TipNormalLaw {
 public:
  virtual ~TipNormalLaw() = default;

  // The law's history for a stage of `blades` x `points` (nullptr: history-free,
  // as the penalty). Throws InputError if the law cannot serve that layout.
  virtual std::unique_ptr<History> initial_history(int blades, int points) const {
    (void)blades, (void)points;
    return nullptr;
  }

  // Called once per element evaluation that wants a trial history, before any
  // evaluate(): makes `trial` equal to `committed` (both from initial_history()).
  // Does not allocate; a law with large arrays copies only what differs.
  virtual void begin_trial(const History& committed, History* trial) const {
    trial->assign(committed);
  }

  // The load of one point at step.to.
  // Arguments:
  //   step       the step (t, theta, omega at step.from and step.to)
  //   in         the point's kinematics at step.to
  //   committed  the law's history at step.from (null for a history-free law)
  //   trial      the law's history at step.to, already begun (begin_trial); the
  //              law writes this point's changes; null: not wanted
  //   out        written whole
  // Return value: ok; retry (e.g. a cell skipped, the load balance failed: the
  //   solver shortens the step); fatal.
  // Notes: does not allocate; a point's answer depends only on `committed`,
  //   never on what other points wrote to `trial`.
  virtual Status evaluate(const Step& step, const TipKinematics& in, const History* committed,
                          History* trial, TipLoad* out) const = 0;

  // The element's broad phase (tip_contact.hpp): an incursion b such that a point
  // with E <= b gets TipLoad{} (open, no load), writes nothing to `trial` beyond
  // what begin_trial() made, and has no step_hint() wish, WHATEVER its committed
  // state and angle, so the element may skip the point without calling evaluate().
  // -infinity (the default): every point must be evaluated (a law with per-point
  // bookkeeping out of contact, as the liner's cursors).
  virtual double open_below() const { return -std::numeric_limits<double>::infinity(); }

  // The longest next step (s) this point wants, judged after an accepted step
  // (ContactPoints::step_hint); +infinity when it has no wish.
  virtual double step_hint(const Step& step, const TipKinematics& in,
                           const History* committed) const {
    (void)step, (void)in, (void)committed;
    return std::numeric_limits<double>::infinity();
  }

  // Extra probe channels per point, appended after the element's own
  // (names without the point prefix: "plastic_set"), and their values.
  virtual std::vector<std::string> point_probe_names() const { return {}; }
  virtual void point_probes(const Step& step, const TipKinematics& in, const History* committed,
                            std::span<double> values) const {
    (void)step, (void)in, (void)committed, (void)values;
  }

  // Traits the element passes on: false when P or F_T has kinks other than at
  // E = 0 (tables, regimes); the element is non-smooth anyway (contact onset).
  virtual bool smooth() const { return true; }
  // "penalty", "blade law", "liner", for messages.
  virtual std::string describe() const = 0;

  // Harmonic balance (periodicity.hpp): why the law is not periodic in the rotor
  // angle, naming the key (a liner that wears in time), or empty; a frozen copy
  // (null: none); and what a frozen law holds, for the run's notes (empty: nothing).
  virtual std::string aperiodic_reason() const { return {}; }
  virtual std::shared_ptr<const TipNormalLaw> frozen() const { return nullptr; }
  virtual std::string frozen_note() const { return {}; }
};

}  // namespace rub
