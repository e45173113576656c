// Uses the installed rub::model: builds a 2-DOF spring chain (ground - k - m -
// k - m), prints its natural frequencies and checks them against the closed
// form omega^2 = (3 -+ sqrt 5)/2 k/m. Exit 0 when they agree to 1e-12.
#include <cmath>
#include <cstdio>
#include <rub/model/linear_model.hpp>
#include <rub/model/modal.hpp>
#include <vector>

int main() {
  const double m = 2.0, k = 8.0e4;
  std::vector<Eigen::Triplet<double>> mt{{0, 0, m}, {1, 1, m}};
  std::vector<Eigen::Triplet<double>> kt{{0, 0, 2 * k}, {0, 1, -k}, {1, 0, -k}, {1, 1, k}};
  rub::SparseMatrix mass(2, 2), stiffness(2, 2);
  mass.setFromTriplets(mt.begin(), mt.end());
  stiffness.setFromTriplets(kt.begin(), kt.end());
  const rub::LinearModel model(mass, stiffness,
                               rub::DofMap(std::vector<rub::DofInfo>{{"disk", "x"}, {"tip", "x"}}),
                               std::nullopt, "consumer");
  const rub::Modes modes = rub::modal_analysis(model);
  bool ok = modes.omega.size() == 2;
  for (int j = 0; j < 2 && ok; ++j) {
    const double exact = std::sqrt((3.0 + (j == 0 ? -1.0 : 1.0) * std::sqrt(5.0)) / 2.0 * k / m);
    std::printf("mode %d: %.12g rad/s = %.12g Hz (closed form %.12g rad/s)\n", j + 1,
                modes.omega(j), modes.frequency_hz(j), exact);
    ok = std::abs(modes.omega(j) - exact) < 1e-12 * exact;
  }
  std::printf("%s\n", ok ? "rub consumer: ok" : "rub consumer: WRONG frequencies");
  return ok ? 0 : 1;
}
