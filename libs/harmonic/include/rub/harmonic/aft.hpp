#pragma once
// Aft: the alternating frequency/time transforms of harmonic balance, on FFTW
// real transforms (r2c / c2r) of one size N, planned once and executed many
// times (FFTW planning is not thread safe: plans are made and destroyed under a
// process-wide lock; each Aft owns its buffers, so distinct Aft objects may be
// used from distinct threads).
//
// Layout (solution.hpp): a coefficient matrix has one row per signal and the
// 2H+1 columns a0, a1, b1, ..., aH, bH; a sample matrix has one column per
// signal and N rows, sample n at phase phi_n = 2 pi n / N of the base period:
//   x(phi_n) = a0 + sum_k a_k cos(k phi_n) + b_k sin(k phi_n).
// forward() is the exact inverse of inverse() for signals with harmonics <= H
// (N > 2H). No call allocates.

#include <Eigen/Core>
#include <complex>

namespace rub {

class Aft {
 public:
  // Requires harmonics >= 0 and samples > 2 * harmonics.
  Aft(int harmonics, int samples);
  ~Aft();
  Aft(const Aft&) = delete;
  Aft& operator=(const Aft&) = delete;

  int harmonics() const { return h_; }
  int samples() const { return n_; }
  int coefficients() const { return 2 * h_ + 1; }

  // coefficients (signals x (2H+1)) -> samples (N x signals).
  void inverse(const Eigen::Ref<const Eigen::MatrixXd>& coefficients,
               Eigen::Ref<Eigen::MatrixXd> samples);
  // samples (N x signals) -> coefficients (signals x (2H+1)), harmonics above H dropped.
  void forward(const Eigen::Ref<const Eigen::MatrixXd>& samples,
               Eigen::Ref<Eigen::MatrixXd> coefficients);

  // Spectrum X_s = sum_n x_n exp(-i 2 pi s n / N), s = 0..N/2, of one sampled
  // signal (N contiguous values); `spectrum` holds N/2 + 1 values.
  void spectrum(const double* samples, std::complex<double>* spectrum);

  // Adds to `jacobian` the AFT image of a sampled scalar Jacobian J(phi_n) that
  // maps signal `col` to force `row`: the exact derivative of forward(J .* inverse(x))
  // with respect to x. `spectrum` is spectrum() of the samples of J; `signals`
  // is the number of signals m in the harmonic-major unknown layout
  // x[c * m + j] (c the coefficient column, j the signal); `factor` scales the block.
  void add_jacobian_block(const std::complex<double>* spectrum, Eigen::Index row,
                          Eigen::Index col, Eigen::Index signals, double factor,
                          Eigen::Ref<Eigen::MatrixXd> jacobian) const;

 private:
  int h_, n_;
  double* real_ = nullptr;                 // N samples (fftw_malloc)
  std::complex<double>* complex_ = nullptr;  // N/2 + 1 bins (fftw_malloc)
  void* forward_plan_ = nullptr;           // fftw_plan, kept opaque here
  void* inverse_plan_ = nullptr;
};

}  // namespace rub
