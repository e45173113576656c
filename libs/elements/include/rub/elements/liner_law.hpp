#pragma once
// LinerLaw: the tip normal law (tip_normal_law.hpp) of a stage with a blade
// radial law (blade_law.hpp: the linear contact spring or the Fig 3 law with
// plasticity) and, optionally, an abradable liner of one track per contact point
// (liner_track.hpp: eq 8's load balance, the wear cells, the smoothing) and the
// wipeout force (wipeout.hpp), PHYSICS.md sections 1-3. It plugs the liner units
// into the tip-contact element (tip_contact.hpp), which owns the kinematics.
//
// Per point (blade k, point p) at step.to, given the free incursion E past the
// original liner surface and the contact angle phi_c:
//   without a liner: P = B(E - w_tip) (the blade law against the bare casing),
//     F_T = mu P, no cut, no wipeout;
//   with a liner: track p's evaluate_point() gives P, F_T = mu_w P_L + mu_c P_C,
//     the cut delta and their partials; the wipeout force of track p at the
//     signed tip speed Omega R_p from delta (on the blade only: the element keeps
//     it off the casing).
// History (LinerLawHistory): the blade law's state of every point (plastic set,
// peak, tip wear) and one LinerTrackState per track; begin_trial() costs
// O(points + changed cells). A frozen liner (harmonic balance, PHYSICS.md
// 11(g)) starts from a given wear profile and never changes it.
//
// LinerWear is the capability writers use for wear maps (wear.csv, summary.json):
// they find it on the law of a TipContact element.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "rub/elements/blade_law.hpp"
#include "rub/elements/liner_track.hpp"
#include "rub/elements/tip_normal_law.hpp"
#include "rub/elements/wipeout.hpp"

namespace rub {

// What writers need of a law with a liner. `committed` is the element's history.
class LinerWear {
 public:
  virtual ~LinerWear() = default;
  virtual int wear_tracks() const = 0;
  virtual const LinerTrack& wear_track(int track) const = 0;
  // Wear of every cell of `track` including the cuts pending under the blades (m).
  virtual void wear_map(const History& committed, int track, std::span<double> out) const = 0;
  // Removed volume of `track` including the pending cuts (m^3).
  virtual double removed_volume(const History& committed, int track) const = 0;
};

struct LinerLawParams {
  std::shared_ptr<const RadialLaw> blade{};  // required: every point's radial law
  int blades = 1;                            // N (the tracks' cursors)
  int points = 1;                            // P (one track per point with a liner)
  double friction = 0.0;                     // mu without a liner
  std::vector<LinerTrackParams> tracks{};    // empty: no liner; else P tracks (blades = N)
  std::vector<WipeoutParams> wipeout{};      // empty: none; else one per track
  // Per track, the wear to start from (frozen liners; a restart from a wear map);
  // empty: virgin. Each has the track's cell count.
  std::vector<std::vector<double>> initial_wear{};
  // Where initial_wear came from, for notes ("the wear of run/wear.csv at t = 0.5 s").
  std::string initial_wear_source{};
  // Per point [k * P + p], the blade law's committed state to start from
  // (blade_history_file.hpp); empty: virgin. initial_blade_source says whence.
  std::vector<BladeLawState> initial_blade{};
  std::string initial_blade_source{};
  std::string where{};
};

class LinerLawHistory final : public History {
 public:
  std::unique_ptr<History> clone() const override;
  void assign(const History& other) override;
  void save(std::vector<double>* out) const override;
  void load(std::span<const double> in) override;

  std::vector<BladeLawState> points;    // [k * P + p]
  std::vector<LinerTrackState> tracks;  // [p]
};

class LinerLaw final : public TipNormalLaw, public LinerWear {
 public:
  // Throws InputError naming `where` and the key on bad parameters.
  explicit LinerLaw(LinerLawParams p);

  std::unique_ptr<History> initial_history(int blades, int points) const override;
  void begin_trial(const History& committed, History* trial) const override;
  Status evaluate(const Step& step, const TipKinematics& in, const History* committed,
                  History* trial, TipLoad* out) const override;
  double step_hint(const Step& step, const TipKinematics& in,
                   const History* committed) const override;
  // Per point: plastic_set (m), cut (m), track_volume (m^3, the point's track).
  std::vector<std::string> point_probe_names() const override;
  void point_probes(const Step& step, const TipKinematics& in, const History* committed,
                    std::span<double> values) const override;
  bool smooth() const override { return false; }
  // Without a liner, E <= 0 is open whatever the blade state (e = E - w_tip <= 0 <=
  // plastic set, both >= 0) and the trial keeps the committed state; a liner's
  // cursors follow every point, so then every point is evaluated (-infinity).
  double open_below() const override;
  std::string describe() const override;
  // A liner that is not frozen wears in time; frozen() is this law with every
  // track frozen at its initial wear (PHYSICS.md 11(g)).
  std::string aperiodic_reason() const override;
  std::shared_ptr<const TipNormalLaw> frozen() const override;
  std::string frozen_note() const override;

  int wear_tracks() const override { return static_cast<int>(tracks_.size()); }
  const LinerTrack& wear_track(int track) const override { return tracks_[size_t(track)]; }
  void wear_map(const History& committed, int track, std::span<double> out) const override;
  double removed_volume(const History& committed, int track) const override;

  bool has_liner() const { return !tracks_.empty(); }
  const RadialLaw& blade() const { return *blade_; }
  // The blade law's state of point k * P + p in a history of this law.
  const BladeLawState& blade_state(const History& committed, int point) const {
    return static_cast<const LinerLawHistory&>(committed).points[static_cast<std::size_t>(point)];
  }
  // Where the blade law's initial history came from ("" when virgin).
  const std::string& initial_blade_source() const { return p_.initial_blade_source; }

 private:
  LinerLawParams p_;
  std::shared_ptr<const RadialLaw> blade_;
  std::vector<LinerTrack> tracks_;
  std::vector<Wipeout> wipeout_;
};

}  // namespace rub
