#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "model_test_support.hpp"
#include "rub/model/linear_model.hpp"

using namespace rub;
using rub::test::contains;
using rub::test::input_error_of;

namespace {

SparseMatrix dense_to_sparse(const Eigen::MatrixXd& a) { return a.sparseView(); }

SparseMatrix diag(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Index>(values.size()));
  Index i = 0;
  for (double x : values) v(i++) = x;
  return dense_to_sparse(v.asDiagonal().toDenseMatrix());
}

DofMap two_dofs() { return DofMap(std::vector<DofInfo>{{"disk", "x"}, {"disk", "y"}}); }

std::string error_building(SparseMatrix m, SparseMatrix k, DofMap dofs,
                           std::optional<SpeedStiffness> speed = std::nullopt) {
  return input_error_of([&] { LinearModel(m, k, dofs, speed, "rotor.toml [model]"); });
}

}  // namespace

TEST_CASE("each LinearModel check raises an InputError naming the source and the entry") {
  const SparseMatrix m = diag({2.0, 2.0});
  const SparseMatrix k = dense_to_sparse((Eigen::MatrixXd(2, 2) << 4, -1, -1, 4).finished());
  CHECK_NOTHROW(LinearModel(m, k, two_dofs()));

  SparseMatrix rect(2, 3);
  rect.insert(0, 0) = 1.0;
  std::string e = error_building(rect, k, two_dofs());
  CHECK(contains(e, "rotor.toml [model]: mass is 2 x 3: must be square"));

  e = error_building(m, k,
                     DofMap(std::vector<DofInfo>{{"disk", "x"}, {"disk", "y"}, {"disk", "z"}}));
  CHECK(contains(e, "mass is 2 x 2 but the model has 3 DOFs"));
  e = error_building(m, diag({1.0, 1.0, 1.0}), two_dofs());
  CHECK(contains(e, "stiffness is 3 x 3 but the model has 2 DOFs"));

  SparseMatrix bad = k;
  bad.coeffRef(1, 0) = std::numeric_limits<double>::quiet_NaN();
  CHECK(contains(error_building(m, bad, two_dofs()), "stiffness entry (2, 1) is not finite"));
  bad = m;
  bad.coeffRef(0, 0) = std::numeric_limits<double>::infinity();
  CHECK(contains(error_building(bad, k, two_dofs()), "mass entry (1, 1) is not finite"));

  bad = k;
  bad.coeffRef(0, 1) = -1.1;
  e = error_building(m, bad, two_dofs());
  CHECK(contains(e, "stiffness is not symmetric"));
  CHECK(contains(e, "(1, 2)"));
  // Asymmetry below 1e-9 of the largest entry is rounding, accepted.
  bad.coeffRef(0, 1) = -1.0 - 1e-10;
  CHECK_NOTHROW(LinearModel(m, bad, two_dofs()));

  e = error_building(diag({2.0, 0.0}), k, two_dofs());
  CHECK(contains(e, "mass diagonal entry 2 (disk.y)"));
  CHECK(contains(e, "must be > 0"));
  CHECK(
      contains(error_building(diag({-1.0, 2.0}), k, two_dofs()), "mass diagonal entry 1 (disk.x)"));

  CHECK(contains(input_error_of([] { LinearModel(SparseMatrix(), SparseMatrix(), DofMap()); }),
                 "no DOFs"));
}

TEST_CASE("checks of the second stiffness and the modulus table") {
  const SparseMatrix m = diag({1.0, 1.0});
  const SparseMatrix k0 = diag({10.0, 20.0});
  SpeedStiffness s{diag({12.0, 26.0}), 100.0, 300.0, {}, {}};
  CHECK_NOTHROW(LinearModel(m, k0, two_dofs(), s));
  SpeedStiffness wrong = s;
  wrong.k1 = diag({1.0, 1.0, 1.0});
  CHECK(contains(error_building(m, k0, two_dofs(), wrong), "second-speed stiffness is 3 x 3"));
  wrong = s;
  wrong.omega1 = -100.0;  // the same omega^2
  CHECK(contains(error_building(m, k0, two_dofs(), wrong), "the two stiffness speeds must differ"));
  wrong = s;
  wrong.modulus_omega = {0.0, 100.0};
  wrong.modulus_factor = {1.0};
  CHECK(contains(error_building(m, k0, two_dofs(), wrong), "differ in length"));
  wrong.modulus_factor = {1.0, 0.0};
  CHECK(contains(error_building(m, k0, two_dofs(), wrong), "modulus factor 2 must be > 0"));
  wrong.modulus_omega = {100.0, 100.0};
  wrong.modulus_factor = {1.0, 0.9};
  CHECK(contains(error_building(m, k0, two_dofs(), wrong), "speeds must increase"));
  // The factor scales the blade partitions by default: a model without any is an error,
  // not a factor silently applied to nothing (or to everything).
  wrong.modulus_omega = {0.0, 100.0};
  CHECK(contains(error_building(m, k0, two_dofs(), wrong),
                 "scales the partitions [blade] but no DOF of the model is in them"));
  wrong.modulus_partitions = {"rotor", "bladeX"};
  CHECK(contains(error_building(m, k0, two_dofs(), wrong), "modulus partition 'bladeX'"));
  wrong.modulus_partitions = {"other"};
  CHECK_NOTHROW(LinearModel(m, k0, two_dofs(), wrong));
}

TEST_CASE("square-law K(omega) against the closed form at three speeds") {
  // K(W) = K0 + (W^2 - W0^2) / (W1^2 - W0^2) (K1 - K0), W0 = 100, W1 = 300.
  const SparseMatrix m = diag({1.0, 1.0});
  const Eigen::MatrixXd k0 = (Eigen::MatrixXd(2, 2) << 10.0, -2.0, -2.0, 20.0).finished();
  const Eigen::MatrixXd k1 = (Eigen::MatrixXd(2, 2) << 12.0, -3.0, -3.0, 26.0).finished();
  const LinearModel model(m, k0.sparseView(), two_dofs(),
                          SpeedStiffness{k1.sparseView(), 100.0, 300.0, {}, {}});
  CHECK(model.speed_dependent());
  for (const double w : {0.0, 200.0, 400.0}) {
    const double s = (w * w - 1.0e4) / (9.0e4 - 1.0e4);  // -1/8, 3/8, 15/8
    const Eigen::MatrixXd expected = k0 + s * (k1 - k0);
    CHECK(model.square_law_weight(w) == doctest::Approx(s).epsilon(1e-15));
    CHECK((Eigen::MatrixXd(model.stiffness_at(w)) - expected).cwiseAbs().maxCoeff() < 1e-13);
  }
  CHECK(Eigen::MatrixXd(model.stiffness_at(100.0)) == k0);
  CHECK((Eigen::MatrixXd(model.stiffness_at(300.0)) - k1).cwiseAbs().maxCoeff() < 1e-13);
  // Not speed dependent: K0 at every speed, weight 0, factor 1.
  const LinearModel fixed(m, k0.sparseView(), two_dofs());
  CHECK(Eigen::MatrixXd(fixed.stiffness_at(500.0)) == k0);
  CHECK(fixed.square_law_weight(500.0) == 0.0);
  CHECK(fixed.modulus_factor(500.0) == 1.0);
}

TEST_CASE("the modulus factor interpolates its table and is held outside it") {
  const SparseMatrix m = diag({1.0, 1.0});
  const Eigen::MatrixXd k0 = (Eigen::MatrixXd(2, 2) << 10.0, -2.0, -2.0, 20.0).finished();
  const Eigen::MatrixXd k1 = (Eigen::MatrixXd(2, 2) << 12.0, -3.0, -3.0, 26.0).finished();
  SpeedStiffness s{k1.sparseView(), 0.0, 200.0, {50.0, 100.0, 200.0}, {1.0, 0.9, 0.7}, {"all"}};
  const LinearModel model(m, k0.sparseView(), two_dofs(), s);
  CHECK(model.modulus_factor(0.0) == 1.0);
  CHECK(model.modulus_factor(75.0) == doctest::Approx(0.95).epsilon(1e-15));
  CHECK(model.modulus_factor(150.0) == doctest::Approx(0.8).epsilon(1e-15));
  CHECK(model.modulus_factor(1000.0) == 0.7);
  // K(W) = f_E(W) [K0 + s(W) (K1 - K0)] at W = 150: s = 22500/40000.
  const Eigen::MatrixXd expected = 0.8 * (k0 + (22500.0 / 40000.0) * (k1 - k0));
  CHECK((Eigen::MatrixXd(model.stiffness_at(150.0)) - expected).cwiseAbs().maxCoeff() < 1e-13);
}

namespace {

// A Jeffcott rotor (rotor.x, rotor.y on a shaft, 10 kg, 1e6 N/m) and one blade
// partition of two tip DOFs (1 kg, 4e6 and 9e6 N/m, coupled by -1e6 N/m), with no
// stiffness between them: the paper's dynamic blades, joined to the rotor only by
// contact. K1 at 1000 rad/s stiffens the blade (centrifugal) and leaves the rotor.
LinearModel rotor_and_blade(std::vector<std::string> partitions) {
  const SparseMatrix m = diag({10.0, 10.0, 1.0, 1.0});
  Eigen::MatrixXd k0 = Eigen::MatrixXd::Zero(4, 4);
  k0(0, 0) = k0(1, 1) = 1.0e6;
  k0.block(2, 2, 2, 2) << 4.0e6, -1.0e6, -1.0e6, 9.0e6;
  Eigen::MatrixXd k1 = k0;
  k1.block(2, 2, 2, 2) *= 1.21;
  std::vector<DofInfo> d{{"rotor", "x", Partition::rotor, -1},
                         {"rotor", "y", Partition::rotor, -1},
                         {"tip", "x", Partition::blade, 1},
                         {"tip", "y", Partition::blade, 1}};
  SpeedStiffness s{k1.sparseView(), 0.0, 1000.0, {0.0, 1000.0}, {1.0, 0.81}, std::move(partitions)};
  return LinearModel(m, k0.sparseView(), DofMap(std::move(d)), s);
}

// Natural frequencies (rad/s, ascending) of (K(omega), M).
Eigen::VectorXd frequencies(const LinearModel& model, double omega) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(
      Eigen::MatrixXd(model.stiffness_at(omega)), Eigen::MatrixXd(model.mass()));
  return eig.eigenvalues().cwiseSqrt();
}

}  // namespace

TEST_CASE("the modulus factor scales the blade partitions only: the rotor's frequencies stay") {
  // Paper, speed-dependent blades: the interpolated blade stiffness times E(W)/E0.
  // At 1000 rad/s: blade K = 0.81 * 1.21 K0_blade, so the blade frequencies are
  // 0.9 * 1.1 = 0.99 of those at rest, and the rotor's (316.2 rad/s) do not move.
  const LinearModel model = rotor_and_blade({"blade"});
  CHECK(model.modulus_dof_count() == 2);
  CHECK(!model.modulus_coupled());
  CHECK(!model.modulus_scales(0));
  CHECK(model.modulus_scales(3));
  const Eigen::VectorXd rest = frequencies(model, 0.0), top = frequencies(model, 1000.0);
  CHECK(rest(0) == doctest::Approx(316.2277660168379).epsilon(1e-12));
  CHECK(rest(1) == doctest::Approx(316.2277660168379).epsilon(1e-12));
  CHECK(top(0) == doctest::Approx(rest(0)).epsilon(1e-12));
  CHECK(top(1) == doctest::Approx(rest(1)).epsilon(1e-12));
  CHECK(top(2) == doctest::Approx(0.99 * rest(2)).epsilon(1e-12));
  CHECK(top(3) == doctest::Approx(0.99 * rest(3)).epsilon(1e-12));
  // Half way in the table (500 rad/s): f_E = 0.905, s = 1/4.
  const double f = 0.905, s = 0.25;
  const Eigen::VectorXd mid = frequencies(model, 500.0);
  CHECK(mid(0) == doctest::Approx(rest(0)).epsilon(1e-12));
  CHECK(mid(3) == doctest::Approx(std::sqrt(f * (1.0 + 0.21 * s)) * rest(3)).epsilon(1e-12));

  // The same table on "all" (the behaviour before partitions): the rotor moves too.
  const LinearModel all = rotor_and_blade({"all"});
  CHECK(frequencies(all, 1000.0)(0) == doctest::Approx(0.9 * rest(0)).epsilon(1e-12));
  // Naming the rotor instead: only the rotor moves (the square law still stiffens the blade).
  const LinearModel rotor = rotor_and_blade({"rotor"});
  const Eigen::VectorXd r = frequencies(rotor, 1000.0);
  CHECK(r(0) == doctest::Approx(0.9 * rest(0)).epsilon(1e-12));
  CHECK(r(3) == doctest::Approx(1.1 * rest(3)).epsilon(1e-12));
  // A blade by number selects it; another number selects nothing.
  CHECK(rotor_and_blade({"blade1"}).modulus_dof_count() == 2);
  CHECK(contains(input_error_of([] { rotor_and_blade({"blade2"}); }), "no DOF of the model"));
}

TEST_CASE("couplings between a scaled and an unscaled partition scale by sqrt(f_E)") {
  // K(W) = D K_int D: symmetric, positive definite, coupling entries * sqrt(f_E).
  const SparseMatrix m = diag({1.0, 1.0});
  const Eigen::MatrixXd k0 = (Eigen::MatrixXd(2, 2) << 10.0, -4.0, -4.0, 20.0).finished();
  std::vector<DofInfo> d{{"disk", "x", Partition::rotor, -1}, {"tip", "x", Partition::blade, 3}};
  SpeedStiffness s{k0.sparseView(), 0.0, 1.0, {0.0, 100.0}, {1.0, 0.64}, {"blade"}};
  const LinearModel model(m, k0.sparseView(), DofMap(std::move(d)), s);
  CHECK(model.modulus_coupled());
  const Eigen::MatrixXd k = Eigen::MatrixXd(model.stiffness_at(100.0));
  CHECK(k(0, 0) == doctest::Approx(10.0).epsilon(1e-15));
  CHECK(k(1, 1) == doctest::Approx(0.64 * 20.0).epsilon(1e-15));
  CHECK(k(0, 1) == doctest::Approx(0.8 * -4.0).epsilon(1e-15));
  CHECK(k(1, 0) == doctest::Approx(0.8 * -4.0).epsilon(1e-15));
  // add_stiffness_product is the same operator.
  const Eigen::Vector2d q(0.3, -1.7);
  Eigen::VectorXd out = Eigen::VectorXd::Constant(2, 1.0);
  model.add_stiffness_product(100.0, q, out);
  CHECK((out - (Eigen::Vector2d::Ones() + k * q)).cwiseAbs().maxCoeff() < 1e-13);
}
