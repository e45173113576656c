// Time signals and amplitudes of an HB solution (see solution.hpp).

#include "rub/harmonic/solution.hpp"

#include <cmath>
#include <numbers>

#include "rub/model/error.hpp"

namespace rub {

double Solution::period() const { return 2.0 * std::numbers::pi / base_frequency(); }

Eigen::VectorXd displacement_at(const Solution& s, double t) {
  const double w = s.base_frequency();
  Eigen::VectorXd q = s.coefficients.col(0);
  for (int k = 1; k <= s.harmonics; ++k)
    q += std::cos(k * w * t) * s.coefficients.col(cosine_column(k)) +
         std::sin(k * w * t) * s.coefficients.col(sine_column(k));
  return q;
}

Eigen::VectorXd velocity_at(const Solution& s, double t) {
  const double w = s.base_frequency();
  Eigen::VectorXd v = Eigen::VectorXd::Zero(s.coefficients.rows());
  for (int k = 1; k <= s.harmonics; ++k)
    v += (k * w) * (-std::sin(k * w * t) * s.coefficients.col(cosine_column(k)) +
                    std::cos(k * w * t) * s.coefficients.col(sine_column(k)));
  return v;
}

Eigen::VectorXd time_signal(const Solution& s, Eigen::Index dof, int samples) {
  RUB_DEMAND(samples > 0 && dof >= 0 && dof < s.coefficients.rows());
  Eigen::VectorXd out(samples);
  for (int n = 0; n < samples; ++n) {
    const double phi = 2.0 * std::numbers::pi * n / samples;  // w t_n
    double q = s.coefficients(dof, 0);
    for (int k = 1; k <= s.harmonics; ++k)
      q += s.coefficients(dof, cosine_column(k)) * std::cos(k * phi) +
           s.coefficients(dof, sine_column(k)) * std::sin(k * phi);
    out[n] = q;
  }
  return out;
}

Eigen::VectorXd harmonic_amplitudes(const Solution& s, Eigen::Index dof) {
  RUB_DEMAND(dof >= 0 && dof < s.coefficients.rows());
  Eigen::VectorXd out(s.harmonics + 1);
  out[0] = s.coefficients(dof, 0);
  for (int k = 1; k <= s.harmonics; ++k)
    out[k] = std::hypot(s.coefficients(dof, cosine_column(k)), s.coefficients(dof, sine_column(k)));
  return out;
}

double max_abs(const Solution& s, Eigen::Index dof, int samples) {
  if (samples <= 0) samples = 64 * (s.harmonics + 1);
  return time_signal(s, dof, samples).cwiseAbs().maxCoeff();
}

}  // namespace rub
