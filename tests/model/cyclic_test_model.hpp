#pragma once
// A cyclic spring-mass "bladed disk" for the Craig-Bampton and eigensolver
// tests: N sectors, each a disk mass (ring springs to its neighbours, an
// optional ground spring) carrying a blade of L masses on springs. One DOF per
// mass; the blades' masses and springs vary along the span (no closed form),
// every sector is the same (so diametral modes come in degenerate pairs).

#include <Eigen/SparseCore>
#include <string>
#include <vector>

#include "rub/model/dof_map.hpp"
#include "rub/model/linear_model.hpp"

namespace rub::test {

struct CyclicModel {
  SparseMatrix mass, stiffness;
  DofMap dofs;
  std::vector<Index> tips;  // row of each blade's tip mass
  int sectors = 0, blade_masses = 0;
};

inline CyclicModel cyclic_model(int sectors, int blade_masses, bool grounded = true) {
  CyclicModel c;
  c.sectors = sectors;
  c.blade_masses = blade_masses;
  const int per = blade_masses + 1;
  const int n = sectors * per;
  std::vector<Eigen::Triplet<double>> mt, kt;
  auto spring = [&](int a, int b, double k) {  // b < 0: ground
    kt.emplace_back(a, a, k);
    if (b >= 0) {
      kt.emplace_back(b, b, k);
      kt.emplace_back(a, b, -k);
      kt.emplace_back(b, a, -k);
    }
  };
  std::vector<DofInfo> dofs;
  for (int s = 0; s < sectors; ++s) {
    const int d = s * per;
    mt.emplace_back(d, d, 4.0);
    std::string disk = "d";
    disk += std::to_string(s + 1);
    dofs.push_back({disk, "x", Partition::rotor, -1});
    spring(d, ((s + 1) % sectors) * per, 3.0e6);
    if (grounded) spring(d, -1, 2.0e6);
    for (int j = 1; j <= blade_masses; ++j) {
      const int b = d + j;
      mt.emplace_back(b, b, 0.5 - 0.03 * j);
      spring(b, b - 1, 8.0e5 * (1.0 - 0.05 * j * j / blade_masses));
      std::string node = "b";
      node += std::to_string(s + 1);
      node += "_";
      node += std::to_string(j);
      dofs.push_back({node, "x", Partition::blade, s + 1});
    }
    c.tips.push_back(d + blade_masses);
  }
  c.mass.resize(n, n);
  c.stiffness.resize(n, n);
  c.mass.setFromTriplets(mt.begin(), mt.end());
  c.stiffness.setFromTriplets(kt.begin(), kt.end());
  c.mass.makeCompressed();
  c.stiffness.makeCompressed();
  c.dofs = DofMap(std::move(dofs), "cyclic test model");
  return c;
}

}  // namespace rub::test
