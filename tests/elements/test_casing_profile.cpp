// Casing profiles: the advancing segment with C1 tapers (PHYSICS.md section 6),
// the slope d reduction / d phi of every kind against central differences, bad
// tapers.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "rub/elements/casing_profile.hpp"

#include "input_error_of.hpp"
#include "map_params.hpp"
#include "rub/elements/element_declaration.hpp"
#include "rub/model/error.hpp"

using namespace rub;

namespace {

CasingProfileParams segment(double taper) {
  CasingProfileParams s;
  s.kind = ProfileKind::segment;
  s.angle = 1.0;
  s.width = 0.6;
  s.taper = taper;
  s.has_rate = true;
  s.rate = 2e-3;
  s.start = 0.1;
  s.height = 1e-3;  // stops advancing at t1 = 0.6 s
  s.where = "[element 2] profiles[1]";
  return s;
}

}  // namespace

TEST_CASE(
    "advancing segment: v_adv clamp(t - t0, 0, t1 - t0) on the flat part, C1 tapers to 0 at the "
    "edges") {
  const CasingProfile p({segment(0.05)});
  CHECK(p.reduction(1.0, 0.05) == 0.0);
  CHECK(p.reduction(1.0, 0.35) == doctest::Approx(2e-3 * 0.25).epsilon(1e-14));
  CHECK(p.reduction(1.0, 0.9) == doctest::Approx(1e-3).epsilon(1e-14));
  // Flat to |dphi| = 0.25, tapered to 0 at 0.3; S(1/2) = 1/2 in the middle of the taper.
  CHECK(p.reduction(1.0 + 0.25, 0.35) == doctest::Approx(5e-4).epsilon(1e-12));
  CHECK(p.reduction(1.0 - 0.275, 0.35) == doctest::Approx(2.5e-4).epsilon(1e-12));
  CHECK(p.reduction(1.0 + 0.3, 0.35) == doctest::Approx(0.0).scale(1e-15));
  CHECK(p.reduction(1.0 + 0.31, 0.35) == 0.0);
  // C1: the slope vanishes at both ends of the taper.
  double s = 1.0;
  p.reduction(1.0 + 0.25 + 1e-12, 0.35, &s);
  CHECK(std::abs(s) < 1e-10);
  p.reduction(1.0 - 0.3 + 1e-12, 0.35, &s);
  CHECK(std::abs(s) < 1e-10);
  // A sharp segment keeps today's behaviour.
  const CasingProfile sharp({segment(0.0)});
  CHECK(sharp.reduction(1.0 + 0.3, 0.35) == doctest::Approx(5e-4));
  CHECK(sharp.reduction(1.0 + 0.3001, 0.35) == 0.0);
}

TEST_CASE(
    "slopes of every profile kind agree with central differences (tapered segment, moving spot)") {
  std::vector<CasingProfileParams> kinds = {
      {.kind = ProfileKind::high_spot, .angle = 1.0, .width = 0.6, .height = 2e-4},
      {.kind = ProfileKind::ramp, .angle = -0.5, .width = 0.4, .height = 3e-4, .fall = 0.2},
      {.kind = ProfileKind::segment, .angle = 2.0, .width = 0.5, .height = 1e-4},
      {.kind = ProfileKind::segment, .angle = 2.0, .width = 0.5, .height = 1e-4, .taper = 0.1},
      {.kind = ProfileKind::ovality, .angle = 0.3, .height = 5e-5, .lobes = 3},
      {.kind = ProfileKind::offset, .dx = 1e-4, .dy = -2e-4, .vx = 1e-3, .vy = 2e-3},
  };
  kinds[0].angular_speed = 3.0;                    // a moving spot
  kinds[3].has_rate = true, kinds[3].rate = 1e-3;  // an advancing tapered segment
  for (const auto& k : kinds) {
    const CasingProfile one({k});
    for (double phi = -7.0; phi < 7.0; phi += 0.0137) {
      const double t = 0.01;
      double slope = 0.0;
      const double value = one.reduction(phi, t, &slope);
      CHECK(value == one.reduction(phi, t));
      const double h = 1e-7;
      const double fd = (one.reduction(phi + h, t) - one.reduction(phi - h, t)) / (2 * h);
      // Away from kinks (within h of one, the difference quotient straddles two pieces).
      if (std::abs(one.reduction(phi + h, t) - 2 * value + one.reduction(phi - h, t)) <
          1e-12 * 3e-4)
        CHECK(slope == doctest::Approx(fd).epsilon(1e-5).scale(1e-4));
    }
  }
  // The sum of several profiles has the sum of the slopes.
  const CasingProfile all(kinds);
  double s_all = 0.0, s_sum = 0.0;
  all.reduction(1.1, 0.0, &s_all);
  for (const auto& k : kinds) {
    double s = 0.0;
    CasingProfile({k}).reduction(1.1, 0.0, &s);
    s_sum += s;
  }
  CHECK(s_all == doctest::Approx(s_sum));
}

TEST_CASE("a taper wider than half the segment, or on another kind, is an error naming the key") {
  CasingProfileParams s = segment(0.31);
  try {
    CasingProfile{{s}};
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("[element 2] profiles[1] taper = 0.31") != std::string::npos);
  }
  CasingProfileParams h;
  h.kind = ProfileKind::high_spot, h.width = 0.5, h.height = 1e-4, h.taper = 0.1;
  CHECK_THROWS_AS(CasingProfile{{h}}, InputError);
}

TEST_CASE("the profile table reads taper for a segment and names it in errors") {
  rub::testing::MapParams t("[element 2] profiles[1]");
  t.set("kind", "segment").set("angle", 1.0).set("width", 0.6).set("height", 1e-4).set("taper", 0.1);
  const CasingProfileParams s = read_casing_profile(DeclaredParams(t, casing_profile_declaration()));
  CHECK(s.taper == 0.1);
  CHECK(CasingProfile({s}).reduction(1.25, 0.0) == doctest::Approx(0.5e-4));
  t.set("taper", 0.4);
  const std::string m = rub::testing::input_error_of(
      [&] { read_casing_profile(DeclaredParams(t, casing_profile_declaration())); });
  CHECK(m.find("[element 2] profiles[1] taper = 0.4: must be <= width/2") != std::string::npos);
}
