// Liner track, force side (PHYSICS.md sections 2 and 8): partials of load,
// friction load and cut against central differences in e_free and phi_c in
// every regime and on both smoothing ramps, continuity of the force across cell
// boundaries, the limits (hard liner, zero depth, equal frictions), a consumed
// cell's friction, removal independent of the smoothing widths, wipeout-only and
// frozen modes.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "liner_test_support.hpp"
#include "rub/elements/liner_track.hpp"

using namespace rub;
using namespace rub::testing;

namespace {

LinerTrackParams params(int cells = 120) {
  LinerTrackParams p;
  p.cells = cells;
  p.blades = 4;
  p.depth = 100e-6;
  p.radius = 0.3;
  p.width = 0.01;
  p.density = 1500.0;
  p.friction_wear = 0.1;
  p.friction_casing = 0.4;
  p.smoothing_linear = 0.3;
  p.smoothing_cubic = 0.1;
  p.cut = CutLaw(inline_curve_table({200.0, 400.0, 800.0, 1600.0, 3200.0},
                                    {0.0, 20e-6, 50e-6, 90e-6, 140e-6}, "cut"));
  return p;
}

// A worn committed state: cells 10..13 worn 0, 30, 60 um and consumed (100 um).
LinerTrackState worn(const LinerTrack& track) {
  LinerTrackState s = track.initial_state();
  std::vector<double> w(static_cast<std::size_t>(track.cells()), 0.0);
  w[10] = 0.0, w[11] = 30e-6, w[12] = 60e-6, w[13] = 100e-6, w[14] = 100e-6, w[15] = 20e-6;
  s.set_wear(w);
  return s;
}

LinerPointResult at(const LinerTrack& t, const LinerTrackState& s, double e, double phi,
                    const RadialLaw& law, double omega = 300.0, const BladeLawState& ls = {}) {
  LinerPointResult r;
  REQUIRE(t.evaluate_point(0, e, phi, omega, law, ls, s, &r, nullptr, nullptr) == Status::ok);
  return r;
}

// Central differences in e and phi of load, friction load and cut, relative 1e-5.
void check_partials(const LinerTrack& t, const LinerTrackState& s, double e, double phi,
                    const RadialLaw& law, LinerRegime regime, double omega = 300.0) {
  const LinerPointResult r = at(t, s, e, phi, law, omega);
  CHECK(r.regime == regime);
  const double he = 1e-10, hp = 1e-6 * t.cell_width();
  const LinerPointResult ep = at(t, s, e + he, phi, law, omega),
                         em = at(t, s, e - he, phi, law, omega);
  const LinerPointResult pp = at(t, s, e, phi + hp, law, omega),
                         pm = at(t, s, e, phi - hp, law, omega);
  REQUIRE(ep.regime == regime);
  REQUIRE(em.regime == regime);
  REQUIRE(pp.regime == regime);
  REQUIRE(pm.regime == regime);
  const auto close = [](double a, double fd, double scale) {
    return std::abs(a - fd) <= 1e-5 * std::max(std::abs(a), scale);
  };
  INFO("e = ", e, ", phi/dphi = ", phi / t.cell_width());
  CHECK(close(r.load_e, (ep.load - em.load) / (2 * he), 1e5));
  CHECK(close(r.friction_e, (ep.friction_load - em.friction_load) / (2 * he), 1e5));
  CHECK(close(r.cut_e, (ep.cut - em.cut) / (2 * he), 1e-2));
  CHECK(close(r.load_phi, (pp.load - pm.load) / (2 * hp), 1e2));
  CHECK(close(r.friction_phi, (pp.friction_load - pm.friction_load) / (2 * hp), 1e2));
  CHECK(close(r.cut_phi, (pp.cut - pm.cut) / (2 * hp), 1e-5));
}

}  // namespace

TEST_CASE("partials equal central differences in every regime and on both smoothing ramps") {
  const LinerTrack track(params());
  const LinerTrackState s = worn(track);
  const LinearPenaltyLaw law(2e7);
  const double dphi = track.cell_width();
  // Mid-cell (no smoothing) in cell 10: open, threshold, cutting, casing.
  check_partials(track, s, -5e-6, 10.4 * dphi, law, LinerRegime::open);
  check_partials(track, s, 6e-6, 10.4 * dphi, law, LinerRegime::threshold);
  check_partials(track, s, 50e-6, 10.4 * dphi, law, LinerRegime::cutting);
  check_partials(track, s, 230e-6, 10.4 * dphi, law, LinerRegime::casing);
  // Linear ramp of cell 10 towards the worn cell 11 (xi in (0.7, 0.9)).
  check_partials(track, s, 50e-6, 10.8 * dphi, law, LinerRegime::cutting);
  check_partials(track, s, 230e-6, 10.75 * dphi, law, LinerRegime::casing);
  check_partials(track, s, 50e-6, 11.85 * dphi, law, LinerRegime::threshold);
  // Cell 12 ramps into the consumed cell 13: both the linear and the cubic ramp (xi > 0.9).
  check_partials(track, s, 180e-6, 12.95 * dphi, law, LinerRegime::casing);
  check_partials(track, s, 108e-6, 12.93 * dphi, law, LinerRegime::cutting);
  // Consumed cell 14 ramping out to the 20 um cell 15: chi from 0 to 1.
  check_partials(track, s, 180e-6, 14.95 * dphi, law, LinerRegime::casing);
  // Reverse rotation: the ramps sit at the low end of the cell.
  check_partials(track, s, 50e-6, 11.2 * dphi, law, LinerRegime::cutting, -300.0);
  check_partials(track, s, 180e-6, 13.04 * dphi, law, LinerRegime::casing, -300.0);
  // A Fig 3 blade on its loading curve.
  PlasticRadialLawParams pp;
  pp.loading = inline_curve_table({0.0, 1e-4, 2e-4, 3e-4}, {0.0, 1000.0, 1800.0, 2200.0}, "L");
  pp.unloading = inline_curve_table({0.0, 1e-4, 2e-4}, {0.0, 2000.0, 4000.0}, "U");
  const PlasticRadialLaw fig3(pp);
  check_partials(track, s, 120e-6, 10.85 * dphi, fig3, LinerRegime::cutting);
}

TEST_CASE("the force is continuous across cell boundaries (linear smoothing)") {
  const LinerTrack track(params());
  const LinerTrackState s = worn(track);
  const LinearPenaltyLaw law(2e7);
  const double dphi = track.cell_width();
  for (int j = 10; j < 15; ++j) {
    const double b = (j + 1) * dphi, h = 1e-10;
    const LinerPointResult l = at(track, s, 150e-6, b - h, law),
                           r = at(track, s, 150e-6, b + h, law);
    INFO("boundary after cell ", j);
    CHECK(std::abs(l.load - r.load) < 1e-3 * std::max(1.0, l.load));
    CHECK(std::abs(l.friction_load - r.friction_load) < 1e-3 * std::max(1.0, l.friction_load));
    CHECK(std::abs(l.surface - r.surface) < 1e-12);
  }
}

TEST_CASE("a consumed cell: F_T = mu_c P; equal frictions make the cubic smoothing inert") {
  const LinerTrack track(params());
  const LinerTrackState s = worn(track);
  const LinearPenaltyLaw law(2e7);
  const double dphi = track.cell_width();
  const LinerPointResult c = at(track, s, 150e-6, 13.5 * dphi, law);
  CHECK(c.regime == LinerRegime::casing);
  CHECK(c.friction_load == doctest::Approx(0.4 * c.load).epsilon(1e-14));
  // Fresh liner on the casing: mu_w P_d + mu_c (P - P_d).
  const LinerPointResult f = at(track, s, 230e-6, 10.4 * dphi, law);
  const double pd = track.params().cut.load(100e-6);
  CHECK(f.friction_load == doctest::Approx(0.1 * pd + 0.4 * (f.load - pd)).epsilon(1e-12));
  LinerTrackParams p = params();
  p.friction_casing = p.friction_wear;
  const LinerTrack equal(p);
  const LinerTrackState se = worn(equal);
  for (double x : {12.92, 12.95, 12.99, 13.5, 14.97}) {
    const LinerPointResult r = at(equal, se, 150e-6, x * dphi, law);
    CHECK(r.friction_load == doctest::Approx(0.1 * r.load).epsilon(1e-14));
    CHECK(r.friction_phi == doctest::Approx(0.1 * r.load_phi).epsilon(1e-12).scale(1e-9));
  }
}

TEST_CASE(
    "limits: an infinitely hard liner is the plain snub; zero depth is the snub with casing "
    "friction") {
  const LinearPenaltyLaw law(2e7);
  LinerTrackParams hard = params();
  hard.cut = CutLaw();
  const LinerTrack h(hard);
  LinerDrive d;
  d.omega = 300.0;
  d.duration = 2 * kTwoPi / d.omega;
  d.dt = 0.5 * h.cell_width() / d.omega;
  d.incursion = [](double, double phi) { return 40e-6 * std::cos(phi); };
  const LinerRun run = run_liner(h, law, d);
  CHECK(run.volume == 0.0);
  const LinerTrackState s = h.initial_state();
  for (double phi : {0.1, 0.5, 1.0}) {
    const LinerPointResult r = at(h, s, 40e-6 * std::cos(phi), phi, law);
    CHECK(r.load == doctest::Approx(2e7 * 40e-6 * std::cos(phi)).epsilon(1e-14));
    CHECK(r.friction_load == doctest::Approx(0.1 * r.load).epsilon(1e-14));
    CHECK(r.load_e == 2e7);
  }
  LinerTrackParams zero = params();
  zero.depth = 0.0;
  const LinerTrack z(zero);
  const LinerTrackState zs = z.initial_state();
  const LinerPointResult r = at(z, zs, 30e-6, 0.7, law);
  CHECK(r.load == doctest::Approx(600.0).epsilon(1e-14));
  CHECK(r.friction_load == doctest::Approx(0.4 * 600.0).epsilon(1e-14));
  CHECK(r.cut == 0.0);
}

TEST_CASE("removal does not depend on the smoothing widths (force only)") {
  const LinearPenaltyLaw law(1e8);
  std::vector<double> volumes;
  for (double eta : {1.0, 0.2}) {
    for (double eps : {0.05, 0.5}) {
      LinerTrackParams p = params(720);
      p.blades = 1;
      p.smoothing_linear = eta;
      p.smoothing_cubic = eps;
      const LinerTrack track(p);
      LinerDrive d;
      d.omega = 300.0;
      d.duration = 3 * kTwoPi / d.omega;
      d.dt = 0.6 * track.cell_width() / d.omega;
      d.incursion = [](double t, double phi) { return -5e-6 + 2e-3 * t * (1.0 + std::cos(phi)); };
      volumes.push_back(run_liner(track, law, d).volume);
    }
  }
  for (double v : volumes) CHECK(v == doctest::Approx(volumes[0]).epsilon(1e-12));
  CHECK(volumes[0] > 0.0);
}

TEST_CASE(
    "wipeout only: no load or friction, the cut follows the incursion; frozen: nothing removed") {
  LinerTrackParams p = params();
  p.wipeout_only = true;
  const LinerTrack w(p);
  const LinerTrackState s = worn(w);
  const LinearPenaltyLaw law(2e7);
  const double dphi = w.cell_width();
  const LinerPointResult r = at(w, s, 70e-6, 11.4 * dphi, law);
  CHECK(r.load == 0.0);
  CHECK(r.friction_load == 0.0);
  CHECK(r.cut == doctest::Approx(40e-6).epsilon(1e-12));  // 70 um past a 30 um worn surface
  CHECK(r.cut_e == 1.0);
  check_partials(w, s, 70e-6, 11.8 * dphi, law, LinerRegime::cutting);
  LinerTrackParams f = params();
  f.frozen = true;
  const LinerTrack fr(f);
  const LinerTrackState fs = worn(fr);
  // Against the worn surface: the blade law alone, no cut.
  const LinerPointResult q = at(fr, fs, 70e-6, 11.4 * dphi, law);
  CHECK(q.load == doctest::Approx(2e7 * 40e-6).epsilon(1e-12));
  CHECK(q.cut == 0.0);
  LinerDrive d;
  d.omega = 300.0;
  d.duration = kTwoPi / d.omega;
  d.dt = 0.5 * dphi / d.omega;
  d.incursion = [](double, double) { return 80e-6; };
  const LinerRun run = run_liner(fr, law, d);
  CHECK(run.volume == 0.0);
}
