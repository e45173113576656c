// AFT on FFTW real transforms (see aft.hpp).

#include "rub/harmonic/aft.hpp"

#include <fftw3.h>

#include <mutex>

#include "rub/harmonic/solution.hpp"
#include "rub/model/error.hpp"

namespace rub {
namespace {

// FFTW's planner and plan destruction are not thread safe.
std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

Aft::Aft(int harmonics, int samples) : h_(harmonics), n_(samples) {
  RUB_DEMAND(harmonics >= 0 && samples > 2 * harmonics, "Aft needs N > 2H");
  std::lock_guard<std::mutex> lock(planner_mutex());
  real_ = static_cast<double*>(fftw_malloc(sizeof(double) * static_cast<size_t>(n_)));
  complex_ = static_cast<std::complex<double>*>(
      fftw_malloc(sizeof(fftw_complex) * static_cast<size_t>(n_ / 2 + 1)));
  auto* c = reinterpret_cast<fftw_complex*>(complex_);
  forward_plan_ = fftw_plan_dft_r2c_1d(n_, real_, c, FFTW_ESTIMATE);
  inverse_plan_ = fftw_plan_dft_c2r_1d(n_, c, real_, FFTW_ESTIMATE);
  RUB_DEMAND(forward_plan_ && inverse_plan_, "FFTW could not plan the transforms");
}

Aft::~Aft() {
  std::lock_guard<std::mutex> lock(planner_mutex());
  fftw_destroy_plan(static_cast<fftw_plan>(forward_plan_));
  fftw_destroy_plan(static_cast<fftw_plan>(inverse_plan_));
  fftw_free(real_);
  fftw_free(complex_);
}

void Aft::inverse(const Eigen::Ref<const Eigen::MatrixXd>& coefficients,
                  Eigen::Ref<Eigen::MatrixXd> samples) {
  RUB_ASSERT(coefficients.cols() == 2 * h_ + 1 && samples.rows() == n_);
  RUB_ASSERT(samples.cols() == coefficients.rows());
  const int bins = n_ / 2 + 1;
  for (Eigen::Index j = 0; j < coefficients.rows(); ++j) {
    // c2r computes sum_s Y_s exp(+i 2 pi s n / N) over the Hermitian spectrum, so
    // Y_0 = a0 and Y_k = (a_k - i b_k) / 2 give a0 + sum a_k cos + b_k sin.
    complex_[0] = coefficients(j, 0);
    for (int k = 1; k <= h_; ++k)
      complex_[k] = 0.5 * std::complex<double>(coefficients(j, cosine_column(k)),
                                               -coefficients(j, sine_column(k)));
    for (int k = h_ + 1; k < bins; ++k) complex_[k] = 0.0;
    fftw_execute(static_cast<fftw_plan>(inverse_plan_));
    for (int n = 0; n < n_; ++n) samples(n, j) = real_[n];
  }
}

void Aft::forward(const Eigen::Ref<const Eigen::MatrixXd>& samples,
                  Eigen::Ref<Eigen::MatrixXd> coefficients) {
  RUB_ASSERT(coefficients.cols() == 2 * h_ + 1 && samples.rows() == n_);
  RUB_ASSERT(samples.cols() == coefficients.rows());
  const double inv = 1.0 / n_;
  for (Eigen::Index j = 0; j < samples.cols(); ++j) {
    for (int n = 0; n < n_; ++n) real_[n] = samples(n, j);
    fftw_execute(static_cast<fftw_plan>(forward_plan_));
    // X_k = sum x_n (cos - i sin): a_k = 2 Re X_k / N, b_k = -2 Im X_k / N.
    coefficients(j, 0) = complex_[0].real() * inv;
    for (int k = 1; k <= h_; ++k) {
      coefficients(j, cosine_column(k)) = 2.0 * inv * complex_[k].real();
      coefficients(j, sine_column(k)) = -2.0 * inv * complex_[k].imag();
    }
  }
}

void Aft::spectrum(const double* samples, std::complex<double>* spectrum) {
  for (int n = 0; n < n_; ++n) real_[n] = samples[n];
  fftw_execute(static_cast<fftw_plan>(forward_plan_));
  for (int s = 0; s <= n_ / 2; ++s) spectrum[s] = complex_[s];
}

void Aft::add_jacobian_block(const std::complex<double>* spectrum, Eigen::Index row,
                             Eigen::Index col, Eigen::Index signals, double factor,
                             Eigen::Ref<Eigen::MatrixXd> jacobian) const {
  // With C_s = (1/N) sum J_n cos(s phi_n) and S_s = (1/N) sum J_n sin(s phi_n)
  // (C_{-s} = C_s, S_{-s} = -S_s; indices taken modulo N, which keeps the result
  // the exact derivative of the discrete transform for any N > 2H):
  //   dF0/dx0 = C0, dF0/da_l = C_l, dF0/db_l = S_l,
  //   dFa_k/dx0 = 2 C_k, dFb_k/dx0 = 2 S_k,
  //   dFa_k/da_l = C_{k-l} + C_{k+l},  dFa_k/db_l = S_{k+l} - S_{k-l},
  //   dFb_k/da_l = S_{k+l} + S_{k-l},  dFb_k/db_l = C_{k-l} - C_{k+l}.
  const double inv = factor / n_;
  const int n = n_;
  auto cs = [spectrum, inv, n](int s, double* c, double* si) {
    double sign = 1.0;
    if (s < 0) s = -s, sign = -1.0;
    s %= n;
    std::complex<double> x;
    if (s <= n / 2) {
      x = spectrum[s];
    } else {
      x = std::conj(spectrum[n - s]);
    }
    *c = inv * x.real();
    *si = -inv * x.imag() * sign;
  };
  const Eigen::Index m = signals;
  auto r = [row, m](Eigen::Index c) { return c * m + row; };
  auto q = [col, m](Eigen::Index c) { return c * m + col; };
  double c0, s0, cl, sl;
  cs(0, &c0, &s0);
  jacobian(r(0), q(0)) += c0;
  for (int l = 1; l <= h_; ++l) {
    cs(l, &cl, &sl);
    jacobian(r(0), q(cosine_column(l))) += cl;
    jacobian(r(0), q(sine_column(l))) += sl;
    jacobian(r(cosine_column(l)), q(0)) += 2.0 * cl;
    jacobian(r(sine_column(l)), q(0)) += 2.0 * sl;
  }
  for (int k = 1; k <= h_; ++k) {
    for (int l = 1; l <= h_; ++l) {
      double cm, sm, cp, sp;
      cs(k - l, &cm, &sm);
      cs(k + l, &cp, &sp);
      jacobian(r(cosine_column(k)), q(cosine_column(l))) += cm + cp;
      jacobian(r(cosine_column(k)), q(sine_column(l))) += sp - sm;
      jacobian(r(sine_column(k)), q(cosine_column(l))) += sp + sm;
      jacobian(r(sine_column(k)), q(sine_column(l))) += cm - cp;
    }
  }
}

}  // namespace rub
