#pragma once
// A small driver for the liner-track tests: N blades of one contact point sweep
// a track at constant speed, their free incursion given as a function of (t, phi);
// each step evaluates every blade against the committed state and commits the
// trial the way the marcher does (swap), optionally with extra Newton-like
// evaluations and rejected steps in between.

#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "rub/elements/liner_track.hpp"

namespace rub::testing {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct LinerRun {
  LinerTrackState state;            // committed at the end
  std::vector<BladeLawState> laws;  // committed per blade
  std::vector<double> map;          // wear including the pending cuts
  double volume = 0.0;              // removed, including the pending cuts
  std::vector<double> peak_load;    // per revolution, the largest load of any blade
  long steps = 0;
  bool retried = false;
};

struct LinerDrive {
  double omega = 200.0;                // rad/s
  double duration = 0.0;               // s
  double dt = 0.0;                     // s (steps of exactly dt unless `irregular`)
  double phase = 0.0;                  // angle of blade 0 at t = 0
  bool irregular = false;              // steps in [0.3, 1] dt from a fixed sequence
  bool newton_and_rejections = false;  // evaluate each step 3 times, reject every 7th once
  std::function<double(double t, double phi)> incursion;  // e_free, m
  std::function<bool(double phi)> record;  // where peak loads count (null: everywhere)
  std::vector<double> initial_wear;        // per cell, m (empty: a fresh liner)
};

inline double blade_angle(const LinerDrive& d, int k, int blades, double t) {
  return d.phase + d.omega * t + kTwoPi * k / blades;
}

inline LinerRun run_liner(const LinerTrack& track, const RadialLaw& law, const LinerDrive& d) {
  const int n = track.params().blades;
  LinerRun out;
  LinerTrackState committed = track.initial_state(), trial = track.initial_state();
  if (!d.initial_wear.empty()) committed.set_wear(d.initial_wear);
  std::vector<BladeLawState> law_c(static_cast<std::size_t>(n)), law_t = law_c;
  const double t_rev = kTwoPi / std::abs(d.omega);
  double t = 0.0;
  unsigned seed = 12345u;
  LinerPointResult r;
  // Place the cursors at t = 0.
  const auto evaluate_all = [&](double time) {
    track.begin_trial(committed, &trial);
    for (int k = 0; k < n; ++k) {
      const double phi = blade_angle(d, k, n, time);
      const Status st = track.evaluate_point(k, d.incursion(time, phi), phi, d.omega, law,
                                             law_c[static_cast<std::size_t>(k)], committed, &r,
                                             &trial, &law_t[static_cast<std::size_t>(k)]);
      if (st != Status::ok) return false;
      if (d.record && !d.record(phi)) continue;
      const std::size_t rev = static_cast<std::size_t>(time / t_rev);
      if (out.peak_load.size() <= rev) out.peak_load.resize(rev + 1, 0.0);
      out.peak_load[rev] = std::max(out.peak_load[rev], r.load);
    }
    return true;
  };
  REQUIRE(evaluate_all(0.0));
  std::swap(committed, trial);
  std::swap(law_c, law_t);
  long step = 0;
  while (t < d.duration * (1.0 - 1e-12)) {
    double h = d.dt;
    if (d.irregular) {
      seed = seed * 1103515245u + 12345u;
      h = d.dt * (0.3 + 0.7 * ((seed >> 8) % 10000) / 9999.0);
    }
    h = std::min(h, d.duration - t);
    if (d.newton_and_rejections) {
      if (step % 7 == 3) REQUIRE(evaluate_all(t + 0.5 * h));  // a rejected longer try
      REQUIRE(evaluate_all(t + h));
      REQUIRE(evaluate_all(t + h));
    }
    if (!evaluate_all(t + h)) {
      out.retried = true;
      return out;
    }
    std::swap(committed, trial);
    std::swap(law_c, law_t);
    t += h;
    ++step;
  }
  out.steps = step;
  out.map.assign(static_cast<std::size_t>(track.cells()), 0.0);
  track.wear_map(committed, out.map);
  out.volume = track.removed_volume(committed);
  out.state = committed;
  out.laws = law_c;
  return out;
}

// Largest |a - b| over the maps, relative to the largest wear of a.
inline double map_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double diff = 0.0, top = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diff = std::max(diff, std::abs(a[i] - b[i]));
    top = std::max(top, std::abs(a[i]));
  }
  return top > 0.0 ? diff / top : diff;
}

}  // namespace rub::testing
