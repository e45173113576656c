#include <doctest/doctest.h>

#include <Eigen/Dense>

#include "cyclic_test_model.hpp"
#include "model_test_support.hpp"
#include "rub/model/sparse_cholesky.hpp"
#include "rub/model/sparse_eigen.hpp"

using namespace rub;

namespace {

Eigen::VectorXd dense_lambda(const SparseMatrix& k, const SparseMatrix& m) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> s{Eigen::MatrixXd(k), Eigen::MatrixXd(m)};
  return s.eigenvalues();
}

}  // namespace

TEST_CASE("shift-invert Lanczos gives the lowest eigenpairs of the dense solver, M-orthonormal") {
  const test::CyclicModel c = test::cyclic_model(12, 6);
  SparseEigenOptions o;
  o.count = 10;
  const SparseEigenResult r = lowest_eigenpairs(c.stiffness, c.mass, o);
  const Eigen::VectorXd exact = dense_lambda(c.stiffness, c.mass);
  REQUIRE(r.lambda.size() == 10);
  for (Index j = 0; j < 10; ++j) CHECK(std::abs(r.lambda(j) - exact(j)) <= 1e-10 * exact(j));
  const Eigen::MatrixXd g = r.vectors.transpose() * (c.mass * r.vectors);
  CHECK((g - Eigen::MatrixXd::Identity(10, 10)).cwiseAbs().maxCoeff() < 1e-10);
  const Eigen::MatrixXd residual = c.stiffness * r.vectors - c.mass * r.vectors * r.lambda.asDiagonal();
  CHECK(residual.norm() <= 1e-8 * exact(9));
  CHECK(r.shift == 0.0);
  CHECK(r.factorisations == 1);

  // The same with a factorisation the caller holds.
  const SparseCholesky factor(c.stiffness);
  const SparseEigenResult again = lowest_eigenpairs(c.stiffness, c.mass, factor, 0.0, o);
  CHECK((again.lambda - r.lambda).cwiseAbs().maxCoeff() <= 1e-10 * exact(9));
}

TEST_CASE("a free-free model: the shift goes below zero and the rigid-body mode comes out at zero") {
  const test::CyclicModel c = test::cyclic_model(12, 6, false);
  SparseEigenOptions o;
  o.count = 4;
  const SparseEigenResult r = lowest_eigenpairs(c.stiffness, c.mass, o);
  CHECK(r.shift < 0.0);
  CHECK(r.factorisations >= 2);
  const Eigen::VectorXd exact = dense_lambda(c.stiffness, c.mass);
  CHECK(std::abs(r.lambda(0)) <= 1e-9 * exact(1));
  for (Index j = 1; j < 4; ++j) CHECK(std::abs(r.lambda(j) - exact(j)) <= 1e-10 * exact(j));
}

TEST_CASE("sparse eigensolver options and sizes are checked") {
  const test::CyclicModel c = test::cyclic_model(4, 2);
  SparseEigenOptions o;
  o.count = 0;
  CHECK(test::contains(test::input_error_of([&] { lowest_eigenpairs(c.stiffness, c.mass, o); }), "count = 0"));
  o.count = static_cast<int>(c.stiffness.rows()) - 1;
  CHECK(test::contains(test::input_error_of([&] { lowest_eigenpairs(c.stiffness, c.mass, o); }), "at most n - 2"));
  o.count = 2;
  o.tolerance = 0.0;
  CHECK(test::contains(test::input_error_of([&] { lowest_eigenpairs(c.stiffness, c.mass, o); }), "tolerance"));
  o.tolerance = 1e-10;
  const SparseMatrix small = c.mass.topLeftCorner(4, 4);
  CHECK(test::contains(test::input_error_of([&] { lowest_eigenpairs(c.stiffness, small, o); }), "one size"));
}
