// The cut law and the eq 8 load balance (PHYSICS.md section 2): regimes, the
// residual, the series stiffness in closed form, continuity between regimes, the
// IFT partials against central differences in every regime, the hard-liner
// limit, the uniqueness check for a falling blade curve, bad cut tables.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "input_error_of.hpp"
#include "rub/elements/load_balance.hpp"

using namespace rub;
using rub::testing::input_error_of;

namespace {

// A curved cut law from a table: threshold 200 N, then a stiffening liner.
CutLaw curved_cut() {
  return CutLaw(inline_curve_table({200.0, 400.0, 800.0, 1600.0, 3200.0},
                                   {0.0, 20e-6, 50e-6, 90e-6, 140e-6}, "[element 1] cut_law"));
}

PlasticRadialLaw fig3_law() {
  PlasticRadialLawParams p;
  p.loading = inline_curve_table({0.0, 1e-4, 2e-4, 3e-4, 4e-4},
                                 {0.0, 1000.0, 1800.0, 2200.0, 2300.0}, "loading");
  p.unloading = inline_curve_table({0.0, 1e-4, 2e-4}, {0.0, 2000.0, 4000.0}, "unloading");
  return PlasticRadialLaw(p);
}

LoadBalance solve(const RadialLaw& law, const BladeLawState& s, const CutLaw& cut, double E,
                  double d) {
  LoadBalance b;
  REQUIRE(solve_load_balance(law, s, 0.0, cut, E, d, &b) == Status::ok);
  return b;
}

// Central differences of load, cut and erosion load in E and d against the IFT partials.
void check_partials(const RadialLaw& law, const BladeLawState& s, const CutLaw& cut, double E,
                    double d, LinerRegime expected) {
  const LoadBalance b = solve(law, s, cut, E, d);
  CHECK(b.regime == expected);
  const double hE = 1e-9, hd = 1e-9;
  const LoadBalance ep = solve(law, s, cut, E + hE, d), em = solve(law, s, cut, E - hE, d);
  const LoadBalance dp = solve(law, s, cut, E, d + hd), dm = solve(law, s, cut, E, d - hd);
  REQUIRE(ep.regime == expected);
  REQUIRE(em.regime == expected);
  REQUIRE(dp.regime == expected);
  REQUIRE(dm.regime == expected);
  const auto close = [](double analytic, double fd, double scale) {
    return std::abs(analytic - fd) <= 1e-5 * std::max(std::abs(analytic), scale);
  };
  const double ks = 1e6, cs = 1e-3;  // scales of N/m and of m/m
  CHECK(close(b.load_E, (ep.load - em.load) / (2 * hE), ks));
  CHECK(close(b.load_d, (dp.load - dm.load) / (2 * hd), ks));
  CHECK(close(b.cut_E, (ep.cut - em.cut) / (2 * hE), cs));
  CHECK(close(b.cut_d, (dp.cut - dm.cut) / (2 * hd), cs));
  CHECK(close(b.erosion_E, (ep.erosion_load - em.erosion_load) / (2 * hE), ks));
  CHECK(close(b.erosion_d, (dp.erosion_load - dm.erosion_load) / (2 * hd), ks));
}

}  // namespace

TEST_CASE("cut law: zero up to the threshold, table rows, inverse; the linear form") {
  const CutLaw cut = curved_cut();
  CHECK(cut.threshold() == 200.0);
  CHECK(cut.depth(100.0) == 0.0);
  CHECK(cut.depth(200.0) == 0.0);
  CHECK(cut.depth(800.0) == doctest::Approx(50e-6).epsilon(1e-14));
  double k = 0.0;
  CHECK(cut.load(50e-6, &k) == doctest::Approx(800.0).epsilon(1e-13));
  double dd = 0.0;
  cut.depth(800.0, &dd);
  CHECK(k * dd == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(cut.load(0.0) == 200.0);
  const CutLaw lin = CutLaw::linear(50.0, 1e7);
  CHECK(lin.depth(1050.0) == doctest::Approx(1e-4).epsilon(1e-14));
  CHECK(lin.load(3e-4) == doctest::Approx(3050.0).epsilon(1e-14));
  CHECK(CutLaw().hard());
}

TEST_CASE("cut law tables that cannot be inverted are errors naming the key and row") {
  CHECK(input_error_of([] {
          CutLaw(inline_curve_table({0.0, 100.0, 200.0}, {0.0, 1e-5, 1e-5}, "[element 2] cut_law"));
        }).find("[element 2] cut_law (row 3)") != std::string::npos);
  CHECK(input_error_of([] {
          CutLaw(inline_curve_table({10.0, 100.0}, {1e-6, 1e-5}, "[element 2] cut_law"));
        }).find("cut depth 0") != std::string::npos);
  CHECK(input_error_of([] { CutLaw::linear(-1.0, 1e6, "[element 2]"); }).find("threshold") !=
        std::string::npos);
}

TEST_CASE("regimes and the residual e + delta = E, delta = D(P)") {
  const LinearPenaltyLaw blade(2e7);
  const CutLaw cut = curved_cut();
  const BladeLawState s;
  const double d = 100e-6;
  CHECK(solve(blade, s, cut, -1e-6, d).regime == LinerRegime::open);
  // Threshold: 200 N at 10 um of blade compression.
  const LoadBalance th = solve(blade, s, cut, 8e-6, d);
  CHECK(th.regime == LinerRegime::threshold);
  CHECK(th.load == doctest::Approx(160.0));
  CHECK(th.cut == 0.0);
  const LoadBalance c = solve(blade, s, cut, 60e-6, d);
  REQUIRE(c.regime == LinerRegime::cutting);
  CHECK(c.compression + c.cut == doctest::Approx(60e-6).epsilon(1e-15));
  CHECK(c.cut == doctest::Approx(cut.depth(c.load)).epsilon(1e-12));
  CHECK(c.load == doctest::Approx(2e7 * c.compression).epsilon(1e-15));
  // Casing: 150 um of incursion against 100 um of liner.
  const LoadBalance k = solve(blade, s, cut, 200e-6, d);
  REQUIRE(k.regime == LinerRegime::casing);
  CHECK(k.cut == d);
  CHECK(k.load == doctest::Approx(2e7 * 100e-6));
  CHECK(k.erosion_load == doctest::Approx(cut.load(d)).epsilon(1e-13));
}

TEST_CASE("linear blade, linear liner: P in closed form, blade and liner in series") {
  const double kb = 3e7, kl = 1e7, p0 = 150.0;
  const LinearPenaltyLaw blade(kb);
  const CutLaw cut = CutLaw::linear(p0, kl);
  for (double E : {20e-6, 45e-6, 80e-6}) {
    const LoadBalance b = solve(blade, {}, cut, E, 1e-3);
    REQUIRE(b.regime == LinerRegime::cutting);
    // P (1/kb + 1/kl) = E + P0/kl
    CHECK(b.load == doctest::Approx((E + p0 / kl) * kb * kl / (kb + kl)).epsilon(1e-13));
    CHECK(b.load_E == doctest::Approx(kb * kl / (kb + kl)).epsilon(1e-13));
    CHECK(b.cut_E == doctest::Approx(kb / (kb + kl)).epsilon(1e-13));
  }
}

TEST_CASE("continuity at the threshold and at the casing (P = P_d)") {
  const LinearPenaltyLaw blade(2e7);
  const CutLaw cut = curved_cut();
  const double d = 60e-6;
  // Threshold: B(E) = P0 at E = 10 um.
  const LoadBalance a = solve(blade, {}, cut, 10e-6 - 1e-12, d),
                    b = solve(blade, {}, cut, 10e-6 + 1e-12, d);
  CHECK(a.regime == LinerRegime::threshold);
  CHECK(b.regime == LinerRegime::cutting);
  CHECK(std::abs(a.load - b.load) < 1e-3);
  // Casing: E* = d + P_d/kb.
  const double Es = d + cut.load(d) / 2e7;
  const LoadBalance c = solve(blade, {}, cut, Es - 1e-12, d),
                    k = solve(blade, {}, cut, Es + 1e-12, d);
  CHECK(c.regime == LinerRegime::cutting);
  CHECK(k.regime == LinerRegime::casing);
  CHECK(std::abs(c.load - k.load) < 1e-3);
  CHECK(std::abs(c.cut - k.cut) < 1e-10);
  CHECK(std::abs(c.erosion_load - k.erosion_load) < 1e-3);
}

TEST_CASE("IFT partials equal central differences in every regime (linear and Fig 3 blades)") {
  const LinearPenaltyLaw lin(2e7);
  const CutLaw cut = curved_cut();
  const BladeLawState virgin;
  check_partials(lin, virgin, cut, 5e-6, 80e-6, LinerRegime::threshold);
  check_partials(lin, virgin, cut, 40e-6, 80e-6, LinerRegime::cutting);
  check_partials(lin, virgin, cut, 120e-6, 80e-6, LinerRegime::cutting);
  check_partials(lin, virgin, cut, 250e-6, 80e-6, LinerRegime::casing);
  check_partials(lin, virgin, cut, 250e-6, 0.0 + 30e-6, LinerRegime::casing);
  // Fig 3 blade with a plastic set, on its unload curve and on its loading curve.
  const PlasticRadialLaw fig3 = fig3_law();
  BladeLawState s = fig3.advance(2.5e-4, 0.0, virgin);
  REQUIRE(s.plastic > 0.0);
  check_partials(fig3, s, cut, s.plastic + 60e-6, 200e-6, LinerRegime::cutting);
  check_partials(fig3, s, cut, s.plastic + 3e-6, 200e-6, LinerRegime::threshold);
  check_partials(fig3, virgin, cut, 3.2e-4, 40e-6, LinerRegime::casing);
  check_partials(fig3, virgin, cut, 1.1e-4, 400e-6, LinerRegime::cutting);
  // Open: all partials zero.
  const LoadBalance o = solve(fig3, s, cut, s.plastic - 1e-6, 1e-4);
  CHECK(o.regime == LinerRegime::open);
  CHECK(o.load == 0.0);
  CHECK(o.load_E == 0.0);
  CHECK(o.compression == s.plastic);
}

TEST_CASE("limits: a hard liner is the plain snub; zero depth puts the tip on the casing") {
  const LinearPenaltyLaw blade(2e7);
  const LoadBalance h = solve(blade, {}, CutLaw(), 50e-6, 1e-3);
  CHECK(h.regime == LinerRegime::threshold);
  CHECK(h.load == doctest::Approx(1000.0));
  CHECK(h.cut == 0.0);
  CHECK(h.load_E == 2e7);
  const CutLaw cut = curved_cut();
  const LoadBalance z = solve(blade, {}, cut, 50e-6, 0.0);
  CHECK(z.regime == LinerRegime::casing);
  CHECK(z.load == doctest::Approx(1000.0));
  CHECK(z.cut == 0.0);
  CHECK(z.erosion_load == doctest::Approx(cut.threshold()));  // P_L = min(P, D^-1(0))
}

TEST_CASE("a blade curve falling faster than the liner can follow is rejected") {
  PlasticRadialLawParams p;
  p.loading = inline_curve_table({0.0, 1e-4, 2e-4, 3e-4}, {0.0, 2000.0, 2100.0, 100.0}, "loading");
  p.unloading = inline_curve_table({0.0, 1e-4, 2e-4}, {0.0, 3000.0, 6000.0}, "unloading");
  const PlasticRadialLaw steep(p);
  // The fall of ~2e7 N/m beats a soft liner (1/D' = 1e6 N/m), not a stiff one (1e9 N/m).
  CHECK(input_error_of([&] {
          require_unique_balance(steep, CutLaw::linear(0.0, 1e6), "[element 3]");
        }).find("[element 3]") != std::string::npos);
  CHECK(input_error_of([&] {
          require_unique_balance(steep, CutLaw::linear(0.0, 1e9), "[element 3]");
        }) == "<no error>");
  CHECK(input_error_of([&] {
          require_unique_balance(LinearPenaltyLaw(1e7), CutLaw::linear(0.0, 1e3), "x");
        }) == "<no error>");
}
