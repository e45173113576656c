// LinearStructure: the one element classification and C(W), K(W) assembly both
// solvers use. Roles of each kind of element, the assembled matrices against the
// hand-built ones at two speeds, and the DOF unions.

#include "rub/structure/linear_structure.hpp"

#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>

#include "modal_ratios.hpp"
#include "rub/elements/damping.hpp"
#include "rub/elements/gyroscopic.hpp"
#include "rub/elements/loads.hpp"
#include "rub/elements/textbook.hpp"
#include "rub/model/dof_map.hpp"
#include "rub/model/error.hpp"

using namespace rub;

using rub::testing::modal_ratios;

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

namespace {

// A dashpot on DOF 0 whose coefficient starts to change at 2000 rad/s, above the
// speeds a probe looked at (0, 377, 1234.5), declaring the given dependence.
class LateDashpot final : public Element {
 public:
  explicit LateDashpot(SpeedDependence declared) : declared_(declared) {}
  std::span<const Index> dofs() const override { return dofs_; }
  Traits traits() const override {
    Traits t;
    t.linear = true;
    t.uses_velocity = true;
    t.speed = declared_;
    return t;
  }
  Status evaluate(const Step& step, ConstVec, ConstVec v, const History*, Vec force, Mat* dfdq,
                  Mat* dfdv, History*) const override {
    force[0] = -c(step.to.omega) * v[0];
    if (dfdq) dfdq->setZero();
    if (dfdv) (*dfdv)(0, 0) = -c(step.to.omega);
    return Status::ok;
  }
  bool linear_matrices(double omega, std::vector<Triplet>* damping,
                       std::vector<Triplet>*) const override {
    if (damping) damping->emplace_back(0, 0, c(omega));
    return true;
  }
  std::string describe() const override { return "late dashpot"; }
  static double c(double omega) { return 3.0 + (omega > 2000.0 ? 1e-3 * (omega - 2000.0) : 0.0); }

 private:
  SpeedDependence declared_;
  std::array<Index, 1> dofs_{0};
};

// K1 = 4 K0 at 1000 rad/s on model4's mass: every frequency doubles at the top speed.
LinearModel two_speed4() {
  const LinearModel base = model4();
  SpeedStiffness s;
  s.k1 = 4.0 * base.stiffness();
  s.omega0 = 0.0;
  s.omega1 = 1000.0;
  return LinearModel(base.mass(), base.stiffness(), base.dofs(), s, "m4 two speeds");
}

}  // namespace

TEST_CASE("linear structure: speed dependence is declared, and checked against the matrices") {
  const LinearModel model = model4();
  const LateDashpot exact(SpeedDependence::exact), folded(SpeedDependence::none);
  // The declaration decides: a dependence that starts above every probe speed is
  // still speed_linear (the probes at 0, 377 and 1234.5 rad/s folded it away).
  const LinearStructure s(model, {&exact});
  CHECK(s.role(0) == ElementRole::speed_linear);
  CHECK(s.speed_dependent());
  CHECK(Eigen::MatrixXd(s.damping(3000.0))(0, 0) == doctest::Approx(4.0));
  CHECK(element_is_speed_dependent(exact));
  CHECK_FALSE(element_is_speed_dependent(folded));
  // The check: the same element declared speed independent is caught at any
  // speed where its matrices move (debug builds run it at every speed asked for).
  CHECK(speed_declaration_mismatch(folded, 1234.5).empty());
  const std::string wrong = speed_declaration_mismatch(folded, 3000.0);
  CHECK(wrong.find("late dashpot declares its linear matrices independent of the speed") !=
        std::string::npos);
  CHECK(speed_declaration_mismatch(exact, 3000.0).empty());
  // The library's elements declare theirs: the gyroscopic element exact, damping
  // from K0 none, damping from K(W) refreshed.
  const LinearModel two = two_speed4();
  auto gyro = make_gyroscopic({2, 3, 0.3, ""});
  auto rest = make_modal_damping({.ratios = {0.02}}, two);
  auto current = make_modal_damping({.ratios = {0.02}, .current = true}, two);
  CHECK(gyro->traits().speed == SpeedDependence::exact);
  CHECK(rest->traits().speed == SpeedDependence::none);
  CHECK(current->traits().speed == SpeedDependence::refreshed);
  for (double omega : {0.0, 377.0, 1234.5, 5000.0}) {
    CHECK(speed_declaration_mismatch(*gyro, omega).empty());
    CHECK(speed_declaration_mismatch(*rest, omega).empty());
  }
  const LinearStructure roles(two, {gyro.get(), rest.get(), current.get()});
  CHECK(roles.role(0) == ElementRole::speed_linear);
  CHECK(roles.role(1) == ElementRole::folded);
  CHECK(roles.role(2) == ElementRole::refreshed);
  CHECK(std::string_view(role_name(roles.role(2))) == "refreshed");
  CHECK(roles.has_refreshed());
}

TEST_CASE("damping from K(W): a modal ratio holds at the top speed of a two-speed model") {
  const LinearModel model = two_speed4();
  const double top = model.speed_stiffness()->omega1;
  const Eigen::MatrixXd m(model.mass());
  const double zeta = 0.02, beta = 1e-4;
  auto modal_rest = make_modal_damping({.ratios = {zeta}}, model);
  auto modal_current = make_modal_damping({.ratios = {zeta}, .current = true}, model);
  auto rayleigh_current = make_rayleigh_damping({.beta = beta, .current = true}, model);
  const LinearStructure rest(model, {modal_rest.get()});
  const LinearStructure current(model, {modal_current.get()});
  const LinearStructure rayleigh(model, {rayleigh_current.get()});
  for (double omega : {0.0, 0.5 * top, top}) {
    CAPTURE(omega);
    const Eigen::MatrixXd k(current.stiffness(omega));
    const std::vector<double> z = modal_ratios(m, Eigen::MatrixXd(current.damping(omega)), k);
    REQUIRE(z.size() == 4);
    for (double zi : z) CHECK(zi == doctest::Approx(zeta).epsilon(1e-9));
    // Rayleigh beta K(W): each mode's ratio is beta w_i(W) / 2 at that speed.
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(k, m);
    const std::vector<double> zr = modal_ratios(m, Eigen::MatrixXd(rayleigh.damping(omega)), k);
    for (Index i = 0; i < 4; ++i)
      CHECK(zr[static_cast<size_t>(i)] ==
            doctest::Approx(0.5 * beta * std::sqrt(eig.eigenvalues()[i])).epsilon(1e-9));
  }
  // From K0 the ratios at the top speed are those at rest over the frequency ratio
  // (K1 = 4 K0: frequencies doubled, ratios halved).
  const std::vector<double> z =
      modal_ratios(m, Eigen::MatrixXd(rest.damping(top)), Eigen::MatrixXd(rest.stiffness(top)));
  for (double zi : z) CHECK(zi == doctest::Approx(0.5 * zeta).epsilon(1e-9));
  MESSAGE("modal ratio 0.02 at " << top << " rad/s: from K0 " << z[0] << ", from K(W) "
                                 << modal_ratios(m, Eigen::MatrixXd(current.damping(top)),
                                           Eigen::MatrixXd(current.stiffness(top)))[0]);
}
