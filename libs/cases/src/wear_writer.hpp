#pragma once
// wear.csv and the liner part of summary.json for the transient job (private to
// libs/cases; results contract v2, DESIGN.md): long format
//   t,element,track,cell,angle,wear
// (s; the element's number in the case file; the track = the contact point's
// name; the cell index from 0; the cell-centre angle, rad, casing frame; the wear
// depth, m, including the cuts still pending under the blades). Snapshots at
// t = k * [output] wear_interval (the wear committed at the first accepted step
// ending at or after that time) when the interval is > 0, and always the state
// at the end of the run. The rows are kept in memory and the file is rewritten
// whole (atomically) at every checkpoint and at the end; a restart keeps the
// snapshots up to its checkpoint and continues, so an interrupted and restarted
// run writes the file an uninterrupted one writes.
//
// Liners are found as the LinerWear capability of the law of a TipContact element.

#include <filesystem>
#include <string>
#include <vector>

#include "rub/cases/case.hpp"
#include "rub/elements/liner_law.hpp"
#include "rub/timedomain/marcher.hpp"

namespace rub::detail {

// The dominant harmonic (lobe count, >= 1) of a wear map over its cells; 0 for
// a map without wear.
int dominant_lobes(const std::vector<double>& wear);

class WearWriter {
 public:
  WearWriter(const Case& c, std::filesystem::path file);
  bool active() const { return !liners_.empty(); }
  // A fresh run: a snapshot at t = 0 when snapshots are asked for.
  void start(const Marcher& marcher);
  // A restart at time t: the snapshots of wear.csv up to t (those a run that
  // went on would have taken) are kept, the rest dropped.
  void resume(double t);
  // After each accepted step ending at t.
  void on_step(double t, const Marcher& marcher);
  // Rewrites wear.csv (checkpoints); `final_state`: also the state at t (the end).
  void write(double t, const Marcher& marcher, bool final_state);
  // ,"liners": [...] for summary.json from the marcher's committed state (empty
  // when there is no liner).
  std::string summary_json(const Marcher& marcher) const;

 private:
  struct Liner {
    int number = 0;              // element number in the case file (1-based)
    std::size_t marcher_index = 0;
    const LinerWear* wear = nullptr;
  };
  void snapshot(double t, const Marcher& marcher, std::string* out) const;
  // f(liner, its committed history, track index, track, wear map) per track.
  template <class F>
  void for_each_track(const Marcher& marcher, F&& f) const;

  std::filesystem::path file_;
  double interval_ = 0.0;
  std::vector<Liner> liners_;
  std::string rows_;     // the snapshots so far, as CSV rows
  long next_ = 0;        // the next snapshot index k (t = k * interval)
};

}  // namespace rub::detail
