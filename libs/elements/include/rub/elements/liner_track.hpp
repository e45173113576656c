#pragma once
// One track of an abradable liner (paper eq 8, Figs 4, 5, 7; PHYSICS.md section 2):
// a ring of N_c equal wear cells fixed to the casing, swept by the same contact
// point (LE, MC or TE) of each of N blades. The track owns its parameters (depth
// d0, cut law, frictions, density, width, smoothing); what evolves lives in a
// LinerTrackState: the committed wear w_j in [0, d0] of every cell, one cursor
// per blade (the cell it is in, where in it, the pending cut, the tip depth and
// the incursion at the last accepted step) and the removed volume.
//
// Per blade point and step, evaluate_point() takes the free incursion e_free past
// the ORIGINAL liner surface (PHYSICS.md section 0; the liner keeps its datum on
// the casing, so a casing profile h is already in e_free) and the casing-frame
// contact angle phi_c, and returns
//   - the force side at the end of the step against the smoothed surface: the
//     radial load P, the friction load F_T = mu_w P_L + mu_c (P - P_L) with P_L the
//     erosion load scaled by the cubic consumed-liner smoothing chi, the cut depth
//     delta (for wipeout), and their partials with respect to e_free and phi_c;
//   - the wear side into the trial state: the tip depth z (from a solve against
//     the RAW cell), taken linear in phi along the step, gives each traversed
//     portion of cell j the cut (1/dphi_c) * integral of clamp(z - w_j, 0, d0 - w_j)
//     dphi, pending until the blade leaves the cell, then committed as
//     w_j <- min(d0, w_j + a). The increment of eq 8 is a cut DEPTH, so wear does not
//     depend on the step size (PHYSICS.md section 2 shows the literal
//     "rate x Delta t" reading failing). A point in contact that crosses more than
//     one cell boundary in a step returns Status::retry ("a cell skipped").
//     In a step that crosses a cell edge, each portion's depths are solved
//     against its own cell at the ends of the portion: the incursion ez is
//     interpolated (kinematics, smooth), not z, whose jump between two cells of
//     different wear would make the cut of a crossing step O(h).
// Cells: u = mod(phi_c, 2 pi)/dphi_c, j = floor(u), xi = u - j (one u for both);
// the next cell is n = j + sign(Omega). Smoothing, on the force only:
//   linear, last cell:  w_eff = w_j + lambda (w_n - w_j), lambda = clamp((s - 1 + eta)/eta, 0, 1)
//   cubic, consumed:    chi = chi_j + (chi_n - chi_j) S(zeta), zeta = clamp((s - 1 + eps)/eps, 0,
//   1),
//                       S = 3 zeta^2 - 2 zeta^3, chi_j = 1 if d0 - w_j > consumed_depth else 0
// with s = xi for Omega >= 0 and 1 - xi for Omega < 0 (the progress through the cell).
//
// Modes: `wipeout_only` (the paper's full-chord example: no penetration or
// friction forces; P = 0 and the tip cuts delta = clamp(e_free - w_eff, 0, d_eff)
// freely) and `frozen` (harmonic balance, PHYSICS.md 11(g): the wear is a given
// profile, nothing is removed, the cut law is infinitely hard).
// Tip wear (optional, PHYSICS.md 11(c); the paper gives no law): while the tip
// rides the casing, w_tip grows to tip_wear_ratio times the deepest interference
// with the casing reached (a peak, like the plastic set: independent of the step).
//
// The trial holds only what changed: begin_trial() brings a trial in line with
// the committed state in O(changed cells) when the trial is the previous
// committed state (the marcher swaps trial and committed on acceptance) or an
// earlier trial from the same committed state (Newton iterations, rejected
// steps); only an unrelated state costs one copy of the cell array. Nothing in
// evaluate_point() or begin_trial() allocates.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "rub/elements/blade_law.hpp"
#include "rub/elements/element.hpp"
#include "rub/elements/load_balance.hpp"

namespace rub {

struct LinerTrackParams {
  std::string name = "track";     // the contact point's name (wear.csv's track)
  int cells = 0;                  // N_c >= 2 N
  int blades = 1;                 // N cursors
  double depth = 0.0;             // d0, m, >= 0
  double radius = 0.0;            // R_L0, m, > 0: liner surface radius (volumes)
  double width = 0.0;             // b_p, m, > 0: axial track width
  double density = 0.0;           // rho_L, kg/m^3, >= 0
  double friction_wear = 0.0;     // mu_w, >= 0
  double friction_casing = 0.0;   // mu_c, >= 0
  double smoothing_linear = 1.0;  // eta_L in (0, 1]
  double smoothing_cubic = 0.05;  // eps in (0, 1]
  double consumed_depth = -1.0;   // d_tol, m; < 0: 1e-9 d0
  double tip_wear_ratio = 0.0;    // >= 0; 0: no tip wear
  bool wipeout_only = false;
  bool frozen = false;
  CutLaw cut{};         // default: infinitely hard
  std::string where{};  // "[element 3] liner" for messages
};

// Where a blade point is on its track and what it has cut there, committed.
struct LinerCursor {
  int cell = -1;         // cell index j; -1: not placed yet (first step)
  double xi = 0.0;       // position in the cell, [0, 1)
  double depth = 0.0;    // tip depth z past the original liner surface, m
  double pending = 0.0;  // cut a accumulated in the cell, m (committed on leaving)
  double incursion = 0.0;  // ez = e_free - tip wear at the last accepted step, m
  LinerRegime regime = LinerRegime::open;
};

class LinerTrackState {
 public:
  LinerTrackState() = default;
  std::span<const double> wear() const { return wear_; }
  std::span<const LinerCursor> cursors() const { return cursors_; }
  double removed_volume() const { return volume_; }  // committed cells only, m^3
  // Checkpoint: cells, cursors, volume (load() restores exactly what save() wrote;
  // RUB_DEMAND on a size that does not fit).
  void save(std::vector<double>* out) const;
  void load(std::span<const double> in, std::size_t* used);
  std::size_t saved_size() const;
  // The cells set to a given profile (frozen liners, restarts from a wear map):
  // sizes must match; no cursor is placed.
  void set_wear(std::span<const double> wear);

 private:
  friend class LinerTrack;
  std::vector<double> wear_;
  std::vector<LinerCursor> cursors_;
  double volume_ = 0.0;
  // Version bookkeeping for O(changes) trials (see begin_trial()).
  std::uint64_t id_ = 0, parent_ = 0;
  std::vector<int> changed_;  // cells changed relative to the parent state
};

// One blade point's result (evaluate_point()).
struct LinerPointResult {
  LinerRegime regime = LinerRegime::open;  // of the force solve
  double load = 0.0;                       // P, N
  double friction_load = 0.0;              // F_T, N
  double cut = 0.0;                        // delta, m (wipeout)
  double erosion_load = 0.0;               // chi P_L, N
  double compression = 0.0;                // e, m
  double surface = 0.0;                    // w_eff, m
  // Partials with respect to e_free and phi_c.
  double load_e = 0.0, load_phi = 0.0;
  double friction_e = 0.0, friction_phi = 0.0;
  double cut_e = 0.0, cut_phi = 0.0;
  double tip_depth = 0.0;  // z of the raw solve, m
  double removed = 0.0;    // volume committed by this point in this step, m^3
};

class LinerTrack {
 public:
  // Throws InputError naming `where` and the key on bad parameters.
  explicit LinerTrack(LinerTrackParams p);

  const LinerTrackParams& params() const { return p_; }
  int cells() const { return p_.cells; }
  double cell_width() const { return dphi_; }                   // rad
  double cell_angle(int j) const { return (j + 0.5) * dphi_; }  // cell centre, rad
  double cell_volume(double wear) const { return wear * p_.width * p_.radius * dphi_; }

  // A virgin track (or, frozen, one that never changes).
  LinerTrackState initial_state() const;

  // Makes *trial equal to `committed` before the points of a step write into it.
  // O(changed cells) in the marcher's pattern; no allocation.
  void begin_trial(const LinerTrackState& committed, LinerTrackState* trial) const;

  // Blade `blade`'s point at the end of the step: free incursion e_free (m) past
  // the original liner surface, casing-frame angle phi (rad, any value), speed
  // omega (its sign sets the direction of travel), the blade's radial law with
  // its committed state. Writes *out; when trial is non-null (after
  // begin_trial()), moves the cursor, commits a cell left behind and writes the
  // law's trial state into *law_trial (non-null with trial).
  // Return value: ok; retry when the balance fails or a point in contact
  // crossed more than one cell boundary. Does not allocate.
  Status evaluate_point(int blade, double e_free, double phi, double omega, const RadialLaw& law,
                        const BladeLawState& law_committed, const LinerTrackState& committed,
                        LinerPointResult* out, LinerTrackState* trial,
                        BladeLawState* law_trial) const;

  // Longest next step (s) the track wants: one cell transit dphi_c/|omega| when
  // any cursor is in contact, else +infinity (PHYSICS.md 11(f)).
  double step_hint(const LinerTrackState& committed, double omega) const;
  // The same for one blade's cursor.
  double step_hint(const LinerTrackState& committed, int blade, double omega) const;

  // Wear of every cell including the cuts still pending under the blades (what a
  // wear map shows mid-pass); out has cells() entries.
  void wear_map(const LinerTrackState& state, std::span<double> out) const;
  // Removed volume including the pending cuts, m^3 (the mass is density times it).
  double removed_volume(const LinerTrackState& state) const;

 private:
  struct Surface {
    int cell, next;
    double xi, progress_rate;  // d progress / d phi
    double w, w_phi;           // w_eff and d w_eff / d phi
    double chi, chi_phi;
  };
  Surface surface_at(double phi, double omega, std::span<const double> wear) const;
  // Cut of the portion [u_a, u_b] (cell units) of cell m for z linear in u.
  double portion_cut(double z_a, double z_b, double length, double w) const;
  // Tip depth z = ez - compression against a raw cell of wear w.
  Status raw_depth(double ez, double w, const RadialLaw& law, const BladeLawState& state,
                   double omega, double* z) const;
  LinerTrackParams p_;
  double dphi_ = 0.0, d_tol_ = 0.0;
};

}  // namespace rub
