// Monotone C1 spline tables: PCHIP values and slopes, shape preservation,
// inverse, straight continuation, CSV and inline sources, errors naming the file,
// the line and the key.
#include <doctest/doctest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "input_error_of.hpp"
#include "rub/elements/spline_table.hpp"
#include "scratch.hpp"

using namespace rub;
using rub::testing::input_error_of;

namespace {

std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const auto path =
      rub::test::process_dir("rub_test_spline_") / name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("PCHIP: through the rows, hand-computed interior value, slopes by central differences") {
  // x = 0, 1, 2; y = 0, 1, 3: secants 1, 2; interior slope (w1 + w2)/(w1/1 + w2/2) = 4/3,
  // end slopes (3 * 1 - 2)/2 = 0.5 and (3 * 2 - 1)/2 = 2.5 (Fritsch-Butland, as scipy).
  const MonotoneSpline s({0.0, 1.0, 2.0}, {0.0, 1.0, 3.0});
  CHECK(s.slopes()[0] == doctest::Approx(0.5).epsilon(1e-15));
  CHECK(s.slopes()[1] == doctest::Approx(4.0 / 3.0).epsilon(1e-15));
  CHECK(s.slopes()[2] == doctest::Approx(2.5).epsilon(1e-15));
  for (int i = 0; i < 3; ++i) CHECK(s.value(s.x()[i]) == doctest::Approx(s.y()[i]).epsilon(1e-15));
  // Hermite at t = 1/2 of [0, 1]: y = 0.125 * 0.5 + 0.5 * 1 - 0.125 * 4/3.
  CHECK(s.value(0.5) == doctest::Approx(0.0625 + 0.5 - 1.0 / 6.0).epsilon(1e-15));
  for (double x : {-0.5, 0.1, 0.5, 0.999, 1.0, 1.3, 1.999, 2.7}) {
    double d = 0.0;
    s.value(x, &d);
    const double h = 1e-7;  // at a row the second derivative jumps: O(h) there
    CHECK(d == doctest::Approx((s.value(x + h) - s.value(x - h)) / (2 * h)).epsilon(1e-6));
  }
}

TEST_CASE("PCHIP: C1 at the rows, straight continuation beyond the ends") {
  const MonotoneSpline s({0.0, 0.3, 1.0, 1.2, 2.5}, {0.0, 2.0, 2.5, 4.0, 4.1});
  for (std::size_t i = 1; i + 1 < s.rows(); ++i) {
    const double x = s.x()[i], h = 1e-9;
    double dl = 0.0, dr = 0.0;
    const double yl = s.value(x - h, &dl), yr = s.value(x + h, &dr);
    CHECK(std::abs(yl - yr) < 1e-7);
    CHECK(dl == doctest::Approx(dr).epsilon(1e-6));
  }
  double d0 = 0.0, d1 = 0.0;
  s.value(0.0, &d0);
  s.value(2.5, &d1);
  CHECK(s.value(-1.0) == doctest::Approx(-d0).epsilon(1e-14));
  CHECK(s.value(3.5) == doctest::Approx(4.1 + d1).epsilon(1e-14));
}

TEST_CASE("PCHIP preserves shape: monotone where the data are, no overshoot at a peak") {
  const MonotoneSpline up({0.0, 1.0, 1.1, 3.0, 3.05, 6.0}, {0.0, 0.0, 5.0, 5.2, 9.0, 9.0});
  double prev = up.value(0.0);
  for (int i = 1; i <= 6000; ++i) {
    const double y = up.value(6.0 * i / 6000);
    CHECK(y >= prev - 1e-14);
    prev = y;
  }
  // A loading curve that falls beyond yield: the peak row stays the maximum.
  const MonotoneSpline peak({0.0, 1.0, 2.0, 3.0, 4.0}, {0.0, 1.0, 1.6, 1.5, 1.2});
  for (int i = 0; i <= 4000; ++i) CHECK(peak.value(4.0 * i / 4000) <= 1.6 + 1e-15);
  CHECK(peak.y_max() == 1.6);
}

TEST_CASE("inverse of an increasing spline: value(inverse(y)) = y, slopes reciprocal") {
  const MonotoneSpline s({0.0, 1e-4, 2e-4, 4e-4}, {0.0, 1500.0, 2600.0, 3000.0},
                         Monotonicity::increasing);
  for (double y : {-100.0, 0.0, 1.0, 1499.0, 1500.0, 2000.0, 2999.0, 3000.0, 4000.0}) {
    double dx = 0.0, dy = 0.0;
    const double x = s.inverse(y, &dx);
    CHECK(s.value(x, &dy) == doctest::Approx(y).epsilon(1e-14).scale(1.0));
    CHECK(dx * dy == doctest::Approx(1.0).epsilon(1e-12));
  }
  // A flat end slope of an increasing table is replaced by the end secant.
  const MonotoneSpline flat({0.0, 1.0, 2.0}, {0.0, 1.0, 1.001}, Monotonicity::increasing);
  CHECK(flat.slopes()[2] > 0.0);
  CHECK(flat.value(flat.inverse(5.0)) == doctest::Approx(5.0).epsilon(1e-13));
}

TEST_CASE("CSV tables: header, comments, the file line of each row") {
  const auto path = write_file("curve.csv",
                               "# blade loading curve\n"
                               "deflection_m, load_N\n"
                               "0, 0\n"
                               "\n"
                               "1e-4, 1000   # elastic\n"
                               "2e-4, 1800\n");
  const CurveTable t = read_curve_table(path, "[element 2] loading");
  REQUIRE(t.x.size() == 3);
  CHECK(t.source.lines == std::vector<long>{3, 5, 6});
  CHECK(MonotoneSpline(t, Monotonicity::increasing).value(2e-4) == doctest::Approx(1800.0));
  std::filesystem::remove(path);
}

TEST_CASE("errors name the file, the line and the key") {
  const auto path = write_file("bad_curve.csv", "0, 0\n1, 2\n2, 1.5\n");
  const CurveTable t = read_curve_table(path, "[element 4] unloading");
  const std::string msg = input_error_of([&] { MonotoneSpline(t, Monotonicity::increasing); });
  CHECK(msg.find(path.string() + ":3:") != std::string::npos);
  CHECK(msg.find("[element 4] unloading") != std::string::npos);
  CHECK(msg.find("increase strictly") != std::string::npos);
  CHECK(input_error_of([&] { MonotoneSpline(t, Monotonicity::any); }) == "<no error>");
  std::filesystem::remove(path);

  const auto bad_x = write_file("bad_x.csv", "0, 0\n1, 2\n1, 3\n");
  const std::string mx = input_error_of([&] { read_curve_table(bad_x, "[element 4] loading"); });
  CHECK(mx.find(":3:") != std::string::npos);
  CHECK(mx.find("[element 4] loading") != std::string::npos);
  std::filesystem::remove(bad_x);

  const CurveTable inl =
      inline_curve_table({0.0, 1.0, 2.0}, {0.0, 1.0, 1.0}, "[element 1] cut_law");
  const std::string mi = input_error_of([&] { MonotoneSpline(inl, Monotonicity::increasing); });
  CHECK(mi.find("[element 1] cut_law (row 3)") != std::string::npos);
  CHECK(input_error_of([&] { MonotoneSpline(inl, Monotonicity::non_decreasing); }) == "<no error>");
  CHECK(input_error_of([] {
          inline_curve_table({0.0, 1.0}, {0.0}, "k");
        }).find("same number") != std::string::npos);
  CHECK(input_error_of([] {
          inline_curve_table({0.0, 0.0}, {0.0, 1.0}, "k");
        }).find("k (row 2)") != std::string::npos);
}

TEST_CASE("solve_increasing: converges on kinks and to the ulp") {
  // A piecewise-linear function with a kink at 1 (Newton alone can cycle on such).
  const auto f = [](double x, double* d) {
    *d = x < 1.0 ? 1.0 : 100.0;
    return x < 1.0 ? x : 1.0 + 100.0 * (x - 1.0);
  };
  double root = 0.0;
  REQUIRE(solve_increasing(f, 3.0, 0.0, 10.0, &root));
  CHECK(root == doctest::Approx(1.02).epsilon(1e-15));
  REQUIRE(solve_increasing(f, 0.5, 0.0, 10.0, &root));
  CHECK(root == doctest::Approx(0.5).epsilon(1e-15));
  const auto cube = [](double x, double* d) {
    *d = 3 * x * x;
    return x * x * x;
  };
  REQUIRE(solve_increasing(cube, 2.0, 0.0, 2.0, &root));
  CHECK(root == doctest::Approx(std::cbrt(2.0)).epsilon(1e-15));
}
