// Blade radial laws: the linear penalty and the Fig 3 law with plasticity
// (PHYSICS.md sections 1 and 8): virgin loading, unloading to the plastic set,
// reloading onto the loading curve at the peak, the three-partial-unload cycle,
// p monotone and a function of the largest e only, the square-law speed blend,
// exact tangents, build checks naming file, line and key.
#include <doctest/doctest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "input_error_of.hpp"
#include "rub/elements/blade_law.hpp"
#include "scratch.hpp"

using namespace rub;
using rub::testing::input_error_of;

namespace {

// A loading curve that yields and falls a little beyond 4e-4 m, and a stiffer unloading curve.
CurveTable loading_table(double scale = 1.0) {
  return inline_curve_table(
      {0.0, 1e-4, 2e-4, 3e-4, 4e-4, 5e-4},
      {0.0, 1000.0 * scale, 1800.0 * scale, 2200.0 * scale, 2300.0 * scale, 2250.0 * scale},
      "[element 1] loading");
}
CurveTable unloading_table(double scale = 1.0) {
  return inline_curve_table({0.0, 0.5e-4, 1e-4, 1.5e-4},
                            {0.0, 1000.0 * scale, 2000.0 * scale, 3000.0 * scale},
                            "[element 1] unloading");
}

PlasticRadialLaw fig3_law() {
  PlasticRadialLawParams p;
  p.loading = loading_table();
  p.unloading = unloading_table();
  return PlasticRadialLaw(p);
}

// Drives the law along a path of compressions, committing after each point.
struct Driven {
  std::vector<double> load;
  BladeLawState state;
};
Driven drive(const RadialLaw& law, const std::vector<double>& path, double omega = 0.0) {
  Driven d;
  for (double e : path) {
    d.load.push_back(law.load(e, omega, d.state, nullptr));
    d.state = law.advance(e, omega, d.state);
  }
  return d;
}

std::vector<double> ramp(double from, double to, int n) {
  std::vector<double> out;
  for (int i = 1; i <= n; ++i) out.push_back(from + (to - from) * i / n);
  return out;
}

}  // namespace

TEST_CASE("linear penalty: P = k max(0, e), no history") {
  const LinearPenaltyLaw law(2e7);
  BladeLawState s;
  double k = -1.0;
  CHECK(law.load(-1e-5, 0.0, s, &k) == 0.0);
  CHECK(k == 0.0);
  CHECK(law.load(3e-5, 0.0, s, &k) == doctest::Approx(600.0));
  CHECK(k == 2e7);
  CHECK(law.advance(3e-5, 0.0, s).plastic == 0.0);
  CHECK_FALSE(law.has_history());
  CHECK(input_error_of([] { LinearPenaltyLaw(0.0, "[element 2] blade"); }).find("stiffness") !=
        std::string::npos);
}

TEST_CASE(
    "Fig 3: virgin loading follows L; unloading leaves the plastic set e_peak - U^-1(L(e_peak))") {
  const PlasticRadialLaw law = fig3_law();
  const MonotoneSpline L(loading_table()), U(unloading_table(), Monotonicity::increasing);
  const Driven up = drive(law, ramp(0.0, 3.2e-4, 64));
  for (int i = 0; i < 64; ++i)
    CHECK(up.load[static_cast<std::size_t>(i)] ==
          doctest::Approx(L.value(3.2e-4 * (i + 1) / 64)).epsilon(1e-13));
  const double p = 3.2e-4 - U.inverse(L.value(3.2e-4));
  CHECK(up.state.plastic == doctest::Approx(p).epsilon(1e-12));
  CHECK(up.state.peak == 3.2e-4);
  CHECK(p > 0.0);
  // Unload: zero load at and below p, the re-datumed unload curve above it.
  BladeLawState s = up.state;
  CHECK(law.load(p, 0.0, s, nullptr) == 0.0);
  CHECK(law.load(p - 1e-6, 0.0, s, nullptr) == 0.0);
  const double e = p + 0.6 * (3.2e-4 - p);
  CHECK(law.load(e, 0.0, s, nullptr) == doctest::Approx(U.value(e - p)).epsilon(1e-13));
  // Reloading rejoins L exactly at e_peak.
  CHECK(law.load(3.2e-4, 0.0, s, nullptr) == doctest::Approx(L.value(3.2e-4)).epsilon(1e-12));
  CHECK(law.load(3.3e-4, 0.0, s, nullptr) == doctest::Approx(L.value(3.3e-4)).epsilon(1e-13));
  // Staying on the unload curve keeps the state.
  const BladeLawState kept = law.advance(e, 0.0, s);
  CHECK(kept.plastic == s.plastic);
  CHECK(kept.peak == s.peak);
}

TEST_CASE("Fig 3 cycle with three partial unloads: each leg on the expected curve, p steps up") {
  const PlasticRadialLaw law = fig3_law();
  const MonotoneSpline L(loading_table()), U(unloading_table(), Monotonicity::increasing);
  // Peaks 1.5e-4, 2.5e-4, 3.5e-4 (each followed by a partial unload that stays
  // loaded), then a last load to 4.5e-4 past the falling part and a full unload.
  const double peaks[] = {1.5e-4, 2.5e-4, 3.5e-4, 4.5e-4};
  const double troughs[] = {1.2e-4, 1.9e-4, 3.0e-4, 0.0};
  BladeLawState s;
  double e_prev = 0.0, p_prev = 0.0;
  for (int leg = 0; leg < 4; ++leg) {
    // Loading: on L past the previous peak, on the current unload curve below it.
    for (double e : ramp(e_prev, peaks[leg], 40)) {
      const double P = law.load(e, 0.0, s, nullptr);
      const double expected = e > s.peak ? L.value(e) : std::max(0.0, U.value(e - s.plastic));
      CHECK(P == doctest::Approx(expected).epsilon(1e-12).scale(1e-9));
      s = law.advance(e, 0.0, s);
    }
    const double p = peaks[leg] - U.inverse(L.value(peaks[leg]));
    CHECK(s.plastic == doctest::Approx(p).epsilon(1e-12));
    CHECK(s.plastic > p_prev);  // the plastic set never decreases, grows with each new peak
    p_prev = s.plastic;
    // Partial unload: on U(e - p), p unchanged.
    for (double e : ramp(peaks[leg], troughs[leg], 40)) {
      const double P = law.load(e, 0.0, s, nullptr);
      CHECK(P == doctest::Approx(std::max(0.0, U.value(e - p))).epsilon(1e-12).scale(1e-9));
      s = law.advance(e, 0.0, s);
      CHECK(s.plastic == p_prev);
    }
    if (leg < 3) CHECK(law.load(troughs[leg], 0.0, s, nullptr) > 0.0);  // partial: still loaded
    e_prev = troughs[leg];
  }
  CHECK(law.load(0.0, 0.0, s, nullptr) == 0.0);
  CHECK(s.peak == 4.5e-4);
}

TEST_CASE("p depends only on the largest compression, not on the path to it") {
  const PlasticRadialLaw law = fig3_law();
  const Driven direct = drive(law, ramp(0.0, 2.7e-4, 30));
  std::vector<double> wandering = ramp(0.0, 1.0e-4, 10);
  for (double e : ramp(1.0e-4, 0.2e-4, 7)) wandering.push_back(e);
  for (double e : ramp(0.2e-4, 2.0e-4, 9)) wandering.push_back(e);
  for (double e : ramp(2.0e-4, 1.1e-4, 5)) wandering.push_back(e);
  for (double e : ramp(1.1e-4, 2.7e-4, 13)) wandering.push_back(e);
  const Driven other = drive(law, wandering);
  CHECK(other.state.plastic == doctest::Approx(direct.state.plastic).epsilon(1e-13));
  CHECK(other.state.peak == direct.state.peak);
}

TEST_CASE("tangents equal central differences off the kinks") {
  const PlasticRadialLaw law = fig3_law();
  BladeLawState s = drive(law, ramp(0.0, 3.0e-4, 30)).state;
  for (double e : {0.5e-4, 1.0e-4 + 3e-6, 2.0e-4, 2.9e-4, 3.4e-4, 4.6e-4, 5.5e-4}) {
    if (std::abs(e - s.peak) < 2e-6 || std::abs(e - s.plastic) < 2e-6) continue;
    double k = 0.0;
    law.load(e, 0.0, s, &k);
    const double h = 1e-9;
    const double fd =
        (law.load(e + h, 0.0, s, nullptr) - law.load(e - h, 0.0, s, nullptr)) / (2 * h);
    CHECK(k == doctest::Approx(fd).epsilon(1e-6).scale(1.0));
  }
}

TEST_CASE("speed blend by the square law recovers both bounding pairs; p is kept when W moves") {
  PlasticRadialLawParams p;
  p.loading = loading_table(1.0);
  p.unloading = unloading_table(1.0);
  p.loading_high = loading_table(1.5);
  p.unloading_high = unloading_table(1.5);
  p.omega_0 = 100.0;
  p.omega_1 = 300.0;
  const PlasticRadialLaw law(p);
  const MonotoneSpline L0(loading_table(1.0)), L1(loading_table(1.5));
  const BladeLawState virgin;
  for (double e : {0.7e-4, 2.2e-4}) {
    CHECK(law.load(e, 100.0, virgin, nullptr) == doctest::Approx(L0.value(e)).epsilon(1e-14));
    CHECK(law.load(e, 300.0, virgin, nullptr) == doctest::Approx(L1.value(e)).epsilon(1e-14));
    CHECK(law.load(e, 50.0, virgin, nullptr) == doctest::Approx(L0.value(e)).epsilon(1e-14));
    const double w = 200.0, s = (w * w - 1e4) / (9e4 - 1e4);
    CHECK(law.load(e, w, virgin, nullptr) ==
          doctest::Approx((1 - s) * L0.value(e) + s * L1.value(e)).epsilon(1e-14));
  }
  // Plasticity at 200 rad/s: the blended unload curve meets the blended loading curve at the peak.
  const double w = 200.0;
  BladeLawState st = drive(law, ramp(0.0, 2.5e-4, 25), w).state;
  CHECK(law.unloading(2.5e-4 - st.plastic, w) ==
        doctest::Approx(law.loading(2.5e-4, w)).epsilon(1e-12));
  // The speed changes: p stays; the load stays continuous in e at the peak (min form).
  const double p_before = st.plastic;
  st = law.advance(2.0e-4, 300.0, st);
  CHECK(st.plastic == p_before);
  const double below = law.load(2.5e-4 - 1e-12, 300.0, st, nullptr);
  const double above = law.load(2.5e-4 + 1e-12, 300.0, st, nullptr);
  CHECK(std::abs(above - below) < 1e-3);
}

TEST_CASE("build checks name the table, the line and the key") {
  // Unloading softer than loading at equal load.
  {
    PlasticRadialLawParams p;
    p.loading = loading_table();
    p.unloading =
        inline_curve_table({0.0, 2e-4, 4e-4}, {0.0, 1500.0, 3000.0}, "[element 5] unloading");
    const std::string m = input_error_of([&] { PlasticRadialLaw{p}; });
    CHECK(m.find("[element 5] unloading") != std::string::npos);
    CHECK(m.find("softer") != std::string::npos);
  }
  // Unloading that does not reach the largest load, from a CSV file: file and line.
  {
    const auto path =
        rub::test::process_dir("rub_test_blade_law_") / "short_unload.csv";
    std::ofstream(path) << "s, P\n0, 0\n0.5e-4, 1000\n1e-4, 2000\n";
    PlasticRadialLawParams p;
    p.loading = loading_table();
    p.unloading = read_curve_table(path, "[element 5] unloading");
    const std::string m = input_error_of([&] { PlasticRadialLaw{p}; });
    CHECK(m.find(path.string() + ":4:") != std::string::npos);
    CHECK(m.find("largest load") != std::string::npos);
    std::filesystem::remove(path);
  }
  // Not starting at the origin; decreasing unloading; negative loads.
  {
    PlasticRadialLawParams p;
    p.loading = inline_curve_table({1e-5, 1e-4}, {0.0, 100.0}, "[element 5] loading");
    p.unloading = unloading_table();
    CHECK(input_error_of([&] { PlasticRadialLaw{p}; }).find("start at (0, 0)") !=
          std::string::npos);
    p.loading = loading_table();
    p.unloading =
        inline_curve_table({0.0, 1e-4, 2e-4}, {0.0, 3000.0, 2900.0}, "[element 5] unloading");
    CHECK(input_error_of([&] { PlasticRadialLaw{p}; }).find("(row 3)") != std::string::npos);
  }
  // Two speeds: both curves and omega_1 > omega_0.
  {
    PlasticRadialLawParams p;
    p.loading = loading_table();
    p.unloading = unloading_table();
    p.loading_high = loading_table(1.2);
    CHECK(input_error_of([&] { PlasticRadialLaw{p}; }).find("both") != std::string::npos);
    p.unloading_high = unloading_table(1.2);
    p.omega_0 = 200.0;
    p.omega_1 = 100.0;
    CHECK(input_error_of([&] { PlasticRadialLaw{p}; }).find("omega_1") != std::string::npos);
  }
}
