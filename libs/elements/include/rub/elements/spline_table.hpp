#pragma once
// Monotone C1 spline tables (PCHIP) for the curves of the liner issue: the blade
// radial loading and unloading curves of the paper's Fig 3, the liner's cut depth
// against load (eq 8's "characteristic defining the incursion depth as a function
// of load") and anything else given as rows of (x, y).
//
// A CurveTable holds the rows and where they came from (a CSV file with its line
// numbers, or an inline array of the case file), so that a build check can name
// the file, the line and the key of the row it rejects. A MonotoneSpline is the
// piecewise cubic Hermite interpolant with the Fritsch-Carlson/Butland slopes (as
// scipy's PchipInterpolator): C1, through every row, and monotone on every
// interval where the data are (a local extremum of the data stays one; it never
// overshoots). Beyond the first and last rows it continues as a straight line with
// the end slope. For a strictly increasing curve, inverse() solves value(x) = y
// (the blade unload curve U^-1, the cut law D^-1).
//
// Building a spline does the checks; evaluating does not allocate and never throws.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "rub/model/error.hpp"

namespace rub {

// Where the rows of a table came from, for error messages.
struct TableSource {
  std::string file;         // CSV file; empty for an inline array
  std::vector<long> lines;  // the file line of each row (CSV only)
  std::string key;          // "[element 3] loading" (or "case.toml:12:1: [element 3] loading")
  // "file:line: key: what" for a CSV row, "key (row i + 1): what" for an inline row.
  InputError error(std::size_t row, const std::string& what) const;
  // "file: key: what" / "key: what" for the table as a whole.
  InputError error(const std::string& what) const;
};

struct CurveTable {
  std::vector<double> x, y;
  TableSource source;
};

// Reads a two-column CSV table (optional header row, '#' comments, commas or
// whitespace): x strictly increasing, at least two rows. `key` names the case key
// that gave the file. Throws InputError naming the file and the line.
CurveTable read_curve_table(const std::filesystem::path& path, const std::string& key);

// An inline table: x and y of equal length (>= 2), x strictly increasing, all
// finite. Throws InputError naming `key` and the row.
CurveTable inline_curve_table(std::vector<double> x, std::vector<double> y, std::string key);

// What a build requires of the y values.
enum class Monotonicity {
  any,             // no requirement
  non_decreasing,  // y[i+1] >= y[i]
  increasing,      // y[i+1] > y[i]: invertible
};

class MonotoneSpline {
 public:
  MonotoneSpline() = default;
  // Throws InputError (through table.source) when a row violates `require`.
  // For an increasing curve an end slope that the shape rule sets to 0 is replaced
  // by the secant of the end interval, so that the curve and its straight
  // continuation stay strictly increasing (and invertible everywhere).
  explicit MonotoneSpline(const CurveTable& table, Monotonicity require = Monotonicity::any);
  // Rows given in code (tests, curves built from formulas): RUB_DEMAND on bad rows.
  MonotoneSpline(std::vector<double> x, std::vector<double> y,
                 Monotonicity require = Monotonicity::any);

  // y(x), and dy/dx in *slope when slope is non-null.
  double value(double x, double* slope = nullptr) const;
  // For an increasing spline: the x with value(x) = y (any y: the straight ends
  // extend the range), and dx/dy in *slope when non-null.
  double inverse(double y, double* slope = nullptr) const;

  bool empty() const { return x_.empty(); }
  bool increasing() const { return increasing_; }
  std::size_t rows() const { return x_.size(); }
  double x_front() const { return x_.front(); }
  double x_back() const { return x_.back(); }
  double y_front() const { return y_.front(); }
  double y_back() const { return y_.back(); }
  // Largest and smallest y of the curve between the first and last rows (the
  // rows' extremes: PCHIP never overshoots them).
  double y_max() const;
  double y_min() const;
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  const std::vector<double>& slopes() const { return d_; }
  // Index of the row nearest to x (for messages).
  std::size_t nearest_row(double x) const;

 private:
  void build(Monotonicity require);
  std::size_t interval_of(double x) const;  // i with x_[i] <= x < x_[i+1], clamped
  std::vector<double> x_, y_, d_;
  bool increasing_ = false;
};

// Safeguarded Newton for an increasing function on a bracket: the root of
// f(x) = target in [lo, hi] given f(lo) <= target <= f(hi). fd(x, &slope)
// returns f(x) and f'(x). A Newton step that leaves the bracket is replaced by
// bisection, and after 40 iterations only bisection is used (a kink of f can make
// Newton cycle). Converged: f = target, a Newton step below one ulp, or a bracket
// of a few ulps. Returns false when it did not converge in max_iterations or the
// result is not finite (the caller retries or reports); *root is the best estimate.
template <class F>
bool solve_increasing(F&& fd, double target, double lo, double hi, double* root,
                      int max_iterations = 160) {
  constexpr double kEps = 2.220446049250313e-16;
  double x = 0.5 * (lo + hi);
  double slope = 0.0;
  double fx = fd(x, &slope) - target;
  for (int it = 0; it < max_iterations; ++it) {
    if (fx == 0.0 || !std::isfinite(fx)) break;
    if (fx < 0.0)
      lo = x;
    else
      hi = x;
    if (hi - lo <= 4.0 * kEps * std::max(std::abs(lo), std::abs(hi))) break;
    double next = x - fx / slope;
    if (it >= 40 || !(slope > 0.0) || !(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == x) break;
    x = next;
    fx = fd(x, &slope) - target;
    if (it + 1 == max_iterations) {
      *root = x;
      return false;
    }
  }
  *root = x;
  return std::isfinite(x) && std::isfinite(fx);
}

}  // namespace rub
