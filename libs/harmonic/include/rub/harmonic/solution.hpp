#pragma once
// Solution: one periodic steady state found by harmonic balance, and the
// helpers that turn it into what users read (time signal, per-channel harmonic
// amplitudes, the largest |q| over the period).
//
// Coefficient layout (used throughout libs/harmonic): for every DOF j,
//   q_j(t) = c(j,0) + sum_{k=1..H} [ c(j,2k-1) cos(k w t) + c(j,2k) sin(k w t) ]
// with w = omega / nu the base frequency and theta = omega t the rotor angle
// (t = 0 at theta = 0). Column index of a_k is 2k-1, of b_k is 2k.

#include <Eigen/Core>
#include <complex>
#include <string>

namespace rub {

inline Eigen::Index cosine_column(int k) { return k == 0 ? 0 : 2 * k - 1; }
inline Eigen::Index sine_column(int k) { return 2 * k; }

struct Solution {
  double omega = 0.0;  // rotor speed, rad/s
  int harmonics = 0;   // H
  int nu = 1;
  // Rows: every DOF of the model; columns: a0, a1, b1, ..., aH, bH (m).
  Eigen::MatrixXd coefficients;
  bool stable = true;
  bool stability_computed = false;
  std::string stability_method;  // "hill", "shooting" or "" (not computed)
  Eigen::VectorXcd floquet_multipliers;  // exp(lambda T) of the selected exponents
  Eigen::VectorXcd floquet_exponents;    // Hill: selected lambda (1/s); shooting: log(mu)/T
  double residual_norm = 0.0;            // |r| of the condensed HB residual (N)
  double residual_scale = 0.0;           // |S q_lin| + |f_nl| (N), for the relative test
  int iterations = 0;                    // corrector iterations

  double base_frequency() const { return omega / nu; }  // w, rad/s
  double period() const;                                // 2 pi / w, s
};

// Displacement and velocity of every DOF at time t (theta = omega t).
Eigen::VectorXd displacement_at(const Solution& s, double t);
Eigen::VectorXd velocity_at(const Solution& s, double t);
// Time signal of DOF `dof` at `samples` equally spaced instants over one period
// (t_n = n T / samples).
Eigen::VectorXd time_signal(const Solution& s, Eigen::Index dof, int samples);
// Amplitudes for k = 0..H: h0 = a0 (the mean, signed), hk = sqrt(a_k^2 + b_k^2).
Eigen::VectorXd harmonic_amplitudes(const Solution& s, Eigen::Index dof);
// max |q_dof(t)| over one period, sampled at `samples` points (0: 64 (H + 1)).
double max_abs(const Solution& s, Eigen::Index dof, int samples = 0);

}  // namespace rub
