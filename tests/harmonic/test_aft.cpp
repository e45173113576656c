// Aft: FFTW transforms against direct sums; the AFT Jacobian block against the
// dense product P diag(J) T it stands for.

#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <vector>

#include "rub/harmonic/aft.hpp"
#include "rub/harmonic/solution.hpp"

using namespace rub;

namespace {
// Direct synthesis x(phi_n) of one signal from its coefficients.
double synth(const Eigen::VectorXd& c, int h, double phi) {
  double x = c[0];
  for (int k = 1; k <= h; ++k)
    x += c[cosine_column(k)] * std::cos(k * phi) + c[sine_column(k)] * std::sin(k * phi);
  return x;
}
}  // namespace

TEST_CASE("inverse and forward match direct sums and invert each other") {
  const int h = 5, n = 16;
  Aft aft(h, n);
  Eigen::MatrixXd coef = Eigen::MatrixXd::Random(3, 2 * h + 1);
  Eigen::MatrixXd samples(n, 3), back(3, 2 * h + 1);
  aft.inverse(coef, samples);
  for (int j = 0; j < 3; ++j)
    for (int s = 0; s < n; ++s)
      CHECK(samples(s, j) ==
            doctest::Approx(synth(coef.row(j).transpose(), h, 2 * std::numbers::pi * s / n))
                .epsilon(1e-13));
  aft.forward(samples, back);
  CHECK((back - coef).cwiseAbs().maxCoeff() < 1e-13);
}

TEST_CASE("add_jacobian_block equals the derivative of forward(J .* inverse(x))") {
  // For every N > 2H, including N < 4H where the products alias.
  for (int n : {11, 12, 16, 33}) {
    const int h = 5, m = 2, c = 2 * h + 1;
    Aft aft(h, n);
    Eigen::VectorXd jn = Eigen::VectorXd::Random(n);  // J(phi_n) from signal 1 to force 0
    // Dense T (N x c) and P (c x N).
    Eigen::MatrixXd t(n, c), p(c, n);
    for (int col = 0; col < c; ++col) {
      Eigen::MatrixXd e = Eigen::MatrixXd::Zero(1, c), s(n, 1);
      e(0, col) = 1.0;
      aft.inverse(e, s);
      t.col(col) = s.col(0);
    }
    for (int s = 0; s < n; ++s) {
      Eigen::MatrixXd e = Eigen::MatrixXd::Zero(n, 1), f(1, c);
      e(s, 0) = 1.0;
      aft.forward(e, f);
      p.col(s) = f.row(0).transpose();
    }
    const Eigen::MatrixXd expected = p * jn.asDiagonal() * t;
    std::vector<std::complex<double>> spec(static_cast<size_t>(n / 2 + 1));
    aft.spectrum(jn.data(), spec.data());
    Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(m * c, m * c);
    aft.add_jacobian_block(spec.data(), 0, 1, m, 1.0, jac);
    for (int a = 0; a < c; ++a)
      for (int b = 0; b < c; ++b) {
        CHECK(jac(a * m + 0, b * m + 1) == doctest::Approx(expected(a, b)).epsilon(1e-12));
        CHECK(jac(a * m + 1, b * m + 0) == 0.0);
      }
  }
}
