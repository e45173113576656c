#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "model_test_support.hpp"
#include "rub/model/modal.hpp"

using namespace rub;
using rub::test::spring_chain;

namespace {

constexpr double kPi = std::numbers::pi;

double relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

// Largest |Phi^T M Phi - I| entry.
double orthonormality_error(const Modes& modes, const SparseMatrix& mass) {
  const Eigen::MatrixXd g = modes.shapes.transpose() * (mass * modes.shapes);
  return (g - Eigen::MatrixXd::Identity(g.rows(), g.cols())).cwiseAbs().maxCoeff();
}

// A 2-D grid of nx x ny masses on springs to ground at one edge, with masses and
// springs varying smoothly and pseudo-randomly so that no closed form helps.
void grid_model(int nx, int ny, SparseMatrix* mass, SparseMatrix* stiffness) {
  const int n = nx * ny;
  std::vector<Eigen::Triplet<double>> mt, kt;
  unsigned state = 12345u;
  auto uniform = [&state] {  // deterministic LCG in [0, 1)
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state >> 8) / 16777216.0;
  };
  auto id = [nx](int i, int j) { return j * nx + i; };
  for (int p = 0; p < n; ++p) mt.emplace_back(p, p, 1.0 + 0.5 * uniform());
  auto spring = [&](int a, int b, double k) {
    kt.emplace_back(a, a, k);
    if (b >= 0) {
      kt.emplace_back(b, b, k);
      kt.emplace_back(a, b, -k);
      kt.emplace_back(b, a, -k);
    }
  };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (i + 1 < nx) spring(id(i, j), id(i + 1, j), 1.0e4 * (1.0 + uniform()));
      if (j + 1 < ny) spring(id(i, j), id(i, j + 1), 2.0e4 * (1.0 + uniform()));
      if (i == 0) spring(id(i, j), -1, 5.0e3);
    }
  mass->resize(n, n);
  stiffness->resize(n, n);
  mass->setFromTriplets(mt.begin(), mt.end());
  stiffness->setFromTriplets(kt.begin(), kt.end());
}

}  // namespace

TEST_CASE("dense modes of a fixed-free spring chain match the closed form to 1e-10") {
  // lambda_j = 4 k/m sin^2((2j - 1) pi / (2 (2n + 1))), j = 1..n.
  const int n = 12;
  const double m = 2.0, k = 3.0e5;
  SparseMatrix mass, stiffness;
  spring_chain(n, m, k, false, true, &mass, &stiffness);
  const Modes modes = modal_analysis(mass, stiffness);
  REQUIRE(modes.omega.size() == n);
  CHECK_FALSE(modes.used_sparse);
  for (int j = 1; j <= n; ++j) {
    const double exact = 2.0 * std::sqrt(k / m) * std::sin((2 * j - 1) * kPi / (2 * (2 * n + 1)));
    CHECK(relative(modes.omega(j - 1), exact) < 1e-10);
    CHECK(relative(modes.frequency_hz(j - 1), exact / (2 * kPi)) < 1e-10);
  }
  CHECK(orthonormality_error(modes, mass) < 1e-12);
}

TEST_CASE("dense modes of a fixed-fixed chain, and K-orthogonality of the shapes") {
  // lambda_j = 4 k/m sin^2(j pi / (2 (n + 1))).
  const int n = 9;
  const double m = 0.75, k = 1.0e4;
  SparseMatrix mass, stiffness;
  spring_chain(n, m, k, true, true, &mass, &stiffness);
  const Modes modes = modal_analysis(mass, stiffness);
  for (int j = 1; j <= n; ++j) {
    const double exact = 2.0 * std::sqrt(k / m) * std::sin(j * kPi / (2 * (n + 1)));
    CHECK(relative(modes.omega(j - 1), exact) < 1e-10);
  }
  // Phi^T K Phi = diag(omega^2).
  const Eigen::MatrixXd kk = modes.shapes.transpose() * (stiffness * modes.shapes);
  const Eigen::MatrixXd expected = modes.omega.array().square().matrix().asDiagonal();
  CHECK((kk - expected).cwiseAbs().maxCoeff() < 1e-9 * expected.maxCoeff());
  // The closed-form shape of mode 1: sin(i pi/(n+1)), positive.
  Eigen::VectorXd phi(n);
  for (int i = 0; i < n; ++i) phi(i) = std::sin((i + 1) * kPi / (n + 1));
  phi /= std::sqrt(m * phi.squaredNorm());
  CHECK((modes.shapes.col(0) - phi).cwiseAbs().maxCoeff() < 1e-10);
}

TEST_CASE("modal mass is that of the shape scaled to a unit largest entry") {
  // One mass: phi = 1/sqrt(m), the unit-max shape is 1, its modal mass m.
  SparseMatrix mass(1, 1), stiffness(1, 1);
  mass.insert(0, 0) = 4.0;
  stiffness.insert(0, 0) = 400.0;
  Modes one = modal_analysis(mass, stiffness);
  CHECK(one.omega(0) == doctest::Approx(10.0).epsilon(1e-14));
  CHECK(one.modal_mass(0) == doctest::Approx(4.0).epsilon(1e-14));
  // Chain: check modal_mass = psi^T M psi with psi = phi / max|phi|.
  spring_chain(6, 1.5, 2.0e3, false, true, &mass, &stiffness);
  const Modes modes = modal_analysis(mass, stiffness);
  for (Index j = 0; j < modes.omega.size(); ++j) {
    const Eigen::VectorXd psi = modes.shapes.col(j) / modes.shapes.col(j).cwiseAbs().maxCoeff();
    CHECK(modes.modal_mass(j) == doctest::Approx(psi.dot(mass * psi)).epsilon(1e-12));
    CHECK(modes.modal_mass(j) < 6 * 1.5);  // no more than the total mass
  }
}

TEST_CASE("the sparse shift-invert path matches the closed form on a 3000-DOF chain") {
  const int n = 3000;
  const double m = 1.0, k = 1.0e6;
  SparseMatrix mass, stiffness;
  spring_chain(n, m, k, false, true, &mass, &stiffness);
  ModalOptions options;
  options.modes = 10;
  const Modes modes = modal_analysis(mass, stiffness, options);
  CHECK(modes.used_sparse);
  REQUIRE(modes.omega.size() == 10);
  for (int j = 1; j <= 10; ++j) {
    const double exact = 2.0 * std::sqrt(k / m) * std::sin((2 * j - 1) * kPi / (2 * (2 * n + 1)));
    CHECK(relative(modes.omega(j - 1), exact) < 1e-8);
  }
  CHECK(orthonormality_error(modes, mass) < 1e-10);
}

TEST_CASE("sparse and dense paths agree on a 2000-DOF grid model") {
  // 2000 DOFs = the default dense_limit, where the solver switches paths (the
  // dense solve costs ~5-15 s here; the 3000-DOF chain above checks the sparse
  // path against the closed form).
  SparseMatrix mass, stiffness;
  grid_model(40, 50, &mass, &stiffness);
  ModalOptions sparse_options;
  sparse_options.modes = 10;
  sparse_options.dense_limit = 0;
  ModalOptions dense_options = sparse_options;
  dense_options.dense_limit = 5000;
  const Modes sparse = modal_analysis(mass, stiffness, sparse_options);
  const Modes dense = modal_analysis(mass, stiffness, dense_options);
  REQUIRE(sparse.used_sparse);
  REQUIRE_FALSE(dense.used_sparse);
  REQUIRE(sparse.omega.size() == 10);
  REQUIRE(dense.omega.size() == 10);
  double worst = 0.0;
  for (Index j = 0; j < 10; ++j) worst = std::max(worst, relative(sparse.omega(j), dense.omega(j)));
  MESSAGE("largest relative frequency difference, sparse vs dense: " << worst);
  CHECK(worst < 1e-8);
  // The same shapes: |phi_s^T M phi_d| = 1 for separated modes.
  for (Index j = 0; j < 10; ++j) {
    const bool separated = (j == 0 || relative(dense.omega(j), dense.omega(j - 1)) > 1e-3) &&
                           (j == 9 || relative(dense.omega(j + 1), dense.omega(j)) > 1e-3);
    if (separated)
      CHECK(std::abs(sparse.shapes.col(j).dot(mass * dense.shapes.col(j))) ==
            doctest::Approx(1.0).epsilon(1e-7));
  }
  CHECK(orthonormality_error(sparse, mass) < 1e-10);
}

TEST_CASE("a free-free chain (singular K) gives a rigid-body mode on both paths") {
  // lambda_j = 4 k/m sin^2(j pi / (2n)), j = 0..n-1; j = 0 is the rigid mode.
  const double m = 2.0, k = 5.0e5;
  for (const int n : {8, 2500}) {
    SparseMatrix mass, stiffness;
    spring_chain(n, m, k, false, false, &mass, &stiffness);
    ModalOptions options;
    options.modes = 6;
    const Modes modes = modal_analysis(mass, stiffness, options);
    CHECK(modes.used_sparse == (n > options.dense_limit));
    REQUIRE(modes.omega.size() == 6);
    CHECK(std::abs(modes.omega(0)) < 1e-6 * modes.omega(1));
    for (int j = 1; j < 6; ++j) {
      const double exact = 2.0 * std::sqrt(k / m) * std::sin(j * kPi / (2 * n));
      CHECK(relative(modes.omega(j), exact) < 1e-8);
    }
    // The rigid mode moves every mass alike.
    const Eigen::VectorXd rigid = modes.shapes.col(0);
    CHECK((rigid.array() - rigid(0)).abs().maxCoeff() < 1e-6 * std::abs(rigid(0)));
    CHECK(orthonormality_error(modes, mass) < 1e-9);
  }
}

TEST_CASE("modal options are validated") {
  SparseMatrix mass, stiffness;
  spring_chain(30, 1.0, 1.0, false, true, &mass, &stiffness);
  ModalOptions bad;
  bad.modes = -1;
  CHECK_THROWS_AS(modal_analysis(mass, stiffness, bad), InputError);
  ModalOptions all_sparse;
  all_sparse.dense_limit = 10;  // sparse path, but all modes asked for
  CHECK_THROWS_AS(modal_analysis(mass, stiffness, all_sparse), InputError);
  SparseMatrix wrong(29, 29);
  CHECK_THROWS_AS(modal_analysis(wrong, stiffness), InputError);
}
