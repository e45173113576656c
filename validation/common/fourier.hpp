#pragma once
// Steady-state measurements on a rubtm history.csv for the validation suites:
// Fourier coefficients over a whole number of periods, the largest excursion
// over a window, and interpolated level crossings (free periods).

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace rub::validation {

// Fourier coefficients of x(t) at the harmonics of w over the last `periods`
// periods of the rows (t, x), which must be uniformly spaced with a whole
// number N of rows per period (set [output] interval = 2 pi / (w N)).
// Element k of the result is a_k - i b_k for x = c0 + sum a_k cos(k w t) + b_k sin(k w t)
// (element 0 is c0), with the phase referred to t = 0. On whole periods the DFT
// is exact for every harmonic below N/2; higher ones alias.
inline std::vector<std::complex<double>> whole_period_harmonics(const std::vector<double>& t,
                                                                const std::vector<double>& x,
                                                                double w, int periods, int H) {
  if (t.size() != x.size() || t.size() < 3) throw std::runtime_error("fourier: bad rows");
  const double dt = t[1] - t[0];
  const double T = 2.0 * std::numbers::pi / w;
  const double n_real = T / dt;
  const long N = std::lround(n_real);
  if (N < 2 * H + 2 || std::abs(n_real - static_cast<double>(N)) > 1e-6 * n_real)
    throw std::runtime_error("fourier: the row spacing " + std::to_string(dt) +
                             " is not a whole fraction of the period " + std::to_string(T));
  const long count = N * periods;
  if (count > static_cast<long>(t.size())) throw std::runtime_error("fourier: too few rows");
  const size_t first = t.size() - static_cast<size_t>(count);
  std::vector<std::complex<double>> c(static_cast<size_t>(H) + 1, 0.0);
  for (size_t j = first; j < t.size(); ++j)
    for (int k = 0; k <= H; ++k)
      c[static_cast<size_t>(k)] += x[j] * std::polar(1.0, -k * w * t[j]);
  c[0] /= static_cast<double>(count);
  for (int k = 1; k <= H; ++k) c[static_cast<size_t>(k)] *= 2.0 / static_cast<double>(count);
  return c;
}

// Largest |x| over the rows with t >= t_from.
inline double window_max_abs(const std::vector<double>& t, const std::vector<double>& x,
                             double t_from) {
  double m = 0.0;
  for (size_t j = 0; j < t.size(); ++j)
    if (t[j] >= t_from) m = std::max(m, std::abs(x[j]));
  return m;
}

// Largest x (signed) over the rows with t >= t_from, refined by the vertex of the parabola
// through the largest row and its two neighbours (error O(dt^3) instead of O(dt^2)).
inline double window_peak(const std::vector<double>& t, const std::vector<double>& x,
                          double t_from) {
  size_t best = t.size();
  for (size_t j = 0; j < t.size(); ++j)
    if (t[j] >= t_from && (best == t.size() || x[j] > x[best])) best = j;
  if (best == t.size()) throw std::runtime_error("fourier: no rows in the window");
  if (best == 0 || best + 1 == t.size()) return x[best];
  const double ym = x[best - 1], y0 = x[best], yp = x[best + 1];
  const double curv = ym - 2 * y0 + yp;
  if (curv >= 0) return y0;
  return y0 - 0.125 * (yp - ym) * (yp - ym) / curv;
}

// Largest |x| over the rows with t >= t_from, parabola-refined as window_peak.
inline double window_peak_abs(const std::vector<double>& t, const std::vector<double>& x,
                              double t_from) {
  std::vector<double> minus(x.size());
  for (size_t j = 0; j < x.size(); ++j) minus[j] = -x[j];
  return std::max(window_peak(t, x, t_from), window_peak(t, minus, t_from));
}

// Times at which x crosses `level` upwards, by linear interpolation between rows.
inline std::vector<double> upward_crossings(const std::vector<double>& t,
                                            const std::vector<double>& x, double level) {
  std::vector<double> out;
  for (size_t j = 1; j < t.size(); ++j)
    if (x[j - 1] < level && x[j] >= level)
      out.push_back(t[j - 1] + (level - x[j - 1]) / (x[j] - x[j - 1]) * (t[j] - t[j - 1]));
  return out;
}

}  // namespace rub::validation
