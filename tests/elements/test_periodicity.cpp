// Periodic in the rotor angle (Traits::periodic, periodicity.hpp; issue 16 item 4):
// which casing profiles, forces and liners move in time, the key each names,
// and their frozen copies: a profile held at t is the profile at t for every
// later time; a liner frozen by frozen() removes nothing and has no wipeout.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "rub/elements/casing_profile.hpp"
#include "rub/elements/harmonic_force.hpp"
#include "rub/elements/liner_law.hpp"
#include "rub/elements/periodicity.hpp"
#include "rub/elements/table_force.hpp"

using namespace rub;

namespace {

CasingProfileParams segment() {
  CasingProfileParams s;
  s.kind = ProfileKind::segment;
  s.angle = 1.0;
  s.width = 0.8;
  s.taper = 0.15;
  s.height = 2e-4;
  s.where = "[element 3] profiles[1]";
  return s;
}

}  // namespace

TEST_CASE("casing profiles: the key that moves in time, and the profile held at t") {
  CHECK(CasingProfile({segment()}).aperiodic_reason().empty());
  CasingProfileParams adv = segment();
  adv.has_rate = true, adv.rate = 1e-3, adv.start = 0.05;
  CasingProfileParams spot = segment();
  spot.kind = ProfileKind::high_spot, spot.taper = 0.0, spot.angular_speed = -3.0;
  CasingProfileParams off;
  off.kind = ProfileKind::offset, off.dx = 1e-5, off.vy = 2e-4, off.where = "profile";
  CHECK(CasingProfile({adv}).aperiodic_reason() ==
        "[element 3] profiles[1].rate = 0.001 m/s: the profile advances in time");
  CHECK(CasingProfile({spot}).aperiodic_reason().find("profiles[1].angular_speed = -3 rad/s") != std::string::npos);
  CHECK(CasingProfile({off}).aperiodic_reason() ==
        "profile.vy = 0.0002 m/s: the casing centre moves in time");
  // The first moving profile of several is named.
  CHECK(CasingProfile({segment(), off, adv}).aperiodic_reason().find("profile.vy") == 0);

  const CasingProfile all({adv, spot, off});
  for (double t : {0.0, 0.1, 0.3}) {  // before the start, growing, capped at the height
    const CasingProfile held = all.frozen_at(t);
    CHECK(held.aperiodic_reason().empty());
    for (double phi = -1.0; phi < 7.0; phi += 0.05)
      for (double later : {0.0, 1.0, 17.5}) {
        double s0 = 0.0, s1 = 0.0;
        CHECK(held.reduction(phi, later, &s1) == doctest::Approx(all.reduction(phi, t, &s0)).epsilon(1e-14));
        CHECK(s1 == doctest::Approx(s0).epsilon(1e-12));
      }
  }
  // A growing height without a cap is held at the height reached.
  CasingProfileParams grow = adv;
  grow.height = std::numeric_limits<double>::quiet_NaN();
  CHECK(CasingProfile({grow}).frozen_at(0.25).reduction(1.0, 5.0) == doctest::Approx(2e-4));
}

TEST_CASE("harmonic_force: periodic over nu revolutions when order * nu is an integer") {
  HarmonicForceParams p;
  p.amplitude = 1.0, p.where = "[element 2]";
  p.order = 3.0;
  auto integer = make_harmonic_force(p);
  CHECK(integer->traits().periodic);
  p.order = 1.5;
  auto half = make_harmonic_force(p);
  CHECK_FALSE(half->traits().periodic);
  const auto* f = dynamic_cast<const HarmonicFreeze*>(half.get());
  REQUIRE(f != nullptr);
  CHECK(f->aperiodic_reason(1).find("element 2 (harmonic_force) order = 1.5") == 0);
  CHECK(f->aperiodic_reason(2).empty());
  CHECK(f->aperiodic_reason(3).find("order * nu must be an integer") != std::string::npos);
  CHECK(f->frozen(0.0) == nullptr);  // no frozen state makes sense
}

TEST_CASE("a wearing liner is aperiodic; frozen(): nothing removed, no wipeout, its note") {
  LinerLawParams p;
  p.blade = std::make_shared<LinearPenaltyLaw>(1e6, "[element 2]");
  p.blades = 2, p.points = 1, p.where = "[element 2]";
  LinerTrackParams t;
  t.name = "MC", t.cells = 36, t.depth = 1e-3, t.radius = 0.3, t.width = 0.01, t.density = 1500.0;
  t.cut = CutLaw::linear(20.0, 1e7);
  p.tracks = {t};
  WipeoutParams w;
  w.density = 1500.0, w.width = 0.01;
  p.wipeout = {w};
  p.initial_wear = {std::vector<double>(36, 1e-5)};
  p.initial_wear_source = "the wear of w.csv (element 2, t = 1 s)";
  const LinerLaw wearing(p);
  CHECK(wearing.aperiodic_reason() ==
        "[element 2] liner.frozen = false: the liner wears in time (removal, wipeout)");
  CHECK(wearing.frozen_note().empty());
  const auto frozen = wearing.frozen();
  REQUIRE(frozen != nullptr);
  CHECK(frozen->aperiodic_reason().empty());
  CHECK(frozen->frozen_note().find("the liner is frozen at the wear of w.csv (element 2, t = 1 s): "
                                   "harmonic balance removes nothing and has no wipeout") == 0);

  // One blade in a cutting regime, a whole revolution of steps: the wearing law
  // cuts and wipes out, the frozen one loads the blade against the given wear only.
  for (const TipNormalLaw* law : {static_cast<const TipNormalLaw*>(&wearing), frozen.get()}) {
    auto committed = law->initial_history(2, 1), trial = law->initial_history(2, 1);
    const double omega = 200.0, dt = 0.5 * (2 * std::numbers::pi / 36) / omega;
    double wipeout = 0.0, load = 0.0;
    for (int n = 1; n <= 80; ++n) {
      const Step step{{(n - 1) * dt, omega * (n - 1) * dt, omega, 0.0}, {n * dt, omega * n * dt, omega, 0.0}};
      law->begin_trial(*committed, trial.get());
      for (int k = 0; k < 2; ++k) {
        TipKinematics in;
        in.point = k, in.blade = k, in.track = 0;
        in.incursion = 5e-5;
        in.angle = omega * n * dt + std::numbers::pi * k;
        in.radius = 0.3, in.tip_speed = omega * 0.3;
        TipLoad out;
        REQUIRE(law->evaluate(step, in, committed.get(), trial.get(), &out) == Status::ok);
        wipeout = std::max(wipeout, std::abs(out.wipeout_t));
        load = out.load;
      }
      std::swap(committed, trial);
    }
    const auto& wear = dynamic_cast<const LinerWear&>(*law);
    const double volume = wear.removed_volume(*committed, 0);
    if (law == &wearing) {
      CHECK(volume > 0.0);
      CHECK(wipeout > 0.0);
    } else {
      CHECK(volume == 0.0);
      CHECK(wipeout == 0.0);
      CHECK(load == doctest::Approx(1e6 * (5e-5 - 1e-5)));  // the blade against the worn surface
    }
  }
}
