#include <doctest/doctest.h>

#include <Eigen/Dense>

#include "cyclic_test_model.hpp"
#include "rub/model/sparse_cholesky.hpp"

using namespace rub;

TEST_CASE("sparse Cholesky solves a positive definite system as the dense LLT does, to 1e-12") {
  const test::CyclicModel c = test::cyclic_model(6, 5);
  const SparseCholesky factor(c.stiffness);
  REQUIRE(factor.ok());
  CHECK(factor.rows() == c.stiffness.rows());
  CHECK(factor.factor_nonzeros() >= c.stiffness.rows());
  const Eigen::MatrixXd dense = Eigen::MatrixXd(c.stiffness);
  Eigen::MatrixXd b = Eigen::MatrixXd::Random(dense.rows(), 3);
  const Eigen::MatrixXd expected = dense.llt().solve(b);
  const Eigen::MatrixXd x = factor.solve(b);
  CHECK((x - expected).norm() <= 1e-12 * expected.norm());
  Eigen::VectorXd one(dense.rows());
  factor.solve(b.col(1).data(), one.data());
  CHECK((one - expected.col(1)).norm() <= 1e-12 * expected.col(1).norm());
  // Only the lower triangle is read: an upper triangle of garbage changes nothing.
  SparseMatrix lower = c.stiffness.triangularView<Eigen::Lower>();
  lower.makeCompressed();
  const SparseCholesky from_lower(lower);
  REQUIRE(from_lower.ok());
  CHECK((from_lower.solve(b) - expected).norm() <= 1e-12 * expected.norm());
}

TEST_CASE("sparse Cholesky refuses an indefinite and a singular matrix") {
  const test::CyclicModel c = test::cyclic_model(6, 5);
  SparseMatrix shifted = c.stiffness - 1.0e6 * c.mass;  // above the lowest eigenvalues
  shifted.makeCompressed();
  CHECK_FALSE(SparseCholesky(shifted).ok());
  const test::CyclicModel free = test::cyclic_model(6, 5, false);  // rigid rotation: singular
  CHECK_FALSE(SparseCholesky(free.stiffness).ok());
}
