#include "rub/elements/spline_table.hpp"

#include <algorithm>
#include <cmath>

#include "element_support.hpp"
#include "table_file.hpp"

namespace rub {
namespace {

double sign(double x) { return (x > 0.0) - (x < 0.0); }

// One-sided three-point end slope with the shape rules of scipy's PCHIP.
double edge_slope(double h0, double h1, double d0, double d1) {
  double d = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
  if (sign(d) != sign(d0))
    d = 0.0;
  else if (sign(d0) != sign(d1) && std::abs(d) > 3.0 * std::abs(d0))
    d = 3.0 * d0;
  return d;
}

}  // namespace

InputError TableSource::error(std::size_t row, const std::string& what) const {
  if (!file.empty() && row < lines.size()) return input_error(file, lines[row], key + ": " + what);
  return InputError(key + " (row " + std::to_string(row + 1) + "): " + what);
}

InputError TableSource::error(const std::string& what) const {
  if (!file.empty()) return InputError(file + ": " + key + ": " + what);
  return InputError(key + ": " + what);
}

CurveTable read_curve_table(const std::filesystem::path& path, const std::string& key) {
  CurveTable out;
  try {
    detail::TwoColumnTable t = detail::read_two_column_table(path, 2);
    out.x = std::move(t.x);
    out.y = std::move(t.y);
    out.source.lines = std::move(t.lines);
  } catch (const InputError& e) {
    throw InputError(key + ": " + e.what());
  }
  out.source.file = path.string();
  out.source.key = key;
  return out;
}

CurveTable inline_curve_table(std::vector<double> x, std::vector<double> y, std::string key) {
  CurveTable out;
  out.source.key = std::move(key);
  if (x.size() != y.size())
    throw out.source.error("x and y need the same number of rows (" + std::to_string(x.size()) +
                           " and " + std::to_string(y.size()) + ")");
  if (x.size() < 2) throw out.source.error("the table needs at least 2 rows");
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw out.source.error(i, "values must be finite");
    if (i > 0 && !(x[i] > x[i - 1]))
      throw out.source.error(i, "the first column must increase strictly");
  }
  out.x = std::move(x);
  out.y = std::move(y);
  return out;
}

MonotoneSpline::MonotoneSpline(const CurveTable& table, Monotonicity require)
    : x_(table.x), y_(table.y) {
  if (x_.size() < 2 || x_.size() != y_.size())
    throw table.source.error("the table needs at least 2 rows of (x, y)");
  for (std::size_t i = 1; i < x_.size(); ++i) {
    if (!(x_[i] > x_[i - 1]))
      throw table.source.error(i, "the first column must increase strictly");
    if (require == Monotonicity::non_decreasing && y_[i] < y_[i - 1])
      throw table.source.error(i, "the second column must not decrease (" +
                                      detail::format_number(y_[i]) + " after " +
                                      detail::format_number(y_[i - 1]) + ")");
    if (require == Monotonicity::increasing && !(y_[i] > y_[i - 1]))
      throw table.source.error(i, "the second column must increase strictly (" +
                                      detail::format_number(y_[i]) + " after " +
                                      detail::format_number(y_[i - 1]) + ")");
  }
  build(require);
}

MonotoneSpline::MonotoneSpline(std::vector<double> x, std::vector<double> y, Monotonicity require)
    : x_(std::move(x)), y_(std::move(y)) {
  RUB_DEMAND(x_.size() >= 2 && x_.size() == y_.size(), "a spline needs >= 2 rows of (x, y)");
  for (std::size_t i = 1; i < x_.size(); ++i) {
    RUB_DEMAND(x_[i] > x_[i - 1], "spline x must increase strictly");
    RUB_DEMAND(require != Monotonicity::non_decreasing || y_[i] >= y_[i - 1]);
    RUB_DEMAND(require != Monotonicity::increasing || y_[i] > y_[i - 1]);
  }
  build(require);
}

void MonotoneSpline::build(Monotonicity require) {
  const std::size_t n = x_.size();
  std::vector<double> h(n - 1), del(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    h[k] = x_[k + 1] - x_[k];
    del[k] = (y_[k + 1] - y_[k]) / h[k];
  }
  d_.assign(n, 0.0);
  if (n == 2) {
    d_[0] = d_[1] = del[0];
  } else {
    for (std::size_t k = 1; k + 1 < n; ++k) {
      if (del[k - 1] * del[k] <= 0.0) continue;
      const double w1 = 2.0 * h[k] + h[k - 1], w2 = h[k] + 2.0 * h[k - 1];
      d_[k] = (w1 + w2) / (w1 / del[k - 1] + w2 / del[k]);
    }
    d_[0] = edge_slope(h[0], h[1], del[0], del[1]);
    d_[n - 1] = edge_slope(h[n - 2], h[n - 3], del[n - 2], del[n - 3]);
  }
  increasing_ = require == Monotonicity::increasing;
  if (increasing_) {
    if (!(d_[0] > 0.0)) d_[0] = del[0];
    if (!(d_[n - 1] > 0.0)) d_[n - 1] = del[n - 2];
  }
}

std::size_t MonotoneSpline::interval_of(double x) const {
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  const std::size_t i = static_cast<std::size_t>(it - x_.begin());
  return std::clamp<std::size_t>(i == 0 ? 0 : i - 1, 0, x_.size() - 2);
}

double MonotoneSpline::value(double x, double* slope) const {
  const std::size_t n = x_.size();
  if (x <= x_[0]) {
    if (slope) *slope = d_[0];
    return y_[0] + d_[0] * (x - x_[0]);
  }
  if (x >= x_[n - 1]) {
    if (slope) *slope = d_[n - 1];
    return y_[n - 1] + d_[n - 1] * (x - x_[n - 1]);
  }
  const std::size_t i = interval_of(x);
  const double h = x_[i + 1] - x_[i];
  const double t = (x - x_[i]) / h;
  const double t2 = t * t, t3 = t2 * t;
  const double y0 = y_[i], y1 = y_[i + 1], m0 = h * d_[i], m1 = h * d_[i + 1];
  if (slope)
    *slope = ((6.0 * t2 - 6.0 * t) * (y0 - y1) + (3.0 * t2 - 4.0 * t + 1.0) * m0 +
              (3.0 * t2 - 2.0 * t) * m1) /
             h;
  return (2.0 * t3 - 3.0 * t2 + 1.0) * y0 + (t3 - 2.0 * t2 + t) * m0 + (3.0 * t2 - 2.0 * t3) * y1 +
         (t3 - t2) * m1;
}

double MonotoneSpline::inverse(double y, double* slope) const {
  RUB_DEMAND(increasing_, "inverse() of a spline not built as increasing");
  const std::size_t n = x_.size();
  if (y <= y_[0]) {
    if (slope) *slope = 1.0 / d_[0];
    return x_[0] + (y - y_[0]) / d_[0];
  }
  if (y >= y_[n - 1]) {
    if (slope) *slope = 1.0 / d_[n - 1];
    return x_[n - 1] + (y - y_[n - 1]) / d_[n - 1];
  }
  const auto it = std::upper_bound(y_.begin(), y_.end(), y);
  const std::size_t i =
      std::clamp<std::size_t>(static_cast<std::size_t>(it - y_.begin()) - 1, 0, n - 2);
  double x = 0.0;
  solve_increasing([this](double s, double* d) { return value(s, d); }, y, x_[i], x_[i + 1], &x);
  if (slope) {
    double d = 0.0;
    value(x, &d);
    *slope = 1.0 / d;
  }
  return x;
}

double MonotoneSpline::y_max() const { return *std::max_element(y_.begin(), y_.end()); }
double MonotoneSpline::y_min() const { return *std::min_element(y_.begin(), y_.end()); }

std::size_t MonotoneSpline::nearest_row(double x) const {
  std::size_t best = 0;
  for (std::size_t i = 1; i < x_.size(); ++i)
    if (std::abs(x_[i] - x) < std::abs(x_[best] - x)) best = i;
  return best;
}

}  // namespace rub
