#pragma once
// A small flexible casing ring built in code for the annular_snub tests and
// benchmark: M nodes c1..cM (x, y) evenly spaced on a circle, each with radial
// and tangential springs to ground and chord springs to its neighbours, plus a
// rotor node "disk" (x, y) on a spring to ground.

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "rub/model/linear_model.hpp"

namespace rub::testing {

struct RingSpec {
  int nodes = 8;
  double start = 0.0;          // angle of c1, rad
  double radius = 0.5;         // m
  double k_radial = 2e7;       // N/m, each node to ground
  double k_tangential = 5e6;   // N/m
  double k_chord = 1e7;        // N/m, between neighbours
  double k_rotor = 1e6;        // N/m
};

// "c1", "c2", ... (appended rather than "c" + to_string: GCC 12 warns falsely on that).
inline std::string ring_node_name(int i) {
  std::string s = "c";
  s += std::to_string(i);
  return s;
}

inline LinearModel ring_model(const RingSpec& s) {
  const int m = s.nodes;
  const Index n = 2 + 2 * m;
  std::vector<DofInfo> dofs = {{"disk", "x", Partition::rotor, -1}, {"disk", "y", Partition::rotor, -1}};
  for (int i = 1; i <= m; ++i) {
    const std::string node = ring_node_name(i);
    dofs.push_back({node, "x", Partition::casing, -1});
    dofs.push_back({node, "y", Partition::casing, -1});
  }
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n);
  k(0, 0) = k(1, 1) = s.k_rotor;
  auto pos = [&](int i) {
    const double a = s.start + 2.0 * std::numbers::pi * i / m;
    return Eigen::Vector2d(s.radius * std::cos(a), s.radius * std::sin(a));
  };
  for (int i = 0; i < m; ++i) {
    const Eigen::Vector2d er = pos(i).normalized(), et(-er.y(), er.x());
    k.block<2, 2>(2 + 2 * i, 2 + 2 * i) +=
        s.k_radial * er * er.transpose() + s.k_tangential * et * et.transpose();
    const int j = (i + 1) % m;
    const Eigen::Vector2d e = (pos(j) - pos(i)).normalized();
    const Eigen::Matrix2d kc = s.k_chord * e * e.transpose();
    k.block<2, 2>(2 + 2 * i, 2 + 2 * i) += kc;
    k.block<2, 2>(2 + 2 * j, 2 + 2 * j) += kc;
    k.block<2, 2>(2 + 2 * i, 2 + 2 * j) -= kc;
    k.block<2, 2>(2 + 2 * j, 2 + 2 * i) -= kc;
  }
  Eigen::MatrixXd mass = Eigen::MatrixXd::Identity(n, n);
  return LinearModel(mass.sparseView(), k.sparseView(), DofMap(dofs), std::nullopt, "ring model");
}

}  // namespace rub::testing
