#include <doctest/doctest.h>

#include <Eigen/Dense>

#include "model_test_support.hpp"
#include "rub/model/model_writers.hpp"
#include "rub/model/readers.hpp"

using namespace rub;

TEST_CASE("a written Matrix Market file reads back to the same doubles") {
  Eigen::MatrixXd a = Eigen::MatrixXd::Random(7, 7);
  a = (a + a.transpose()).eval();
  a(2, 5) = a(5, 2) = 0.0;
  a(0, 0) = 1.0 / 3.0;
  a(6, 1) = a(1, 6) = -1e-300;
  const auto path = test::scratch_dir() / "w.mtx";
  write_matrix_market(path, a, "two\ncomment lines");
  const Eigen::MatrixXd back = Eigen::MatrixXd(read_matrix_market(path));
  CHECK((back - a).cwiseAbs().maxCoeff() == 0.0);
  CHECK(read_matrix_market(path).nonZeros() == 47);  // the two zeros are not stored
}

TEST_CASE("a written DOF map reads back with its labels and partitions") {
  const DofMap dofs({{"le", "x", Partition::blade, 3}, {"le", "y", Partition::blade, 3}, {"disk", "rz", Partition::rotor, -1},
                     {"c01", "x", Partition::casing, -1}, {"q1", "", Partition::other, -1}, {"q2", "", Partition::blade, 1}});
  const auto path = test::scratch_dir() / "w.csv";
  write_dof_csv(path, dofs);
  const DofMap back = read_dof_csv(path);
  REQUIRE(back.size() == dofs.size());
  for (Index i = 0; i < dofs.size(); ++i) {
    CHECK(back.label(i) == dofs.label(i));
    CHECK(back[i].partition == dofs[i].partition);
    CHECK(back[i].blade == dofs[i].blade);
  }
  CHECK(test::contains(test::input_error_of([&] { write_dof_csv(test::scratch_dir() / "no" / "x.csv", dofs); }),
                       "cannot be written"));
}
