#pragma once
// Closed-form references that the validation suites hold both solvers against.
// Each function states its derivation; all in SI units.

#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <vector>

namespace rub::validation {

// Single-DOF receptance of m x'' + c x' + k x = F cos(w t): amplitude |F / (k - m w^2 + i c w)|.
inline double sdof_amplitude(double m, double c, double k, double force, double w) {
  return force / std::abs(std::complex<double>(k - m * w * w, c * w));
}

// Free period of the unilateral gap oscillator m x'' + k x + ks max(x - g, 0) = 0 (g >= 0),
// given the excursion A on the open side (x_min = -A).
// Open side (x < g): x = -A cos(w0 t), w0 = sqrt(k/m); it reaches g at
//   w0 t1 = pi - acos(g/A) with speed v = w0 sqrt(A^2 - g^2), and returns symmetrically.
// Contact side (x > g): harmonic about x_c = ks g/(k + ks) at w1 = sqrt((k + ks)/m) with
//   amplitude B = sqrt((g - x_c)^2 + (v/w1)^2); the time from x = g out and back is
//   (pi - 2 asin((g - x_c)/B)) / w1.
// T = 2 (pi - acos(g/A)) / w0 + (pi - 2 asin((g - x_c)/B)) / w1 for A > g, else 2 pi / w0.
inline double gap_oscillator_period(double m, double k, double ks, double g, double A) {
  const double pi = std::numbers::pi;
  const double w0 = std::sqrt(k / m);
  if (A <= g) return 2.0 * pi / w0;
  const double w1 = std::sqrt((k + ks) / m);
  const double xc = ks * g / (k + ks);
  const double v = w0 * std::sqrt(A * A - g * g);
  const double B = std::hypot(g - xc, v / w1);
  return 2.0 * (pi - std::acos(g / A)) / w0 + (pi - 2.0 * std::asin((g - xc) / B)) / w1;
}

// Largest excursion on the contact side of the same free oscillation: x_c + B.
inline double gap_oscillator_peak(double m, double k, double ks, double g, double A) {
  if (A <= g) return A;
  const double w0 = std::sqrt(k / m), w1 = std::sqrt((k + ks) / m);
  const double xc = ks * g / (k + ks);
  const double v = w0 * std::sqrt(A * A - g * g);
  return xc + std::hypot(g - xc, v / w1);
}

// Synchronous full annular rub of a Jeffcott rotor (mass m, stiffness k, damping c) with
// unbalance me against a rigid snubber ring (clearance delta, contact stiffness ks, Coulomb
// friction mu, the friction force on the rotor opposing the forward rotation).
// With z = x + i y = r exp(i(W t - phi)) a circular forward orbit of radius r > delta, the
// normal force N = ks (r - delta) acts along -z/r and the friction mu N along -i z/r, so
//   [k - m W^2 + i c W] r + N (1 + i mu) = me W^2 exp(i phi)
// and r solves f(r) = |(k - m W^2) r + N + i (c W r + mu N)| - me W^2 = 0.
// Returns every root r > delta (bracketed on a fine grid up to r_max, refined by bisection).
inline std::vector<double> jeffcott_rub_radii(double m, double c, double k, double me, double delta,
                                              double ks, double mu, double W, double r_max) {
  auto f = [&](double r) {
    const double n = ks * (r - delta);
    return std::abs(std::complex<double>((k - m * W * W) * r + n, c * W * r + mu * n)) - me * W * W;
  };
  std::vector<double> roots;
  const int grid = 20000;
  double r0 = delta, f0 = f(r0);
  for (int i = 1; i <= grid; ++i) {
    const double r1 = delta + (r_max - delta) * i / grid, f1 = f(r1);
    if ((f0 < 0) != (f1 < 0)) {
      double a = r0, b = r1, fa = f0;
      for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (a + b), fm = f(mid);
        if ((fm < 0) == (fa < 0)) a = mid, fa = fm; else b = mid;
      }
      roots.push_back(0.5 * (a + b));
    }
    r0 = r1, f0 = f1;
  }
  return roots;
}

// Linear (no contact) synchronous unbalance response radius of the same rotor.
inline double jeffcott_free_radius(double m, double c, double k, double me, double W) {
  return me * W * W / std::abs(std::complex<double>(k - m * W * W, c * W));
}

}  // namespace rub::validation
