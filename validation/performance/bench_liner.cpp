// Cost of one liner-track step (issue 10's performance item): 12 blades of one
// contact point cutting a track of 360, 3,600 and 36,000 cells over an advancing
// casing segment; per step begin_trial() (O(changed cells)) and evaluate_point()
// for every blade, three evaluations per step (Newton-like), the swap on
// acceptance. Printed as CPU ns per step and as a ratio to the 360-cell track,
// side by side in one process; never asserted. The step is 0.8 of a cell
// transit (a point crosses at most one boundary per step), so finer tracks take
// more steps per revolution but each step should cost the same. Allocations
// are counted by a replaced global operator new over the timed steps (the
// contract: none per step).

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <new>
#include <numbers>
#include <utility>
#include <vector>

#include "rub/elements/casing_profile.hpp"
#include "rub/elements/liner_track.hpp"

using namespace rub;

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct Result {
  double ns_per_step = 0.0;
  long steps = 0;
  long allocations = 0;  // over the timed steps
  double volume = 0.0;
};

Result run(int cells, double revolutions) {
  LinerTrackParams p;
  p.name = "MC";
  p.cells = cells;
  p.blades = 12;
  p.depth = 2e-3;
  p.radius = 0.3;
  p.width = 0.01;
  p.density = 1500.0;
  p.friction_wear = 0.15;
  p.friction_casing = 0.3;
  p.cut = CutLaw::linear(50.0, 1e7);
  const LinerTrack track(p);
  const LinearPenaltyLaw law(1e8);
  CasingProfileParams s;
  s.kind = ProfileKind::segment;
  s.angle = 1.0;
  s.width = 0.8;
  s.taper = 0.15;
  s.has_rate = true;
  s.rate = 1e-3;
  const CasingProfile profile({s});
  const double omega = 200.0, c0 = 0.0;  // in contact from t = 0
  const double dt = 0.8 * track.cell_width() / omega;
  const long steps = static_cast<long>(revolutions * kTwoPi / omega / dt);
  LinerTrackState committed = track.initial_state(), trial = track.initial_state();
  std::vector<BladeLawState> lc(12), lt(12);
  LinerPointResult r;
  const auto evaluate = [&](double t) {
    track.begin_trial(committed, &trial);
    for (int k = 0; k < 12; ++k) {
      const double phi = omega * t + kTwoPi * k / 12;
      const double e = -c0 + profile.reduction(phi, t);
      track.evaluate_point(k, e, phi, omega, law, lc[size_t(k)], committed, &r, &trial,
                           &lt[size_t(k)]);
    }
  };
  evaluate(0.0);
  std::swap(committed, trial);
  std::swap(lc, lt);
  const long allocations = g_allocations.load();
  const std::clock_t start = std::clock();
  for (long n = 1; n <= steps; ++n) {
    const double t = n * dt;
    evaluate(t);
    evaluate(t);
    evaluate(t);
    std::swap(committed, trial);
    std::swap(lc, lt);
  }
  const double cpu = double(std::clock() - start) / CLOCKS_PER_SEC;
  return {1e9 * cpu / double(steps), steps, g_allocations.load() - allocations,
          track.removed_volume(committed)};
}

}  // namespace

int main() {
  std::printf("liner track step (12 blades, 3 evaluations per step): CPU ns per step\n");
  double load[3] = {0.0, 0.0, 0.0};
  if (getloadavg(load, 3) > 0) std::printf("load average %.2f %.2f %.2f\n", load[0], load[1], load[2]);
  std::printf("%8s %10s %12s %10s %12s %14s\n", "cells", "steps", "ns/step", "ratio", "allocations",
              "volume m^3");
  // Equal step counts (18,000 steps each): 40, 4 and 0.4 revolutions.
  const int cells[] = {360, 3600, 36000};
  const double revs[] = {40.0, 4.0, 0.4};
  double reference = 0.0;
  for (int i = 0; i < 3; ++i) {
    const Result r = run(cells[i], revs[i]);
    if (i == 0) reference = r.ns_per_step;
    std::printf("%8d %10ld %12.1f %10.2f %12ld %14.4e\n", cells[i], r.steps, r.ns_per_step,
                r.ns_per_step / reference, r.allocations, r.volume);
  }
  return 0;
}
