#pragma once
// Small models and elements for the marcher's tests, built directly in C++.

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "rub/elements/element.hpp"
#include "rub/elements/schedule.hpp"
#include "rub/elements/textbook.hpp"
#include "rub/model/linear_model.hpp"
#include "rub/timedomain/marcher.hpp"

namespace rub::test {

inline LinearModel make_model(const Eigen::MatrixXd& m, const Eigen::MatrixXd& k,
                              std::optional<SpeedStiffness> speed = std::nullopt) {
  std::vector<DofInfo> dofs;
  for (Index i = 0; i < m.rows(); ++i) {
    std::string label = std::to_string(i + 1);
    label.insert(label.begin(), 'q');
    dofs.push_back({label, "", Partition::other, -1});
  }
  return LinearModel(m.sparseView(), k.sparseView(0.0, 0.0), DofMap(dofs), std::move(speed),
                     "test model");
}

// A linear oscillator m q'' + k q = 0 (k may be zero).
inline LinearModel oscillator(double m, double k) {
  return make_model(Eigen::MatrixXd::Constant(1, 1, m), Eigen::MatrixXd::Constant(1, 1, k));
}

inline std::vector<const Element*> raw(const std::vector<std::unique_ptr<Element>>& e) {
  std::vector<const Element*> r;
  for (const auto& x : e) r.push_back(x.get());
  return r;
}

// Fixed-step options of a scheme.
inline MarcherOptions fixed(Scheme scheme, double h, double rho = 0.9) {
  MarcherOptions o;
  o.scheme = scheme;
  o.rho_inf = scheme == Scheme::hht ? std::max(rho, 0.5) : rho;
  o.dt_max = h;
  o.dt_min = h / 1024;
  o.adaptive = false;
  o.newton_tolerance = 1e-13;
  return o;
}

inline const Scheme kSchemes[] = {Scheme::generalized_alpha, Scheme::hht, Scheme::newmark};

// A rotor node (x, y: DOFs 0, 1) on a spring to ground inside a flexible casing
// ring of `nodes` nodes (x, y: DOFs 2 + 2i, 3 + 2i) evenly spaced from angle
// `start`, each on radial and tangential springs to ground and chord springs to
// its neighbours (as tests/elements/ring_model.hpp, with masses).
struct RingFixture {
  int nodes = 16;
  double start = 0.1;          // rad, angle of node 1
  double radius = 0.3;         // m
  double rotor_mass = 10.0;    // kg
  double k_rotor = 4e6;        // N/m
  double node_mass = 0.5;      // kg
  double k_radial = 2e7, k_tangential = 5e6, k_chord = 1e7;  // N/m

  std::vector<double> angles() const {
    std::vector<double> a;
    for (int i = 0; i < nodes; ++i) a.push_back(start + 2.0 * std::numbers::pi * i / nodes);
    return a;
  }
  LinearModel model() const {
    const Index n = 2 + 2 * nodes;
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n), m = Eigen::MatrixXd::Zero(n, n);
    m(0, 0) = m(1, 1) = rotor_mass;
    k(0, 0) = k(1, 1) = k_rotor;
    const std::vector<double> a = angles();
    auto pos = [&](int i) {
      return Eigen::Vector2d(radius * std::cos(a[size_t(i)]), radius * std::sin(a[size_t(i)]));
    };
    for (int i = 0; i < nodes; ++i) {
      m(2 + 2 * i, 2 + 2 * i) = m(3 + 2 * i, 3 + 2 * i) = node_mass;
      const Eigen::Vector2d er = pos(i).normalized(), et(-er.y(), er.x());
      k.block<2, 2>(2 + 2 * i, 2 + 2 * i) +=
          k_radial * er * er.transpose() + k_tangential * et * et.transpose();
      const int j = (i + 1) % nodes;
      const Eigen::Vector2d e = (pos(j) - pos(i)).normalized();
      const Eigen::Matrix2d kc = k_chord * e * e.transpose();
      k.block<2, 2>(2 + 2 * i, 2 + 2 * i) += kc;
      k.block<2, 2>(2 + 2 * j, 2 + 2 * j) += kc;
      k.block<2, 2>(2 + 2 * i, 2 + 2 * j) -= kc;
      k.block<2, 2>(2 + 2 * j, 2 + 2 * i) -= kc;
    }
    return make_model(m, k);
  }
};

// A force-free element that asks for a shorter step whenever the step is longer
// than `limit` (as an element does when a table or a cell would be skipped).
class StepLimiter final : public Element {
 public:
  StepLimiter(Index dof, double limit) : dof_{dof}, limit_(limit) {}
  std::span<const Index> dofs() const override { return dof_; }
  Traits traits() const override { return Traits{}; }
  Status evaluate(const Step& step, ConstVec, ConstVec, const History*, Vec force, Mat* dfdq,
                  Mat* dfdv, History*) const override {
    force.setZero();
    if (dfdq) dfdq->setZero();
    if (dfdv) dfdv->setZero();
    return step.to.t - step.from.t > limit_ * (1.0 + 1e-12) ? Status::retry : Status::ok;
  }

 private:
  std::array<Index, 1> dof_;
  double limit_;
};

}  // namespace rub::test

namespace rub::test {

// A force-free element with a history: the largest |q| over the states the
// marcher committed, and how many commits there were. A trial always holds
// max(committed peak, |q|) and count + 1, so a rejected step leaves no trace
// only if the marcher commits trials on accepted steps alone.
class PeakTracker final : public Element {
 public:
  struct Peak final : History {
    double peak = 0.0, count = 0.0;
    std::unique_ptr<History> clone() const override { return std::make_unique<Peak>(*this); }
    void assign(const History& o) override { *this = static_cast<const Peak&>(o); }
    void save(std::vector<double>* out) const override { out->insert(out->end(), {peak, count}); }
    void load(std::span<const double> in) override { peak = in[0], count = in[1]; }
  };
  explicit PeakTracker(Index dof) : dof_{dof} {}
  std::span<const Index> dofs() const override { return dof_; }
  Traits traits() const override {
    Traits t;
    t.has_history = true;
    return t;
  }
  std::unique_ptr<History> initial_history() const override { return std::make_unique<Peak>(); }
  Status evaluate(const Step&, ConstVec q, ConstVec, const History* committed, Vec force, Mat* dfdq,
                  Mat* dfdv, History* trial) const override {
    force.setZero();
    if (dfdq) dfdq->setZero();
    if (dfdv) dfdv->setZero();
    if (trial) {
      const auto& c = static_cast<const Peak&>(*committed);
      auto& t = static_cast<Peak&>(*trial);
      t.peak = std::max(c.peak, std::abs(q[0]));
      t.count = c.count + 1.0;
    }
    return Status::ok;
  }

 private:
  std::array<Index, 1> dof_;
};

}  // namespace rub::test
