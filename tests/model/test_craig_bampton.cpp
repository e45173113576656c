#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <algorithm>

#include "cyclic_test_model.hpp"
#include "model_test_support.hpp"
#include "rub/model/craig_bampton.hpp"
#include "rub/model/sparse_cholesky.hpp"

using namespace rub;

namespace {

Eigen::VectorXd dense_lambda(const Eigen::MatrixXd& k, const Eigen::MatrixXd& m) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> s(k, m);
  return s.eigenvalues();
}

double worst_error(const Eigen::VectorXd& reduced, const Eigen::VectorXd& full, Index count) {
  double worst = 0.0;
  for (Index j = 0; j < count; ++j) worst = std::max(worst, std::abs(reduced(j) - full(j)) / full(j));
  return worst;
}

CraigBamptonReduction reduce(const test::CyclicModel& c, int modes) {
  CraigBamptonOptions o;
  o.modes = modes;
  return craig_bampton(c.mass, c.stiffness, c.tips, o);
}

}  // namespace

TEST_CASE("reduced frequencies are never below the full ones, and converge with the mode count") {
  const test::CyclicModel c = test::cyclic_model(12, 8);
  const Eigen::VectorXd full = dense_lambda(Eigen::MatrixXd(c.stiffness), Eigen::MatrixXd(c.mass));
  double previous = 1.0;
  for (int m : {4, 12, 24}) {
    const CraigBamptonReduction r = reduce(c, m);
    REQUIRE(r.size() == 12 + m);
    const Eigen::VectorXd red = dense_lambda(r.stiffness, r.mass);
    for (Index j = 0; j < red.size(); ++j) CHECK(red(j) >= full(j) * (1.0 - 1e-11));
    const double worst = worst_error(red, full, 12);
    CHECK(worst < previous);
    previous = worst;
  }
  CHECK(previous < 1e-2);  // the lowest 12 (the first family) with 24 modes: 4.7e-3
}

TEST_CASE("static flexibility at the boundary: reduced = full to 1e-9") {
  const test::CyclicModel c = test::cyclic_model(12, 8);
  const CraigBamptonReduction r = reduce(c, 6);
  const SparseCholesky factor(c.stiffness);
  const auto error = static_flexibility_error(factor, r);
  REQUIRE(error.has_value());
  CHECK(*error < 1e-9);
  // Independently: the boundary block of the dense inverse against the inverse of K_r,bb.
  const Eigen::MatrixXd inverse = Eigen::MatrixXd(c.stiffness).inverse();
  const Index nb = static_cast<Index>(c.tips.size());
  Eigen::MatrixXd full(nb, nb);
  for (Index a = 0; a < nb; ++a)
    for (Index b = 0; b < nb; ++b) full(a, b) = inverse(c.tips[static_cast<size_t>(a)], c.tips[static_cast<size_t>(b)]);
  const Eigen::MatrixXd reduced = r.stiffness.topLeftCorner(nb, nb).inverse();
  CHECK((reduced - full).cwiseAbs().maxCoeff() <= 1e-9 * full.cwiseAbs().maxCoeff());
}

TEST_CASE("the reduced matrices: K_qq = diag(lambda), M_qq = I, K_bq = 0, and T^T K T gives K_r") {
  const test::CyclicModel c = test::cyclic_model(6, 8);
  const CraigBamptonReduction r = reduce(c, 10);
  const Index nb = 6, m = 10;
  CHECK(r.modes() == 10);
  CHECK(r.interface_lambda.size() >= 10);
  CHECK(r.stiffness.topRightCorner(nb, m).cwiseAbs().maxCoeff() == 0.0);
  for (Index j = 0; j < m; ++j) CHECK(r.stiffness(nb + j, nb + j) == r.interface_lambda(j));
  CHECK((r.mass.bottomRightCorner(m, m) - Eigen::MatrixXd::Identity(m, m)).cwiseAbs().maxCoeff() < 1e-10);
  CHECK((r.mass - r.mass.transpose()).cwiseAbs().maxCoeff() == 0.0);
  const Eigen::MatrixXd projected = project(r, c.stiffness);
  const double scale = r.stiffness.cwiseAbs().maxCoeff();
  CHECK((projected - r.stiffness).cwiseAbs().maxCoeff() <= 1e-9 * scale);
  CHECK((project(r, c.mass) - r.mass).cwiseAbs().maxCoeff() <= 1e-12 * r.mass.cwiseAbs().maxCoeff());
  // The first reduced mode expanded to the full model is the full first mode (to the reduction's error).
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> rs(r.stiffness, r.mass);
  const Eigen::VectorXd u = expand(r, rs.eigenvectors().col(0)).col(0);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> fs(Eigen::MatrixXd(c.stiffness), Eigen::MatrixXd(c.mass));
  const Eigen::VectorXd v = fs.eigenvectors().col(0);
  const double cosine = std::abs(u.dot(c.mass * v)) / std::sqrt(u.dot(c.mass * u) * v.dot(c.mass * v));
  CHECK(cosine > 1.0 - 1e-3);  // 1.3e-4 (the reduction error of a 10-mode basis)
}

TEST_CASE("a cut at a gap keeps degenerate pairs degenerate; a cut inside a pair is warned about") {
  const test::CyclicModel c = test::cyclic_model(12, 8);
  // Find a clean cut and a cut inside a pair in the fixed-interface spectrum.
  const CraigBamptonReduction probe = reduce(c, 14);
  const Eigen::VectorXd& l = probe.interface_lambda;
  int inside = -1, clean = -1;
  for (int m = 4; m + 1 < l.size(); ++m) {
    const double gap = (std::sqrt(l(m)) - std::sqrt(l(m - 1))) / std::sqrt(l(m));
    if (gap < 1e-9 && inside < 0) inside = m;
    if (gap > 1e-3 && clean < 0) clean = m;
  }
  REQUIRE(inside > 0);
  REQUIRE(clean > 0);

  const CraigBamptonReduction good = reduce(c, clean);
  CHECK(good.warnings.empty());
  const Eigen::VectorXd red = dense_lambda(good.stiffness, good.mass);
  // Full pairs: ND 1..5 of the 12-sector model come in pairs; the reduced ones stay pairs.
  const Eigen::VectorXd full = dense_lambda(Eigen::MatrixXd(c.stiffness), Eigen::MatrixXd(c.mass));
  int pairs = 0;
  for (Index j = 0; j + 1 < 12; ++j)
    if (std::abs(full(j + 1) - full(j)) < 1e-9 * full(j)) {
      ++pairs;
      CHECK(std::abs(red(j + 1) - red(j)) <= 1e-9 * red(j));
    }
  CHECK(pairs == 5);

  const CraigBamptonReduction bad = reduce(c, inside);
  REQUIRE(bad.warnings.size() == 1);
  CHECK(test::contains(bad.warnings[0], "m = " + std::to_string(inside)));
  CHECK(test::contains(bad.warnings[0], "degenerate pair"));
  CHECK(test::contains(bad.warnings[0], "clean cuts nearby"));
}

TEST_CASE("a free-free model reduces; its static flexibility does not exist and is not inverted") {
  const test::CyclicModel c = test::cyclic_model(12, 6, false);
  const CraigBamptonReduction r = reduce(c, 8);
  const Eigen::VectorXd red = dense_lambda(r.stiffness, r.mass);
  const Eigen::VectorXd full = dense_lambda(Eigen::MatrixXd(c.stiffness), Eigen::MatrixXd(c.mass));
  CHECK(std::abs(red(0)) <= 1e-9 * full(1));  // the rigid rotation stays a zero mode
  for (Index j = 1; j < 6; ++j) CHECK(red(j) >= full(j) * (1.0 - 1e-11));
  const SparseCholesky factor(c.stiffness);
  CHECK_FALSE(factor.ok());
  CHECK_FALSE(static_flexibility_error(factor, r).has_value());
}

TEST_CASE("Guyan (no interface modes) and the reduced DOF map keep the labels") {
  const test::CyclicModel c = test::cyclic_model(4, 3);
  const CraigBamptonReduction g = reduce(c, 0);
  CHECK(g.size() == 4);
  CHECK(g.warnings.empty());
  const CraigBamptonReduction r = reduce(c, 3);
  const DofMap map = reduced_dof_map(c.dofs, r, Partition::blade, 2);
  REQUIRE(map.size() == 7);
  CHECK(map.label(0) == "b1_3.x");
  CHECK(map[0].partition == Partition::blade);
  CHECK(map[0].blade == 1);
  CHECK(map.label(3) == "b4_3.x");
  CHECK(map.label(4) == "q1");
  CHECK(map.label(6) == "q3");
  CHECK(map[6].partition == Partition::blade);
  CHECK(map[6].blade == 2);
  CHECK(reduced_dof_map(c.dofs, r)[5].partition == Partition::other);
}

TEST_CASE("bad reductions are InputErrors naming the problem") {
  const test::CyclicModel c = test::cyclic_model(4, 3);
  CraigBamptonOptions o;
  o.modes = 2;
  auto error = [&](std::vector<Index> b) {
    return test::input_error_of([&] { craig_bampton(c.mass, c.stiffness, b, o); });
  };
  CHECK(test::contains(error({}), "boundary is empty"));
  CHECK(test::contains(error({3, 3}), "given twice"));
  CHECK(test::contains(error({3, 99}), "outside the model"));
  o.modes = 13;
  CHECK(test::contains(error({3, 7}), "interface modes"));
  o.modes = -1;
  CHECK(test::contains(error({3}), "must be >= 0"));
  // Two separate free chains, boundary on one: the other one is not held.
  o.modes = 1;
  SparseMatrix k(6, 6), m(6, 6);
  std::vector<Eigen::Triplet<double>> kt, mt;
  for (int i = 0; i < 6; ++i) mt.emplace_back(i, i, 1.0);
  for (int a : {0, 1, 3, 4}) {
    kt.emplace_back(a, a, 1.0);
    kt.emplace_back(a + 1, a + 1, 1.0);
    kt.emplace_back(a, a + 1, -1.0);
    kt.emplace_back(a + 1, a, -1.0);
  }
  k.setFromTriplets(kt.begin(), kt.end());
  m.setFromTriplets(mt.begin(), mt.end());
  k.makeCompressed();
  CHECK(test::contains(test::input_error_of([&] { craig_bampton(m, k, {0}, o); }), "K_ii is singular"));
}
