#pragma once
// A tip-contact stage for the tests, built without a model: element-local rows
// are assigned in order (rotor x, y, z, rx, ry; blades' tip nodes x, y, z; ring
// nodes x, y, z or a centre node), so q and v index the element's dofs() directly.

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include "rub/elements/contact_kernel.hpp"
#include "rub/elements/tip_contact.hpp"

namespace rub::testing {

struct StageSpec {
  int blades = 3;
  int tip_nodes = 2;          // 0: virtual blades
  bool rotor = true;
  bool rotor_axial = true;    // z, rx, ry too
  int ring_nodes = 6;         // 0: no ring
  bool centre = false;        // a casing centre node instead
  bool axial_casing = true;   // casing nodes with z
  double lean = 0.2, hade = 0.1;
  double clearance = 1e-4, stiffness = 1e6, friction = 0.2;
  FrictionSense sense = FrictionSense::sliding;
  double slip_velocity = 0.05;
  bool profile = true;        // an ovality (smooth)
};

inline TipContactParams stage_params(const StageSpec& s) {
  TipContactParams p;
  p.blades = s.blades;
  p.blade_angle = 0.15;
  p.clearance = s.clearance;
  p.lean = s.lean;
  p.hade = s.hade;
  p.points = {{.name = "LE", .angle = 0.05, .axial = -0.01, .radius = 0.3},
              {.name = "MC", .angle = 0.0, .axial = 0.0, .radius = 0.3},
              {.name = "TE", .angle = -0.0512, .axial = 0.012, .radius = 0.299}};
  if (s.tip_nodes == 2) {
    p.points[0].weights = {0.8, 0.2};
    p.points[1].weights = {0.5, 0.5};
    p.points[2].weights = {0.1, 0.9};
  }
  Index row = 0;
  if (s.rotor) {
    RotorRows r;
    r.x = row++;
    r.y = row++;
    if (s.rotor_axial) r.z = row++, r.rx = row++, r.ry = row++;
    p.rotor = r;
  }
  for (int k = 0; k < s.blades && s.tip_nodes > 0; ++k) {
    std::vector<NodeRows> nodes;
    for (int n = 0; n < s.tip_nodes; ++n) {
      NodeRows r{row, row + 1, row + 2};
      row += 3;
      nodes.push_back(r);
    }
    p.tip_nodes.push_back(nodes);
  }
  auto casing_node = [&]() {
    NodeRows r;
    r.x = row++;
    r.y = row++;
    if (s.axial_casing) r.z = row++;
    return r;
  };
  if (s.centre) p.casing_node = casing_node();
  for (int i = 0; i < s.ring_nodes; ++i) {
    p.ring.push_back(casing_node());
    p.ring_angles.push_back(0.2 + 2.0 * std::numbers::pi * i / s.ring_nodes + 0.1 * std::sin(i));
  }
  if (s.profile)
    p.profiles.push_back({.kind = ProfileKind::ovality, .angle = 0.3, .height = 2e-5, .lobes = 3});
  p.law = std::make_shared<PenaltyLaw>(s.stiffness, s.friction);
  p.friction = {s.sense, s.slip_velocity};
  p.where = "[element 2]";
  return p;
}

// A random state: every DOF ~ scale, the rotor pushed by `push` clearances
// towards a random direction (so that some points are in contact).
struct StageState {
  Eigen::VectorXd q, v;
};
inline StageState random_state(const TipContact& e, const StageSpec& s, std::mt19937& rng,
                               double push = 1.3) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Index n = static_cast<Index>(e.dofs().size());
  StageState st{Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (Index i = 0; i < n; ++i) st.q[i] = 3e-5 * unit(rng), st.v[i] = 0.01 * unit(rng);
  if (s.rotor) {
    const double a = std::numbers::pi * unit(rng);
    st.q[0] += push * s.clearance * std::cos(a);
    st.q[1] += push * s.clearance * std::sin(a);
    // Tilts ~ 3e-5 rad: the tip moves axially by R a ~ 1e-5 m, in the plane by h_p a ~ 3e-7 m.
  }
  return st;
}

}  // namespace rub::testing
