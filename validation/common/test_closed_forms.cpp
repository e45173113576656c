// The closed forms are themselves checked against independent integrations, so a wrong
// reference cannot make a validation suite pass.
#include <doctest/doctest.h>

#include "closed_forms.hpp"

using namespace rub::validation;

namespace {
// RK4 of the gap oscillator from x = -A, v = 0; returns the time of the next minimum.
double integrate_gap_period(double m, double k, double ks, double g, double A) {
  auto acc = [&](double x) { return -(k * x + (x > g ? ks * (x - g) : 0.0)) / m; };
  double x = -A, v = 0.0, t = 0.0;
  const double h = 1e-6 * 2 * std::numbers::pi / std::sqrt(k / m);
  double v_prev = v;
  bool moved = false;
  while (true) {
    const double k1x = v, k1v = acc(x);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x);
    x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    t += h;
    if (v > 0) moved = true;
    if (moved && v_prev < 0 && v >= 0) return t - h * v / (v - v_prev);  // velocity zero crossing
    v_prev = v;
  }
}
}  // namespace

TEST_CASE("gap oscillator period matches an RK4 integration") {
  const double m = 1.0, k = 1.0, ks = 4.0, g = 1.0;
  for (double A : {0.5, 1.5, 3.0, 10.0}) {
    const double T = gap_oscillator_period(m, k, ks, g, A);
    CHECK(T == doctest::Approx(integrate_gap_period(m, k, ks, g, A)).epsilon(1e-6));
  }
  // Continuous at first contact, and tends to the bilinear limit for large amplitudes.
  CHECK(gap_oscillator_period(m, k, ks, g, g * (1 + 1e-12)) ==
        doctest::Approx(2 * std::numbers::pi).epsilon(1e-5));
  const double bilinear = std::numbers::pi * (1.0 + 1.0 / std::sqrt(5.0));
  CHECK(gap_oscillator_period(m, k, ks, g, 1e6) == doctest::Approx(bilinear).epsilon(1e-5));
}

TEST_CASE("Jeffcott rub radius reduces to the free response when the ring is soft") {
  const double m = 10, c = 50, k = 1e6, me = 1e-3, W = 300;
  const double r_free = jeffcott_free_radius(m, c, k, me, W);
  const auto radii = jeffcott_rub_radii(m, c, k, me, 0.5 * r_free, 1e-9, 0.0, W, 10 * r_free);
  REQUIRE(radii.size() == 1);
  CHECK(radii[0] == doctest::Approx(r_free).epsilon(1e-6));
  // A stiff ring holds the orbit just outside the clearance: N balances the unbalance load.
  const auto stiff = jeffcott_rub_radii(m, c, k, me, 0.5 * r_free, 1e12, 0.1, W, 10 * r_free);
  REQUIRE(!stiff.empty());
  CHECK(stiff[0] > 0.5 * r_free);
  CHECK(stiff[0] < 0.5 * r_free * (1 + 1e-4));
}
