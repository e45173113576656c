// The tip-contact broad phase (tip_contact_screen.cpp) is exact: every point it
// skips has E <= the law's open_below(), and the element gives bit-identical
// forces, Jacobians (dense and sparse), histories, contact states and step hints
// with it and without it (TipContactParams::broad_phase = false), at random states in
// and out of contact, with dynamic blades, lean, hade, a ring with axial DOFs, a
// casing centre node, localised and global profiles.
#include <doctest/doctest.h>

#include <limits>
#include <random>

#include "element_test_support.hpp"
#include "rub/elements/blade_law.hpp"
#include "rub/elements/liner_law.hpp"
#include "tip_contact_fixture.hpp"

using namespace rub;
using namespace rub::testing;

namespace {

std::vector<double> saved(const History* h) {
  std::vector<double> out;
  if (h) h->save(&out);
  return out;
}

struct Tally {
  long points = 0, skipped = 0, touching = 0;
};

// Compares the stage with and without the broad phase at `states` random states
// pushed by `push` clearances and random rotor angles.
void compare(const TipContactParams& prm, const StageSpec& spec, unsigned seed, double push,
             int states, Tally* tally) {
  TipContactParams off = prm;
  off.broad_phase = false;
  const TipContact a(prm), b(off);
  REQUIRE(a.law().open_below() > -std::numeric_limits<double>::infinity());
  const Index n = static_cast<Index>(a.dofs().size());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-10.0, 10.0), scale(0.2, 1.0);
  const auto committed = a.initial_history();
  std::vector<unsigned char> open(size_t(a.contact_points())), ca(open.size()), cb(open.size());
  for (int k = 0; k < states; ++k) {
    StageState st = random_state(a, spec, rng, push * scale(rng));
    // Blades and casing move less than the rotor (the broad phase bounds them by norms).
    const Index rotor = spec.rotor ? (spec.rotor_axial ? 5 : 2) : 0;
    st.q.tail(n - rotor) *= 0.3;
    const Step s = step_at(0.01 * k, angle(rng), 300.0);
    CHECK(b.proved_open(s, st.q, open) == 0);  // off: every point evaluated
    tally->skipped += a.proved_open(s, st.q, open);
    tally->points += a.contact_points();
    for (int i = 0; i < a.contact_points(); ++i) {
      const auto r = a.report(s, st.q, st.v, committed.get(), i);
      tally->touching += r.load.contact;
      if (open[size_t(i)] && (r.kinematics.incursion > a.law().open_below() || r.load.contact)) {
        INFO("point ", i, " proved open has E = ", r.kinematics.incursion);
        CHECK(r.kinematics.incursion <= a.law().open_below());
        CHECK(!r.load.contact);
      }
    }
    Eigen::VectorXd fa(n), fb(n);
    Eigen::MatrixXd qa(n, n), va(n, n), qb(n, n), vb(n, n);
    Mat rqa(qa), rva(va), rqb(qb), rvb(vb);
    auto ta = committed ? committed->clone() : nullptr;
    auto tb = committed ? committed->clone() : nullptr;
    REQUIRE(a.evaluate(s, st.q, st.v, committed.get(), fa, &rqa, &rva, ta.get()) == Status::ok);
    REQUIRE(b.evaluate(s, st.q, st.v, committed.get(), fb, &rqb, &rvb, tb.get()) == Status::ok);
    CHECK(fa == fb);
    CHECK(qa == qb);
    CHECK(va == vb);
    CHECK(saved(ta.get()) == saved(tb.get()));
    std::vector<Triplet> sqa, sva, sqb, svb;
    REQUIRE(a.evaluate_sparse(s, st.q, st.v, committed.get(), fa, &sqa, &sva, nullptr) == Status::ok);
    REQUIRE(b.evaluate_sparse(s, st.q, st.v, committed.get(), fb, &sqb, &svb, nullptr) == Status::ok);
    CHECK(fa == fb);
    REQUIRE(sqa.size() == sqb.size());
    REQUIRE(sva.size() == svb.size());
    const auto same = [](const std::vector<Triplet>& x, const std::vector<Triplet>& y) {
      for (size_t j = 0; j < x.size(); ++j)
        if (x[j].row() != y[j].row() || x[j].col() != y[j].col() || x[j].value() != y[j].value())
          return false;
      return true;
    };
    CHECK(same(sqa, sqb));
    CHECK(same(sva, svb));
    a.contact_states(s, st.q, st.v, committed.get(), ca);
    b.contact_states(s, st.q, st.v, committed.get(), cb);
    CHECK(ca == cb);
    CHECK(a.step_hint(s, st.q, st.v, committed.get()) == b.step_hint(s, st.q, st.v, committed.get()));
  }
}

void compare_all(const TipContactParams& prm, const StageSpec& spec, unsigned seed) {
  Tally t;
  for (double push : {0.3, 0.8, 1.0, 1.3, 3.0}) compare(prm, spec, seed++, push, 30, &t);
  INFO(t.skipped, " of ", t.points, " points skipped, ", t.touching, " touching");
  CHECK(t.touching > 0);                     // the contact path is compared
  CHECK(t.skipped > t.points / 10);          // the broad phase works ...
  CHECK(t.skipped < t.points - t.touching);  // ... and never skips everything open
}

}  // namespace

TEST_CASE("broad phase: dynamic blades, lean, hade, a ring with axial DOFs, an ovality") {
  StageSpec spec;
  spec.blades = 12;
  compare_all(stage_params(spec), spec, 1);
}

TEST_CASE("broad phase: localised profiles (high spot, segment, ramp) on a rigid casing") {
  StageSpec spec;
  spec.blades = 24;
  spec.ring_nodes = 0;
  spec.profile = false;
  spec.lean = -0.3;
  TipContactParams prm = stage_params(spec);
  prm.profiles = {{.kind = ProfileKind::high_spot, .angle = 1.0, .width = 0.4, .height = 1.5e-4},
                  {.kind = ProfileKind::segment, .angle = -2.0, .width = 0.2, .height = 1e-4,
                   .taper = 0.05, .angular_speed = 3.0},
                  {.kind = ProfileKind::ramp, .angle = 3.0, .width = 0.3, .height = 2e-4, .fall = 0.1,
                   .rate = 1e-3, .has_rate = true, .start = 0.1}};
  compare_all(prm, spec, 20);
}

TEST_CASE("broad phase: a casing centre node, virtual blades, an offset profile") {
  StageSpec spec;
  spec.blades = 16;
  spec.tip_nodes = 0;
  spec.ring_nodes = 0;
  spec.centre = true;
  spec.hade = -0.2;
  spec.profile = false;
  TipContactParams prm = stage_params(spec);
  prm.profiles = {{.kind = ProfileKind::offset, .dx = 2e-5, .dy = -1e-5, .vx = 1e-4}};
  compare_all(prm, spec, 40);
}

TEST_CASE("broad phase: the blade law without a liner, its history bit-identical") {
  StageSpec spec;
  spec.blades = 12;
  TipContactParams prm = stage_params(spec);
  prm.law = std::make_shared<LinerLaw>(LinerLawParams{
      .blade = std::make_shared<LinearPenaltyLaw>(1e6), .blades = 12, .points = 3,
      .friction = 0.2});
  CHECK(prm.law->open_below() == 0.0);
  compare_all(prm, spec, 60);
}
