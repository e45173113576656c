#pragma once
// Small models and test elements for the harmonic-balance tests: dense
// matrices turned into a LinearModel, a non-linear damper that depends on q, v
// and the speed (exercises the velocity and d/domega parts of the AFT
// Jacobian), and an elasto-plastic (Jenkins) element with history.

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <cmath>
#include <memory>
#include <vector>

#include "rub/elements/element.hpp"
#include "rub/elements/textbook.hpp"
#include "rub/model/dof_map.hpp"
#include "rub/model/linear_model.hpp"

namespace rub::test {

inline LinearModel dense_model(const Eigen::MatrixXd& m, const Eigen::MatrixXd& k) {
  std::vector<DofInfo> dofs;
  for (Index i = 0; i < m.rows(); ++i) {
    DofInfo d;
    d.node = std::string("q").append(std::to_string(i + 1));
    dofs.push_back(d);
  }
  return LinearModel(m.sparseView(), k.sparseView(), DofMap(std::move(dofs)), std::nullopt,
                     "test model");
}

// The Duffing oscillator of the HB tests: q'' + 0.05 q' + q + 0.1 q^3 = 0.18 cos(W t),
// whose curve over W in [0.8, 1.6] folds twice (an unstable middle branch).
struct Duffing {
  LinearModel model =
      dense_model(Eigen::MatrixXd::Identity(1, 1), Eigen::MatrixXd::Identity(1, 1));
  std::unique_ptr<Element> cubic = make_cubic_spring({0, kGround, 0.1, ""});
  std::unique_ptr<Element> damper = make_dashpot({0, kGround, 0.05, ""});
  std::unique_ptr<Element> load = make_harmonic_force({0, 0.18, 1.0, 0.0, ""});
  std::vector<const Element*> elements() const { return {cubic.get(), damper.get(), load.get()}; }
};

// f = -c * (omega / omega_ref) * q^2 * v on one DOF (a speed-dependent van der
// Pol-like damper): non-linear, uses velocity, depends explicitly on omega.
class SpeedDamper final : public Element {
 public:
  SpeedDamper(Index dof, double c, double omega_ref) : dof_{dof}, c_(c), w_(omega_ref) {}
  std::span<const Index> dofs() const override { return {dof_.data(), 1}; }
  Traits traits() const override {
    Traits t;
    t.uses_velocity = true;
    return t;
  }
  Status evaluate(const Step& step, ConstVec q, ConstVec v, const History*, Vec force, Mat* dfdq,
                  Mat* dfdv, History*) const override {
    const double g = c_ * step.to.omega / w_;
    force[0] = -g * q[0] * q[0] * v[0];
    if (dfdq) (*dfdq)(0, 0) = -2.0 * g * q[0] * v[0];
    if (dfdv) (*dfdv)(0, 0) = -g * q[0] * q[0];
    return Status::ok;
  }

 private:
  std::array<Index, 1> dof_;
  double c_, w_;
};

// Jenkins element: a spring k in series with a Coulomb slider of strength fs,
// to ground. History: the slider position s. f = -k (q - s), |k (q - s)| <= fs.
class Jenkins final : public Element {
 public:
  struct Slip final : History {
    double s = 0.0;
    std::unique_ptr<History> clone() const override { return std::make_unique<Slip>(*this); }
    void assign(const History& o) override { s = static_cast<const Slip&>(o).s; }
    void save(std::vector<double>* out) const override { out->push_back(s); }
    void load(std::span<const double> in) override { s = in[0]; }
  };
  Jenkins(Index dof, double k, double fs) : dof_{dof}, k_(k), fs_(fs) {}
  std::span<const Index> dofs() const override { return {dof_.data(), 1}; }
  Traits traits() const override {
    Traits t;
    t.has_history = true;
    t.smooth = false;
    return t;
  }
  std::unique_ptr<History> initial_history() const override { return std::make_unique<Slip>(); }
  Status evaluate(const Step&, ConstVec q, ConstVec, const History* committed, Vec force,
                  Mat* dfdq, Mat* dfdv, History* trial) const override {
    double s = static_cast<const Slip*>(committed)->s;
    const double z = k_ * (q[0] - s);
    bool slipping = std::abs(z) > fs_;
    if (slipping) s = q[0] - std::copysign(fs_ / k_, z);
    force[0] = -k_ * (q[0] - s);
    if (dfdq) (*dfdq)(0, 0) = slipping ? 0.0 : -k_;
    if (dfdv) (*dfdv)(0, 0) = 0.0;
    if (trial) static_cast<Slip*>(trial)->s = s;
    return Status::ok;
  }

 private:
  std::array<Index, 1> dof_;
  double k_, fs_;
};

}  // namespace rub::test
