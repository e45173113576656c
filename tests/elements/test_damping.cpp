// Rayleigh and modal damping as linear elements.
#include "rub/elements/damping.hpp"

#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>

#include "element_test_support.hpp"
#include "gradient_check.hpp"
#include "map_params.hpp"
#include "modal_ratios.hpp"
#include "rub/elements/factory.hpp"

using namespace rub;
using namespace rub::testing;

using rub::testing::modal_ratios;

namespace {

// A three-mass chain fixed at one end.
LinearModel chain() {
  Eigen::MatrixXd m = Eigen::Vector3d(2.0, 1.0, 3.0).asDiagonal();
  Eigen::MatrixXd k(3, 3);
  k << 3e4, -1e4, 0, -1e4, 3e4, -2e4, 0, -2e4, 2e4;
  return model_of({"a.x", "b.x", "c.x"}, m, k);
}

Eigen::MatrixXd dense_c(const Element& e, Index n) {
  std::vector<Triplet> t;
  REQUIRE(e.linear_matrices(0.0, &t, nullptr));
  SparseMatrix c(n, n);
  c.setFromTriplets(t.begin(), t.end());
  return Eigen::MatrixXd(c);
}

}  // namespace

TEST_CASE("Rayleigh damping: C = alpha M + beta K0 through evaluate and linear_matrices") {
  const LinearModel model = chain();
  auto d = make_rayleigh_damping({.alpha = 0.5, .beta = 2e-4}, model);
  CHECK(d->traits().linear);
  CHECK(d->traits().uses_velocity);
  const Eigen::MatrixXd expected =
      0.5 * Eigen::MatrixXd(model.mass()) + 2e-4 * Eigen::MatrixXd(model.stiffness());
  const Eigen::MatrixXd c = dense_c(*d, 3);
  CHECK((c - expected).cwiseAbs().maxCoeff() < 1e-12 * expected.cwiseAbs().maxCoeff());
  REQUIRE(d->dofs().size() == 3);

  Eigen::VectorXd q = Eigen::Vector3d(0.1, -0.2, 0.3), v = Eigen::Vector3d(1.0, -2.0, 0.5);
  const Eigen::VectorXd f = force_of(*d, step_at(0, 0, 0), q, v);
  CHECK((f + expected * v).norm() < 1e-12 * (expected * v).norm());
  const auto r = check_gradients(*d, step_at(0, 0, 0), q, v);
  INFO(r.message);
  CHECK(r.ok(1e-8));
}

TEST_CASE("modal damping gives each mode its ratio") {
  const LinearModel model = chain();
  const Eigen::MatrixXd m(model.mass()), k(model.stiffness());
  SUBCASE("one ratio for every mode") {
    auto d = make_modal_damping({.ratios = {0.02}}, model);
    const auto z = modal_ratios(m, dense_c(*d, 3), k);
    REQUIRE(z.size() == 3);
    for (double zi : z) CHECK(zi == doctest::Approx(0.02).epsilon(1e-9));
  }
  SUBCASE("a list for the lowest modes; the rest undamped") {
    auto d = make_modal_damping({.ratios = {0.01, 0.05}}, model);
    const auto z = modal_ratios(m, dense_c(*d, 3), k);
    REQUIRE(z.size() == 3);
    CHECK(z[0] == doctest::Approx(0.01).epsilon(1e-9));
    CHECK(z[1] == doctest::Approx(0.05).epsilon(1e-9));
    CHECK(std::abs(z[2]) < 1e-9);
  }
  SUBCASE("evaluate agrees with the matrix") {
    auto d = make_modal_damping({.ratios = {0.03}}, model);
    const Eigen::MatrixXd c = dense_c(*d, 3);
    CHECK((c - c.transpose()).cwiseAbs().maxCoeff() < 1e-12 * c.cwiseAbs().maxCoeff());
    Eigen::VectorXd q = Eigen::Vector3d::Zero(), v = Eigen::Vector3d(0.3, 0.1, -0.7);
    CHECK((force_of(*d, step_at(0, 0, 0), q, v) + c * v).norm() < 1e-12 * (c * v).norm());
  }
}

TEST_CASE("make_damping reads [damping] and names bad keys") {
  const LinearModel model = chain();
  MapParams p("[damping]");
  p.set("rayleigh", MapParams().set("alpha", 0.0).set("beta", 3e-4));
  auto list = make_damping(p, model);
  REQUIRE(list.size() == 1);
  CHECK(list[0]->traits().linear);

  MapParams modal("[damping]");
  modal.set("modal", std::vector<double>{0.01, 0.02, 0.03});
  REQUIRE(make_damping(modal, model).size() == 1);
  MapParams single("[damping]");
  single.set("modal", 0.01);
  REQUIRE(make_damping(single, model).size() == 1);

  MapParams bad("[damping]");
  bad.set("modal", -0.1);
  CHECK_THROWS_WITH_AS(make_damping(bad, model), doctest::Contains("[damping] modal = -0.1"),
                       InputError);
  MapParams bad_beta("[damping]");
  bad_beta.set("rayleigh", MapParams().set("beta", -1.0));
  CHECK_THROWS_WITH_AS(make_damping(bad_beta, model), doctest::Contains("beta = -1: must be >= 0"),
                       InputError);
  CHECK(make_damping(MapParams("[damping]"), model).empty());
}
