// Liner wear accounting (PHYSICS.md sections 2, 6, 8): exact cell averages for
// a rigid blade through a resistance-free liner, volume conservation, step
// invariance (and the literal "rate x Delta t" reading failing it), cell
// convergence, the advancing segment's steady state, symmetry under shifts and
// mirroring, wear never above the depth, committed wear unchanged under a blade,
// the skip rule, the O(changes) trial bookkeeping and checkpoints.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "liner_test_support.hpp"
#include "rub/elements/casing_profile.hpp"
#include "rub/elements/liner_track.hpp"

using namespace rub;
using namespace rub::testing;

namespace {

LinerTrackParams base_params(int cells, int blades) {
  LinerTrackParams p;
  p.name = "MC";
  p.cells = cells;
  p.blades = blades;
  p.depth = 2e-3;
  p.radius = 0.3;
  p.width = 0.01;
  p.density = 1500.0;
  p.friction_wear = 0.15;
  p.friction_casing = 0.3;
  p.cut = CutLaw::linear(50.0, 1e7);
  return p;
}

// e_free of an advancing segment (PHYSICS.md section 6): clearance c0, centred at
// `angle`, 0.8 rad wide with 0.15 rad tapers, advancing at v_adv from t = 0.
struct Segment {
  double c0 = 5e-6, v_adv = 1e-3;
  CasingProfile profile;
  explicit Segment(double angle = 1.0, double v = 1e-3) : v_adv(v) {
    CasingProfileParams s;
    s.kind = ProfileKind::segment;
    s.angle = angle;
    s.width = 0.8;
    s.taper = 0.15;
    s.has_rate = true;
    s.rate = v;
    profile = CasingProfile({s});
  }
  double operator()(double t, double phi) const { return -c0 + profile.reduction(phi, t); }
};

double sum(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s;
}

}  // namespace

TEST_CASE(
    "one pass of a rigid blade through a resistance-free liner: each cell gets the cell average of "
    "e+") {
  // Wipeout-only: P = 0, the tip cuts freely, z = e_free. e(phi) = a + s phi over one
  // revolution from phi = 0, with irregular steps (below one cell transit).
  LinerTrackParams p = base_params(360, 1);
  p.wipeout_only = true;
  const LinerTrack track(p);
  const LinearPenaltyLaw law(1e8);
  const double a = -3e-4, s = 1e-4;  // crosses zero at 3 rad, reaches 3.3e-4 at 2 pi
  LinerDrive d;
  d.omega = 100.0;
  d.duration = kTwoPi / d.omega;
  d.dt = 0.9 * track.cell_width() / d.omega;
  d.irregular = true;
  d.incursion = [&](double t, double) { return a + s * d.omega * t; };
  const LinerRun run = run_liner(track, law, d);
  REQUIRE_FALSE(run.retried);
  const double dphi = track.cell_width(), phi0 = -a / s;
  const auto F = [&](double phi) {
    return phi > phi0 ? 0.5 * s * (phi - phi0) * (phi - phi0) : 0.0;
  };
  double worst = 0.0;
  for (int m = 0; m < track.cells(); ++m) {
    const double expected = (F((m + 1) * dphi) - F(m * dphi)) / dphi;
    worst = std::max(worst, std::abs(run.state.wear()[static_cast<std::size_t>(m)] - expected));
  }
  CHECK(worst < 1e-15);  // m: exact to rounding (wear up to 3.3e-4 m)
  // Conservation: b R dphi sum w = removed volume.
  const double v = p.width * p.radius * dphi * sum(run.map);
  CHECK(run.volume == doctest::Approx(v).epsilon(1e-13));
  CHECK(track.removed_volume(run.state) ==
        doctest::Approx(run.state.removed_volume()).epsilon(1e-15));
}

TEST_CASE(
    "step invariance: halving the step leaves wear map, volume and per-pass peak load; the literal "
    "reading fails") {
  const LinearPenaltyLaw law(1e8);
  const Segment seg;
  LinerDrive d;
  d.omega = 200.0;
  d.duration = 8 * kTwoPi / d.omega;
  d.incursion = seg;
  const LinerTrack track(base_params(720, 1));
  d.dt = 0.8 * track.cell_width() / d.omega;
  const LinerRun coarse = run_liner(track, law, d);
  d.dt *= 0.5;
  const LinerRun fine = run_liner(track, law, d);
  REQUIRE_FALSE(coarse.retried);
  REQUIRE_FALSE(fine.retried);
  const double map_change = map_difference(fine.map, coarse.map);
  const double volume_change = std::abs(fine.volume / coarse.volume - 1.0);
  const double peak_change =
      std::abs(fine.peak_load[7] / coarse.peak_load[7] - 1.0);  // last whole pass
  MESSAGE("depth reading: map ", map_change, ", volume ", volume_change, ", peak load ",
          peak_change);
  CHECK(map_change < 0.01);
  CHECK(volume_change < 1e-3);
  CHECK(peak_change < 0.01);
  CHECK(coarse.volume > 0.0);

  // The literal reading of eq 8, "Delta e_wear(P) . Delta t": the same table read as a rate
  // (m/s) times the solver's step, i.e. a cut law whose depths scale with Delta t.
  const auto literal = [&](double dt) {
    LinerTrackParams p = base_params(720, 1);
    p.cut = CutLaw::linear(50.0, 1e7 / dt);  // delta = (P - P0)/k_L * (dt / 1 s)
    const LinerTrack lit(p);
    LinerDrive dl = d;
    dl.dt = dt;
    return run_liner(lit, law, dl);
  };
  const double dt = 0.8 * track.cell_width() / d.omega;
  const LinerRun lc = literal(dt), lf = literal(0.5 * dt);
  const double literal_change = std::abs(lf.volume / lc.volume - 1.0);
  MESSAGE("literal reading: volume ", lc.volume, " -> ", lf.volume, " (change ", literal_change,
          ")");
  CHECK(literal_change > 0.3);  // fails the 1e-3 the depth reading meets
  CHECK(lf.volume < lc.volume);
}

TEST_CASE("the advancing segment reaches the steady state: per-pass cut v T, peak load D^-1(v T)") {
  const LinearPenaltyLaw law(1e8);
  const Segment seg;
  const LinerTrack track(base_params(1440, 1));
  LinerDrive d;
  d.omega = 200.0;
  d.duration = 10 * kTwoPi / d.omega;
  d.dt = 0.8 * track.cell_width() / d.omega;
  d.incursion = seg;
  // Peak loads on the flat part: on the tapers the cells see the slope of the
  // casing across their width (a discretisation effect that falls with N_c).
  d.record = [](double phi) { return std::abs(std::remainder(phi - 1.0, kTwoPi)) < 0.2; };
  const LinerRun run = run_liner(track, law, d);
  REQUIRE_FALSE(run.retried);
  const double t_pass = kTwoPi / d.omega;
  const double cut = seg.v_adv * t_pass;  // 31.4 um per pass
  const double peak = 50.0 + 1e7 * cut;   // D^-1(v T) = 364 N
  MESSAGE("peak load ", run.peak_load[8], " (predicted ", peak, ")");
  // 1e-3: the linear smoothing's surface, w_j at xi = 0 to w_n at xi = 1, sits half a
  // cell ahead of the tip, which takes v dphi_c/(2 Omega) off the cut (0.1 N here).
  CHECK(run.peak_load[8] == doctest::Approx(peak).epsilon(1e-3));
  CHECK(run.peak_load[9] == doctest::Approx(peak).epsilon(1e-3));
  // The wear under the flat part follows the casing: at the last pass over the
  // centre cell (t = (1 + 9 * 2 pi)/omega) the tip stood e_blade above the advanced casing.
  const int centre = static_cast<int>(1.0 / track.cell_width());
  const double w = run.map[static_cast<std::size_t>(centre)];
  const double t_last = (track.cell_angle(centre) + 9 * kTwoPi) / d.omega;
  const double expected = seg.v_adv * t_last - seg.c0 - peak / 1e8;
  MESSAGE("wear at the segment centre ", w, " (expected ", expected, ")");
  CHECK(w == doctest::Approx(expected).epsilon(1e-3));
}

TEST_CASE("cell convergence: the removed volume settles as the cell count doubles") {
  const LinearPenaltyLaw law(1e8);
  const Segment seg;
  std::vector<double> volumes;
  for (int cells : {360, 720, 1440}) {
    const LinerTrack track(base_params(cells, 1));
    LinerDrive d;
    d.omega = 200.0;
    d.duration = 6 * kTwoPi / d.omega;
    d.dt = 0.8 * track.cell_width() / d.omega;
    d.incursion = seg;
    const LinerRun run = run_liner(track, law, d);
    REQUIRE_FALSE(run.retried);
    volumes.push_back(run.volume);
  }
  const double c1 = std::abs(volumes[1] / volumes[0] - 1.0),
               c2 = std::abs(volumes[2] / volumes[1] - 1.0);
  MESSAGE("volume changes 360->720: ", c1, ", 720->1440: ", c2);
  CHECK(c1 < 0.02);
  CHECK(c2 < 0.02);
}

TEST_CASE(
    "symmetry: shifting blades and profile by m cells shifts the map by m; reversing Omega mirrors "
    "it") {
  const LinearPenaltyLaw law(1e8);
  const int cells = 720, m = 37;
  const LinerTrack track(base_params(cells, 3));
  const double dphi = track.cell_width();
  LinerDrive d;
  d.omega = 200.0;
  d.duration = 3 * kTwoPi / d.omega;
  d.dt = 0.5 * dphi / d.omega;
  d.phase = 0.25 * dphi;
  d.incursion = Segment(1.0);
  const LinerRun base = run_liner(track, law, d);
  LinerDrive shifted = d;
  shifted.phase += m * dphi;
  shifted.incursion = Segment(1.0 + m * dphi);
  const LinerRun moved = run_liner(track, law, shifted);
  std::vector<double> rotated(base.map.size());
  for (int j = 0; j < cells; ++j)
    rotated[static_cast<std::size_t>((j + m) % cells)] = base.map[static_cast<std::size_t>(j)];
  CHECK(map_difference(rotated, moved.map) < 1e-9);
  // Mirror: phi -> -phi. Blades start at -phase and turn the other way over the mirrored segment.
  LinerDrive mirrored = d;
  mirrored.omega = -d.omega;
  mirrored.phase = kTwoPi - d.phase;
  mirrored.incursion = Segment(kTwoPi - 1.0);
  // Blade k of the mirror sits at -(angle of blade k): 2 pi k / N runs the other way.
  const LinerRun mir = run_liner(track, law, mirrored);
  std::vector<double> flipped(base.map.size());
  for (int j = 0; j < cells; ++j)
    flipped[static_cast<std::size_t>(cells - 1 - j)] = base.map[static_cast<std::size_t>(j)];
  CHECK(map_difference(flipped, mir.map) < 1e-6);
  CHECK(sum(base.map) > 0.0);
}

TEST_CASE("wear never exceeds the depth; a consumed cell leaves the tip on the casing") {
  const LinearPenaltyLaw law(1e8);
  LinerTrackParams p = base_params(360, 2);
  p.depth = 50e-6;
  const LinerTrack track(p);
  LinerDrive d;
  d.omega = 200.0;
  d.duration = 4 * kTwoPi / d.omega;
  d.dt = 0.8 * track.cell_width() / d.omega;
  d.incursion = Segment(1.0, 5e-3);  // 20 mm/s: far past the depth
  const LinerRun run = run_liner(track, law, d);
  REQUIRE_FALSE(run.retried);
  int consumed = 0;
  for (double w : run.map) {
    CHECK(w <= p.depth);
    consumed += w == p.depth;
  }
  CHECK(consumed > 10);
}

TEST_CASE("a cell's committed wear is unchanged while a blade is in it") {
  const LinearPenaltyLaw law(1e8);
  const LinerTrack track(base_params(360, 1));
  const Segment seg;
  LinerTrackState c = track.initial_state(), t = track.initial_state();
  BladeLawState lc, lt;
  LinerPointResult r;
  const double omega = 200.0, dt = 0.25 * track.cell_width() / omega;
  int entered = -1;
  double w_entered = 0.0;
  long checked = 0;
  for (int n = 0; n < 4 * 360 * 4; ++n) {
    const double time = n * dt, phi = omega * time;
    track.begin_trial(c, &t);
    REQUIRE(track.evaluate_point(0, seg(time, phi), phi, omega, law, lc, c, &r, &t, &lt) ==
            Status::ok);
    const int cell = t.cursors()[0].cell;
    if (cell != entered) {
      entered = cell;
      w_entered = t.wear()[static_cast<std::size_t>(cell)];
    } else {
      CHECK(t.wear()[static_cast<std::size_t>(cell)] == w_entered);
      ++checked;
    }
    std::swap(c, t);
    std::swap(lc, lt);
  }
  CHECK(checked > 3000);
  CHECK(c.removed_volume() > 0.0);
}

TEST_CASE("a point in contact that skips a cell asks for a retry; out of reach it may fly over") {
  const LinearPenaltyLaw law(1e8);
  const LinerTrack track(base_params(360, 1));
  const double dphi = track.cell_width();
  LinerTrackState c = track.initial_state(), t = track.initial_state();
  BladeLawState lc, lt;
  LinerPointResult r;
  track.begin_trial(c, &t);
  REQUIRE(track.evaluate_point(0, 20e-6, 0.5 * dphi, 200.0, law, lc, c, &r, &t, &lt) == Status::ok);
  std::swap(c, t);
  track.begin_trial(c, &t);
  CHECK(track.evaluate_point(0, 20e-6, 1.7 * dphi, 200.0, law, lc, c, &r, &t, &lt) == Status::ok);
  CHECK(track.evaluate_point(0, 20e-6, 2.7 * dphi, 200.0, law, lc, c, &r, &t, &lt) ==
        Status::retry);
  CHECK(track.evaluate_point(0, -20e-6, 5.5 * dphi, 200.0, law, lc, c, &r, &t, &lt) ==
        Status::retry);
  // Open at both ends and nowhere deeper than the surface: fine.
  LinerTrackState o = track.initial_state(), ot = track.initial_state();
  track.begin_trial(o, &ot);
  REQUIRE(track.evaluate_point(0, -20e-6, 0.5 * dphi, 200.0, law, lc, o, &r, &ot, &lt) ==
          Status::ok);
  std::swap(o, ot);
  track.begin_trial(o, &ot);
  CHECK(track.evaluate_point(0, -20e-6, 9.5 * dphi, 200.0, law, lc, o, &r, &ot, &lt) == Status::ok);
  // Step hint: one cell transit while cutting, none while open.
  CHECK(track.step_hint(c, 200.0) == doctest::Approx(dphi / 200.0));
  CHECK(std::isinf(track.step_hint(o, 200.0)));
}

TEST_CASE(
    "trials in the marcher's pattern (swap, Newton re-evaluations, rejections) equal fresh copies "
    "bit for bit") {
  const LinearPenaltyLaw law(1e8);
  const LinerTrack track(base_params(720, 3));
  LinerDrive d;
  d.omega = 200.0;
  d.duration = 3 * kTwoPi / d.omega;
  d.dt = 0.7 * track.cell_width() / d.omega;
  d.incursion = Segment(1.0, 3e-3);
  const LinerRun plain = run_liner(track, law, d);
  d.newton_and_rejections = true;
  const LinerRun busy = run_liner(track, law, d);
  REQUIRE(plain.map.size() == busy.map.size());
  bool same = plain.state.removed_volume() == busy.state.removed_volume();
  for (std::size_t j = 0; j < plain.map.size(); ++j) same = same && plain.map[j] == busy.map[j];
  CHECK(same);
  CHECK(sum(plain.map) > 0.0);
  // An unrelated trial (a fresh initial state) is brought in line by a full copy.
  LinerTrackState other = track.initial_state();
  track.begin_trial(plain.state, &other);
  bool copied = true;
  for (std::size_t j = 0; j < plain.map.size(); ++j)
    copied = copied && other.wear()[j] == plain.state.wear()[j];
  CHECK(copied);
}

TEST_CASE("checkpoint: save/load restores the track exactly and the continuation is identical") {
  const LinearPenaltyLaw law(1e8);
  const LinerTrack track(base_params(360, 2));
  LinerDrive d;
  d.omega = 200.0;
  d.duration = 2 * kTwoPi / d.omega;
  d.dt = 0.7 * track.cell_width() / d.omega;
  d.incursion = Segment(1.0, 3e-3);
  const LinerRun run = run_liner(track, law, d);
  std::vector<double> buffer;
  run.state.save(&buffer);
  CHECK(buffer.size() == run.state.saved_size());
  LinerTrackState restored = track.initial_state();
  std::size_t used = 0;
  restored.load(buffer, &used);
  CHECK(used == buffer.size());
  std::vector<double> again;
  restored.save(&again);
  CHECK(again == buffer);
  // One more step from each gives the same trial.
  LinerTrackState t1 = track.initial_state(), t2 = track.initial_state();
  BladeLawState l1, l2;
  LinerPointResult r1, r2;
  const double time = d.duration + d.dt, phi = d.omega * time;
  track.begin_trial(run.state, &t1);
  track.begin_trial(restored, &t2);
  REQUIRE(track.evaluate_point(0, d.incursion(time, phi), phi, d.omega, law, run.laws[0], run.state,
                               &r1, &t1, &l1) == Status::ok);
  REQUIRE(track.evaluate_point(0, d.incursion(time, phi), phi, d.omega, law, run.laws[0], restored,
                               &r2, &t2, &l2) == Status::ok);
  CHECK(r1.load == r2.load);
  std::vector<double> s1, s2;
  t1.save(&s1);
  t2.save(&s2);
  CHECK(s1 == s2);
}

TEST_CASE("bad parameters: fewer than 2 cells per blade, a negative depth") {
  LinerTrackParams p = base_params(10, 6);
  p.where = "[element 4] liner";
  try {
    LinerTrack{p};
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("[element 4] liner cells = 10: must be >= 2 per blade") !=
          std::string::npos);
  }
  p = base_params(360, 6);
  p.depth = -1e-3;
  CHECK_THROWS_AS(LinerTrack{p}, InputError);
}

TEST_CASE(
    "a liner that cannot be cut is not cut where the tip crosses into a more worn cell (the depths "
    "of a crossing step against each portion's own cell)") {
  // A blade far softer than the liner's threshold (1e6 N, never reached): the tip rides the
  // surface, z = w in every cell, and nothing may be cut. Cells 2-3 start 10 um worn; the
  // constant incursion 20 um presses the tip into every cell. The steps (0.45 of a transit)
  // never end on a cell edge. Interpolating z across a crossing, from the depth against the
  // cell left to that against the cell entered, cut the cell before a step up and the one
  // after a step down by up to dw l / 2 (2.2e-6 m here; 2.5e-7 m measured).
  LinerTrackParams p = base_params(8, 1);
  p.cut = CutLaw::linear(1e6, 1e7);
  const LinerTrack track(p);
  const LinearPenaltyLaw law(1e8);
  LinerDrive d;
  d.omega = 100.0;
  d.duration = kTwoPi / d.omega;
  d.dt = 0.45 * track.cell_width() / d.omega;
  d.phase = 0.1 * track.cell_width();
  d.incursion = [](double, double) { return 2e-5; };
  d.initial_wear = {0.0, 0.0, 1e-5, 1e-5, 0.0, 0.0, 0.0, 0.0};
  const LinerRun run = run_liner(track, law, d);
  REQUIRE_FALSE(run.retried);
  double worst = 0.0;
  for (int m = 0; m < track.cells(); ++m)
    worst = std::max(worst, std::abs(run.map[static_cast<std::size_t>(m)] -
                                     d.initial_wear[static_cast<std::size_t>(m)]));
  MESSAGE("largest change of the wear: ", worst, " m");
  CHECK(worst < 1e-18);  // m: none (the former blend cut 2.5e-7 m here)
  CHECK(run.volume == 0.0);
}
