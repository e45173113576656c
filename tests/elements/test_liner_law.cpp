// The liner law plugged into the tip-contact stage: exact element Jacobians
// against central differences at random states with a worn liner, plastic
// blades, dynamic blades, lean, hade and a flexible ring, in every regime and on
// the smoothing ramps; wipeout on the blades only; the same committed history
// giving the same trial; the history's checkpoint round trip; a blade law
// without a liner.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include "element_test_support.hpp"
#include "gradient_check.hpp"
#include "rub/elements/liner_law.hpp"
#include "rub/elements/tip_contact.hpp"
#include "tip_contact_fixture.hpp"

using namespace rub;
using namespace rub::testing;

namespace {

constexpr double kPi = std::numbers::pi;

std::shared_ptr<const RadialLaw> fig3() {
  PlasticRadialLawParams p;
  p.loading = inline_curve_table({0.0, 1e-5, 2e-5, 4e-5, 8e-5}, {0.0, 100.0, 180.0, 300.0, 400.0},
                                 "loading");
  p.unloading =
      inline_curve_table({0.0, 1e-5, 2e-5, 4e-5}, {0.0, 200.0, 400.0, 800.0}, "unloading");
  return std::make_shared<PlasticRadialLaw>(p);
}

LinerLawParams liner_params(int blades, bool wipeout_only = false) {
  LinerLawParams p;
  p.blade = fig3();
  p.blades = blades;
  p.points = 3;
  for (const char* name : {"LE", "MC", "TE"}) {
    LinerTrackParams t;
    t.name = name;
    t.cells = 360;
    t.depth = 40e-6;
    t.radius = 0.3;
    t.width = 0.01;
    t.density = 2000.0;
    t.friction_wear = 0.15;
    t.friction_casing = 0.35;
    t.smoothing_linear = 0.5;
    t.smoothing_cubic = 0.2;
    t.wipeout_only = wipeout_only;
    t.cut =
        CutLaw(inline_curve_table({20.0, 100.0, 400.0, 1600.0}, {0.0, 10e-6, 30e-6, 60e-6}, "cut"));
    p.tracks.push_back(t);
    WipeoutParams w;
    w.density = 2000.0;
    w.width = 0.01;
    w.stagger = -0.5;
    p.wipeout.push_back(w);
  }
  p.where = "[element 2]";
  return p;
}

// A worn committed history: random wear (a fifth of the cells consumed) and plastic sets.
std::unique_ptr<History> worn_history(const TipContact& e, const LinerLaw& law, std::mt19937& rng) {
  auto h = e.initial_history();
  auto& lh = dynamic_cast<LinerLawHistory&>(*h);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int p = 0; p < law.wear_tracks(); ++p) {
    std::vector<double> w(360);
    for (double& x : w) x = unit(rng) < 0.2 ? 40e-6 : 40e-6 * unit(rng);
    lh.tracks[size_t(p)].set_wear(w);
  }
  for (BladeLawState& s : lh.points) s = law.blade().advance(3e-5 * unit(rng), 0.0, {});
  return h;
}

// True when every point in contact is clear of the kinks FD steps could straddle:
// contact onset, regime and cell boundaries, the blade law's peak and plastic set.
bool clear_of_kinks(const TipContact& e, const LinerLaw& law, const Step& s, const StageState& st,
                    const History& committed, std::set<int>* regimes, int* ramps) {
  const auto& lh = dynamic_cast<const LinerLawHistory&>(committed);
  for (int i = 0; i < e.contact_points(); ++i) {
    const auto r = e.report(s, st.q, st.v, &committed, i);
    const TipKinematics& k = r.kinematics;
    if (std::abs(k.incursion) < 1e-7) return false;
    const LinerTrack& track = law.wear_track(k.track);
    const BladeLawState& bs = lh.points[size_t(k.point)];
    const auto at = [&](double de, double dphi) {
      LinerPointResult pr;
      REQUIRE(track.evaluate_point(k.blade, k.incursion + de, k.angle + dphi, s.to.omega,
                                   law.blade(), bs, lh.tracks[size_t(k.track)], &pr, nullptr,
                                   nullptr) == Status::ok);
      return pr;
    };
    const LinerPointResult c = at(0.0, 0.0);
    // Contact onset sits at the worn surface (plus the plastic set), not at E = 0.
    for (double de : {-1e-7, 1e-7})
      if (at(de, 0.0).regime != c.regime) return false;
    if (c.regime == LinerRegime::open) continue;
    const double u = std::fmod(std::fmod(k.angle, 2 * kPi) + 2 * kPi, 2 * kPi) / track.cell_width();
    if (std::abs(u - std::round(u)) < 1e-5) return false;
    for (double dp : {-1e-7, 1e-7})
      if (at(0.0, dp).regime != c.regime) return false;
    if (std::abs(c.compression - bs.peak) < 1e-7 || std::abs(c.compression - bs.plastic) < 1e-7)
      return false;
    // The smoothing ramps' ends (lambda, zeta reaching 0 or 1).
    const double xi = u - std::floor(u), prog = s.to.omega >= 0 ? xi : 1 - xi;
    for (double edge : {0.5, 0.8})
      if (std::abs(prog - edge) < 1e-5) return false;
    regimes->insert(static_cast<int>(c.regime));
    *ramps += c.load_phi != 0.0 || c.friction_phi != 0.0 || c.cut_phi != 0.0;
  }
  return true;
}

}  // namespace

TEST_CASE("element Jacobians with a worn liner and plastic blades, every regime and the ramps") {
  for (bool wipeout_only : {false, true}) {
    StageSpec spec;
    spec.clearance = 1e-4;
    TipContactParams prm = stage_params(spec);
    const auto law = std::make_shared<LinerLaw>(liner_params(spec.blades, wipeout_only));
    prm.law = law;
    const TipContact e(prm);
    REQUIRE(e.traits().has_history);
    std::mt19937 rng(wipeout_only ? 77 : 7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    // 5 digits (PHYSICS.md 2) at the best of three FD steps, ~1e-8, 3e-8 and 3e-9 m: the
    // force's round-off is not eps |f| but about N_c eps on the smoothing ramps (the
    // angle's place in its cell, xi = u - j, carries log10(N_c) digits fewer), which
    // bounds the step from below, and the splines' curvature bounds it from above.
    // Entries below 1e-4 of the largest are judged against that level. Kinks are
    // kept 1e-7 away.
    GradientCheckOptions steps[3];
    const double scales[3] = {1.5e-3, 5e-3, 5e-4};
    for (int k = 0; k < 3; ++k)
      steps[k].q_scale = scales[k], steps[k].v_scale = 1e-2, steps[k].floor = 1e-4;
    std::set<int> regimes;
    int ramps = 0, checked = 0, loaded = 0;
    for (int trial = 0; trial < 3000 && checked < 40; ++trial) {
      const auto committed = worn_history(e, *law, rng);
      const StageState st = random_state(e, spec, rng, 1.5);
      const Step s = step_at(0.3, 2 * kPi * unit(rng), 300.0 * unit(rng));
      if (!clear_of_kinks(e, *law, s, st, *committed, &regimes, &ramps)) continue;
      ++checked;
      auto r = check_gradients(e, s, st.q, st.v, committed.get(), steps[0]);
      for (int k = 1; k < 3 && !r.ok(1e-5); ++k)
        r = check_gradients(e, s, st.q, st.v, committed.get(), steps[k]);
      INFO(r.message, " worst dfdq ", r.dfdq_error, " dfdv ", r.dfdv_error);
      CHECK(r.ok(1e-5));
      loaded += r.force.cwiseAbs().maxCoeff() > 0.0;
    }
    CHECK(checked == 40);
    CHECK(loaded > 20);
    MESSAGE("wipeout_only ", wipeout_only, ": regimes seen ", regimes.size(), ", ramp points ",
            ramps);
    if (!wipeout_only)
      CHECK(regimes == std::set<int>{1, 2, 3});  // threshold, cutting, casing
    else
      CHECK(regimes.size() >= 2);
    CHECK(ramps > 0);
  }
}

TEST_CASE("wipeout loads the blades only: rotor + casing forces balance to the wipeout force") {
  StageSpec spec;
  spec.tip_nodes = 0;
  spec.lean = spec.hade = 0.0;
  spec.rotor_axial = false;
  spec.axial_casing = false;
  spec.profile = false;
  TipContactParams prm = stage_params(spec);
  const auto law = std::make_shared<LinerLaw>(liner_params(spec.blades));
  prm.law = law;
  const TipContact e(prm);
  const auto committed = e.initial_history();
  std::mt19937 rng(3);
  const StageState st = random_state(e, spec, rng, 1.3);
  const Step s = step_at(0.0, 0.7, 400.0);
  const Index n = static_cast<Index>(e.dofs().size());
  Eigen::VectorXd f(n);
  REQUIRE(e.evaluate(s, st.q, st.v, committed.get(), f, nullptr, nullptr, nullptr) == Status::ok);
  Eigen::Vector2d wipeout = Eigen::Vector2d::Zero(), casing = Eigen::Vector2d::Zero();
  for (int i = 0; i < e.contact_points(); ++i) {
    const auto r = e.report(s, st.q, st.v, committed.get(), i);
    const double c = std::cos(r.kinematics.angle), sn = std::sin(r.kinematics.angle);
    wipeout += r.load.wipeout_t * Eigen::Vector2d(-sn, c);
  }
  for (Index j = 2; j + 1 < n; j += 2) casing += Eigen::Vector2d(f[j], f[j + 1]);
  const Eigen::Vector2d rotor(f[0], f[1]);
  REQUIRE(wipeout.norm() > 0.0);
  CHECK((rotor + casing - wipeout).norm() < 1e-9 * rotor.norm());
  // No density: no wipeout, rotor and casing balance.
  LinerLawParams none = liner_params(spec.blades);
  for (auto& w : none.wipeout) w.density = 0.0;
  prm.law = std::make_shared<LinerLaw>(none);
  const TipContact e0(prm);
  const auto h0 = e0.initial_history();
  Eigen::VectorXd f0(n);
  REQUIRE(e0.evaluate(s, st.q, st.v, h0.get(), f0, nullptr, nullptr, nullptr) == Status::ok);
  Eigen::Vector2d c0 = Eigen::Vector2d::Zero();
  for (Index j = 2; j + 1 < n; j += 2) c0 += Eigen::Vector2d(f0[j], f0[j + 1]);
  CHECK((Eigen::Vector2d(f0[0], f0[1]) + c0).norm() < 1e-9 * f0.head(2).norm());
  // The casing force does not depend on the density for fixed kinematics.
  CHECK((c0 - casing).norm() < 1e-9 * c0.norm());
}

TEST_CASE("the same committed history gives the same trial; checkpoints round trip") {
  StageSpec spec;
  TipContactParams prm = stage_params(spec);
  const auto law = std::make_shared<LinerLaw>(liner_params(spec.blades));
  prm.law = law;
  const TipContact e(prm);
  std::mt19937 rng(11);
  const auto committed = e.initial_history();  // fresh liner: the blades cut
  const StageState st = random_state(e, spec, rng, 1.4);
  const Step s = step_at(0.0, 0.4, 300.0);
  const Index n = static_cast<Index>(e.dofs().size());
  // Two steps: place the cursors, then move a little so that cells are cut.
  auto t1 = committed->clone();
  Eigen::VectorXd f(n), f2(n), f3(n);
  REQUIRE(e.evaluate(s, st.q, st.v, committed.get(), f, nullptr, nullptr, t1.get()) == Status::ok);
  Step s2 = s;
  s2.to.theta += 0.02;
  s2.to.t += 0.02 / 300.0;
  auto a = e.initial_history(), b = t1->clone();
  REQUIRE(e.evaluate(s2, st.q, st.v, t1.get(), f2, nullptr, nullptr, a.get()) == Status::ok);
  REQUIRE(e.evaluate(s2, st.q, st.v, t1.get(), f3, nullptr, nullptr, b.get()) == Status::ok);
  CHECK(f2 == f3);
  std::vector<double> sa, sb;
  a->save(&sa);
  b->save(&sb);
  CHECK(sa == sb);
  double removed = 0.0;
  for (int p = 0; p < 3; ++p) removed += law->removed_volume(*a, p);
  CHECK(removed > 0.0);
  // Round trip through save/load into a fresh history.
  auto c = e.initial_history();
  c->load(sa);
  std::vector<double> sc;
  c->save(&sc);
  CHECK(sc == sa);
  // Probes: plastic set, cut, track volume per point.
  const auto names = e.probe_names();
  CHECK(names[4] == "blade1.LE.plastic_set");
  CHECK(names[6] == "blade1.LE.track_volume");
}

TEST_CASE("a Fig 3 blade law without a liner: P = B(E), F_T = mu P, the plastic set grows") {
  StageSpec spec;
  spec.tip_nodes = 0;
  spec.lean = spec.hade = 0.0;
  spec.rotor_axial = false;
  spec.ring_nodes = 0;
  spec.profile = false;
  TipContactParams prm = stage_params(spec);
  prm.points.resize(1);
  prm.points[0].name = "";
  LinerLawParams lp;
  lp.blade = fig3();
  lp.blades = spec.blades;
  lp.points = 1;
  lp.friction = 0.2;
  const auto law = std::make_shared<LinerLaw>(lp);
  prm.law = law;
  const TipContact e(prm);
  const auto committed = e.initial_history();
  Eigen::VectorXd q(2), v = Eigen::VectorXd::Zero(2);
  q << 1.3e-4, 0.0;                          // 30 um into the casing at the blade facing +x
  const Step s = step_at(0.0, -0.2, 300.0);  // blade 1, point at 0.15 + 0.05: phi = 0
  const auto r = e.report(s, q, v, committed.get(), 0);
  const double E = r.kinematics.incursion;
  CHECK(E == doctest::Approx(3e-5).epsilon(1e-3));
  CHECK(r.load.load == doctest::Approx(law->blade().load(E, 300.0, {}, nullptr)).epsilon(1e-14));
  CHECK(r.load.friction == doctest::Approx(0.2 * r.load.load).epsilon(1e-14));
  auto t = committed->clone();
  Eigen::VectorXd f(2);
  REQUIRE(e.evaluate(s, q, v, committed.get(), f, nullptr, nullptr, t.get()) == Status::ok);
  CHECK(dynamic_cast<const LinerLawHistory&>(*t).points[0].plastic > 0.0);
  GradientCheckOptions opt;
  opt.q_scale = 1e-5;
  const auto g = check_gradients(e, s, q, v, committed.get(), opt);
  INFO(g.message);
  CHECK(g.ok(1e-6));
}

TEST_CASE("a law built for another layout is refused") {
  const LinerLaw law(liner_params(3));
  CHECK_THROWS_AS(law.initial_history(4, 3), InputError);
  LinerLawParams p = liner_params(3);
  p.tracks.pop_back();
  CHECK_THROWS_AS(LinerLaw{p}, InputError);
}
