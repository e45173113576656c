#pragma once
// Damping ratios of the modes of M a + C v + K q = 0 (dense, small models), from the
// eigenvalues s of the first-order form, sorted by undamped frequency |s|:
// zeta = -Re(s) / |s|. For the damping tests of libs/elements and libs/structure.

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <utility>
#include <vector>

namespace rub::testing {

inline std::vector<double> modal_ratios(const Eigen::MatrixXd& m, const Eigen::MatrixXd& c,
                                        const Eigen::MatrixXd& k) {
  const Eigen::Index n = m.rows();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  a.topRightCorner(n, n).setIdentity();
  a.bottomLeftCorner(n, n) = -m.inverse() * k;
  a.bottomRightCorner(n, n) = -m.inverse() * c;
  Eigen::EigenSolver<Eigen::MatrixXd> eig(a);
  std::vector<std::pair<double, double>> modes;
  for (Eigen::Index i = 0; i < 2 * n; ++i) {
    const auto s = eig.eigenvalues()[i];
    if (s.imag() > 0) modes.push_back({std::abs(s), -s.real() / std::abs(s)});
  }
  std::sort(modes.begin(), modes.end());
  std::vector<double> out;
  for (const auto& p : modes) out.push_back(p.second);
  return out;
}

}  // namespace rub::testing
