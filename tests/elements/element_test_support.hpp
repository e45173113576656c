#pragma once
// Small helpers shared by the element tests: models built in code, steps at a
// given angle and speed, forces evaluated without Jacobians.

#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "rub/elements/element.hpp"
#include "rub/model/linear_model.hpp"

namespace rub::testing {

inline Step step_at(double t, double theta, double omega, double omega_dot = 0.0) {
  Step s;
  s.from = {t, theta, omega, omega_dot};
  s.to = s.from;
  return s;
}

// A step of 0.1 s at constant speed 10 rad/s ending at rotor angle theta.
inline Step at_angle(double theta) {
  Step s;
  s.from = {0.0, 0.0, 10.0, 0.0};
  s.to = {0.1, theta, 10.0, 0.0};
  return s;
}

inline Eigen::VectorXd force_of(const Element& e, const Step& step, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& v) {
  Eigen::VectorXd f(q.size());
  REQUIRE(e.evaluate(step, q, v, nullptr, f, nullptr, nullptr, nullptr) == Status::ok);
  return f;
}

inline SparseMatrix sparse(const Eigen::MatrixXd& a) { return a.sparseView(); }

// A model with the given labels and dense M, K.
inline LinearModel model_of(const std::vector<std::string>& labels, const Eigen::MatrixXd& m,
                            const Eigen::MatrixXd& k) {
  std::vector<DofInfo> dofs;
  for (const auto& l : labels) dofs.push_back(*parse_dof_label(l));
  return LinearModel(sparse(m), sparse(k), DofMap(dofs), std::nullopt, "test model");
}

}  // namespace rub::testing
