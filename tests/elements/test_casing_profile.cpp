// Casing clearance profiles: the slope d reduction / d phi the tip-contact
// element needs for its exact Jacobians (the values are tested through the
// elements that use them).
#include "rub/elements/casing_profile.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace rub;

TEST_CASE("casing profile slopes agree with central differences on every kind") {
  std::vector<CasingProfileParams> kinds = {
      {.kind = ProfileKind::high_spot, .angle = 1.0, .width = 0.6, .height = 2e-4},
      {.kind = ProfileKind::ramp, .angle = -0.5, .width = 0.4, .height = 3e-4, .fall = 0.2},
      {.kind = ProfileKind::segment, .angle = 2.0, .width = 0.5, .height = 1e-4},
      {.kind = ProfileKind::ovality, .angle = 0.3, .height = 5e-5, .lobes = 3},
      {.kind = ProfileKind::offset, .dx = 1e-4, .dy = -2e-4, .vx = 1e-3, .vy = 2e-3},
  };
  kinds[0].angular_speed = 3.0;  // a moving spot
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
      if (std::abs(one.reduction(phi + h, t) - 2 * value + one.reduction(phi - h, t)) < 1e-12 * 3e-4)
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
