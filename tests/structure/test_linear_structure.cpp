// LinearStructure: the one element classification and C(W), K(W) assembly both
// solvers use. Roles of each kind of element, the assembled matrices against the
// hand-built ones at two speeds, and the DOF unions.

#include "rub/structure/linear_structure.hpp"

#include <doctest/doctest.h>

#include <Eigen/Dense>

#include "rub/elements/damping.hpp"
#include "rub/elements/gyroscopic.hpp"
#include "rub/elements/loads.hpp"
#include "rub/elements/textbook.hpp"
#include "rub/model/dof_map.hpp"
#include "rub/model/error.hpp"

using namespace rub;

namespace {

// Four DOFs: a node "d" with x, y, rx, ry; K diagonal.
LinearModel model4() {
  Eigen::MatrixXd m = Eigen::Vector4d(2.0, 2.0, 0.1, 0.1).asDiagonal();
  Eigen::MatrixXd k = Eigen::Vector4d(1e4, 2e4, 3e2, 4e2).asDiagonal();
  k(0, 1) = k(1, 0) = 50.0;
  std::vector<DofInfo> dofs;
  for (const char* component : {"x", "y", "rx", "ry"}) {
    DofInfo d;
    d.node.assign("d");
    d.component.assign(component);
    dofs.push_back(d);
  }
  return LinearModel(m.sparseView(), k.sparseView(), DofMap(std::move(dofs)), std::nullopt, "m4");
}

double max_diff(const SparseMatrix& a, const Eigen::MatrixXd& b) {
  return (Eigen::MatrixXd(a) - b).cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("linear structure: roles, assembled C(W) and K(W), DOF unions") {
  const LinearModel model = model4();
  auto rayleigh = make_rayleigh_damping({0.5, 1e-3, ""}, model);
  auto dashpot = make_dashpot({1, kGround, 7.0, ""});
  auto gyro = make_gyroscopic({2, 3, 0.3, ""});
  auto unbalance = make_unbalance({0, 1, 1e-3, 0.0, ""});
  auto cubic = make_cubic_spring({0, 1, 1e6, ""});
  const LinearStructure s(model, {rayleigh.get(), dashpot.get(), gyro.get(), unbalance.get(),
                                  cubic.get()});

  CHECK(s.role(0) == ElementRole::folded);
  CHECK(s.role(1) == ElementRole::folded);
  CHECK(s.role(2) == ElementRole::speed_linear);
  CHECK(s.role(3) == ElementRole::load);
  CHECK(s.role(4) == ElementRole::nonlinear);
  CHECK(s.speed_dependent());
  CHECK(s.elements_with({ElementRole::load}) == std::vector<const Element*>{unbalance.get()});
  CHECK(s.elements_with({ElementRole::folded, ElementRole::speed_linear}).size() == 3);
  CHECK(s.dofs_of({ElementRole::nonlinear}) == std::vector<Index>{0, 1});
  CHECK(s.dofs_of({ElementRole::nonlinear, ElementRole::speed_linear}) ==
        std::vector<Index>{0, 1, 2, 3});

  const Eigen::MatrixXd m(model.mass()), k(model.stiffness());
  Eigen::MatrixXd c_folded = 0.5 * m + 1e-3 * k;
  c_folded(1, 1) += 7.0;
  for (double omega : {0.0, 250.0}) {
    Eigen::MatrixXd c = c_folded;
    c(2, 3) += 0.3 * omega;  // f_rx = -Ip W v_ry
    c(3, 2) -= 0.3 * omega;
    CHECK(max_diff(s.damping(omega), c) < 1e-12);
    CHECK(max_diff(s.stiffness(omega), k) < 1e-12);
  }
  CHECK(max_diff(s.folded_damping(), c_folded) < 1e-12);
  CHECK(max_diff(s.folded_stiffness(), Eigen::MatrixXd::Zero(4, 4)) == 0.0);

  // Without the gyroscopic element nothing depends on the speed.
  const LinearStructure plain(model, {rayleigh.get(), cubic.get()});
  CHECK_FALSE(plain.speed_dependent());
  CHECK(std::string_view(role_name(plain.role(1))) == "nonlinear");
}

TEST_CASE("linear structure: an element outside the model is bad input") {
  const LinearModel model = model4();
  auto dashpot = make_dashpot({6, kGround, 1.0, "[element 1]"});
  CHECK_THROWS_AS(LinearStructure(model, {dashpot.get()}), InputError);
}
