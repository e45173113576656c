// Wipeout force (PHYSICS.md sections 3 and 8): the formula at stagger 0, +-30
// and 89.9 degrees, the force normal to the chord, the direction reversing with
// the rotation, partials, the impulse of a steady cut against the volume the
// liner track removed, zero density, a table filled from the formula, the table
// left, the stagger of the paper's LE/TE points, bad tables.
#include <doctest/doctest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "liner_test_support.hpp"
#include "rub/elements/liner_track.hpp"
#include "rub/elements/wipeout.hpp"
#include "scratch.hpp"

using namespace rub;
using namespace rub::testing;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Wipeout formula(double beta, double density = 1500.0, double width = 0.01) {
  WipeoutParams p;
  p.density = density;
  p.width = width;
  p.stagger = beta;
  return Wipeout(p);
}

WipeoutForce force_of(const Wipeout& w, double delta, double v) {
  WipeoutForce f;
  REQUIRE(w.force(delta, v, &f) == Status::ok);
  return f;
}

}  // namespace

TEST_CASE("formula at stagger 0, +-30 and 89.9 degrees; the force is normal to the chord") {
  const double rho = 1500.0, b = 0.01, delta = 20e-6, v = 300.0;
  const double m = rho * delta * b * v * v;  // 27 N
  const WipeoutForce f0 = force_of(formula(0.0), delta, v);
  CHECK(f0.t == doctest::Approx(-m).epsilon(1e-15));  // full tip speed, pure drag
  CHECK(f0.a == 0.0);
  for (double deg : {30.0, -30.0, 89.9}) {
    const double beta = deg * kDeg;
    const WipeoutForce f = force_of(formula(beta), delta, v);
    CHECK(f.t == doctest::Approx(-m * std::cos(beta) * std::cos(beta)).epsilon(1e-14));
    CHECK(f.a == doctest::Approx(m * std::cos(beta) * std::sin(beta)).epsilon(1e-14));
    // Frictionless face: F . c = 0 with c = cos(beta) e_a + sin(beta) e_t.
    CHECK(std::abs(f.t * std::sin(beta) + f.a * std::cos(beta)) < 1e-13 * m);
  }
  // 30 deg: cos^2 = 0.75; -30 deg: the axial part changes sign.
  CHECK(force_of(formula(30 * kDeg), delta, v).t == doctest::Approx(-0.75 * m).epsilon(1e-14));
  CHECK(force_of(formula(-30 * kDeg), delta, v).a < 0.0);
  // 89.9 deg: nearly edge-on, almost nothing.
  CHECK(std::abs(force_of(formula(89.9 * kDeg), delta, v).t) < 1e-5 * m);
  // The other sense of rotation reverses the force; no cut, no force; no density, no force.
  const WipeoutForce r = force_of(formula(30 * kDeg), delta, -v);
  CHECK(r.t == doctest::Approx(0.75 * m).epsilon(1e-14));
  CHECK(r.a == doctest::Approx(-force_of(formula(30 * kDeg), delta, v).a).epsilon(1e-14));
  CHECK(force_of(formula(0.3), 0.0, v).t == 0.0);
  CHECK(force_of(formula(0.3, 0.0), delta, v).t == 0.0);
}

TEST_CASE("partials in delta and v equal central differences") {
  const Wipeout w = formula(-0.6);
  for (double v : {250.0, -180.0}) {
    const WipeoutForce f = force_of(w, 30e-6, v);
    const double hd = 1e-12, hv = 1e-5;
    const WipeoutForce dp = force_of(w, 30e-6 + hd, v), dm = force_of(w, 30e-6 - hd, v);
    const WipeoutForce vp = force_of(w, 30e-6, v + hv), vm = force_of(w, 30e-6, v - hv);
    CHECK(f.t_delta == doctest::Approx((dp.t - dm.t) / (2 * hd)).epsilon(1e-6));
    CHECK(f.a_delta == doctest::Approx((dp.a - dm.a) / (2 * hd)).epsilon(1e-6));
    CHECK(f.t_speed == doctest::Approx((vp.t - vm.t) / (2 * hv)).epsilon(1e-7));
    CHECK(f.a_speed == doctest::Approx((vp.a - vm.a) / (2 * hv)).epsilon(1e-7));
  }
}

TEST_CASE(
    "impulse of a steady cut: integral F dt = -rho V_removed |v| cos(beta) n (volume from the "
    "liner track)") {
  // A rigid blade in wipeout-only mode cuts 25 um of fresh liner over half a revolution
  // (e_free = 25 um everywhere); the wipeout force is integrated over the steps
  // with the cut depth of each step end, and held against the removed volume.
  LinerTrackParams p;
  p.cells = 720;
  p.blades = 1;
  p.depth = 1e-3;
  p.radius = 0.3;
  p.width = 0.01;
  p.density = 1500.0;
  p.wipeout_only = true;
  const LinerTrack track(p);
  const double beta = -45.0 * kDeg, omega = 400.0, v = omega * 0.3;
  const Wipeout w = formula(beta, p.density, p.width);
  const LinearPenaltyLaw law(1e8);
  LinerTrackState c = track.initial_state(), t = track.initial_state();
  BladeLawState lc, lt;
  LinerPointResult r;
  const double dt = 0.5 * track.cell_width() / omega;
  const int steps = 720;  // half a revolution over fresh liner (ahead of the blade: no smoothing)
  double it = 0.0, ia = 0.0;
  for (int n = 0; n <= steps; ++n) {
    const double phi = omega * n * dt;
    track.begin_trial(c, &t);
    REQUIRE(track.evaluate_point(0, 25e-6, phi, omega, law, lc, c, &r, &t, &lt) == Status::ok);
    if (n > 0) {
      const WipeoutForce f = force_of(w, r.cut, v);
      it += f.t * dt, ia += f.a * dt;
    }
    std::swap(c, t);
    std::swap(lc, lt);
  }
  const double volume = track.removed_volume(c);
  CHECK(volume == doctest::Approx(25e-6 * p.width * p.radius * std::numbers::pi).epsilon(1e-12));
  // The track's volume is measured on the liner surface radius R_L0, as the wipeout speed.
  const double jt = -p.density * volume * v * std::cos(beta) * std::cos(beta);
  const double ja = p.density * volume * v * std::cos(beta) * std::sin(beta);
  CHECK(it == doctest::Approx(jt).epsilon(1e-9));
  CHECK(ia == doctest::Approx(ja).epsilon(1e-9));
}

TEST_CASE("a table filled from the formula agrees with it; leaving the table asks for a retry") {
  const double rho = 1500.0, b = 0.01, beta = 30 * kDeg;
  WipeoutParams p;
  p.use_table = true;
  p.stagger = beta;
  for (int i = 0; i <= 10; ++i) p.table.depths.push_back(10e-6 * i);
  for (int k = 0; k <= 40; ++k) p.table.speeds.push_back(100.0 + 10.0 * k);
  for (double d : p.table.depths)
    for (double s : p.table.speeds) p.table.forces.push_back(rho * d * b * s * s * std::cos(beta));
  const Wipeout table(p);
  const Wipeout exact = formula(beta, rho, b);
  // Exact at the grid and linear in delta; bilinear in speed: error below h^2 f''/8 = 25 rho d b
  // cos.
  for (double d : {10e-6, 35e-6, 72e-6})
    for (double s : {100.0, 155.0, 333.3, -222.0}) {
      const WipeoutForce a = force_of(table, d, s), e = force_of(exact, d, s);
      const double bound = 25.0 * rho * d * b * std::cos(beta) * 1.0001;
      CHECK(std::abs(a.t - e.t) <= bound * std::cos(beta));
      CHECK(std::abs(a.a - e.a) <= bound * std::abs(std::sin(beta)));
      CHECK(a.t * e.t > 0.0);
    }
  WipeoutForce f;
  CHECK(table.force(200e-6, 200.0, &f) == Status::retry);
  CHECK(table.force(50e-6, 600.0, &f) == Status::retry);
  CHECK(table.force(50e-6, 50.0, &f) == Status::retry);
  CHECK(table.force(0.0, 50.0, &f) == Status::ok);  // no cut: no force, anywhere
}

TEST_CASE(
    "table files: rows of depth then forces at the speeds of the first row; errors name file and "
    "line") {
  const auto dir = rub::test::process_dir("rub_test_wipeout_");
  const auto good = dir / "wipeout.csv";
  std::ofstream(good)
      << "# wipeout force, N\ndepth_m, 100, 200\n0, 0, 0\n1e-5, 1.5, 6\n2e-5, 3, 12\n";
  const WipeoutTable t = read_wipeout_table(good, "[element 2] wipeout_table");
  CHECK(t.speeds == std::vector<double>{100.0, 200.0});
  CHECK(t.depths.size() == 3);
  CHECK(t.forces[5] == 12.0);
  const auto bad = dir / "wipeout_bad.csv";
  std::ofstream(bad) << "depth_m, 100, 200\n0, 0, 0\n1e-5, 1.5\n";
  try {
    read_wipeout_table(bad, "[element 2] wipeout_table");
    FAIL("no error");
  } catch (const InputError& e) {
    const std::string m = e.what();
    CHECK(m.find(bad.string() + ":3:") != std::string::npos);
    CHECK(m.find("[element 2] wipeout_table") != std::string::npos);
  }
  std::ofstream(bad) << "depth_m, 100, 200\n0, 1, 0\n1e-5, 1.5, 2\n";
  CHECK_THROWS_AS(read_wipeout_table(bad, "k"), InputError);
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

TEST_CASE("stagger from the contact points: the paper's TE trailing the LE gives beta < 0") {
  // R = 0.3 m, TE 0.1 rad behind the LE, 30 mm downstream: -45 deg.
  CHECK(stagger_from_points(0.3, 0.0, -0.1, 0.0, 0.03) ==
        doctest::Approx(-45.0 * kDeg).epsilon(1e-14));
  // The paper's 5.8 deg at 30 mm: tan(beta) = 0.3 * (-0.1012) / 0.03.
  CHECK(stagger_from_points(0.3, 0.0, -5.8 * kDeg, 0.0, 0.03) ==
        doctest::Approx(std::atan(-0.3 * 5.8 * kDeg / 0.03)).epsilon(1e-14));
  CHECK(stagger_from_points(0.3, 0.0, 0.0, 0.0, 0.03) == 0.0);
  WipeoutParams p;
  p.stagger = 2.0;
  p.where = "[element 5] wipeout";
  CHECK_THROWS_AS(Wipeout{p}, InputError);
}
