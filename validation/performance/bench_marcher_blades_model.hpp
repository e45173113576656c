#pragma once
// The benchmarks' rotor-and-ring models (bench_marcher, bench_marcher_blades,
// bench_scaling): the paper model's rotor (data/models/paper_rotor, its leading
// 52 rotor DOFs, which M and K do not couple to the casing) and a casing ring of
// `nodes` nodes (x, y) of the paper ring's radius and total mass, evenly spaced,
// each on radial and tangential springs to ground with chord springs (the ring's
// EA / chord) to its neighbours: 52 + 2 nodes DOFs, sparse (a banded ring).
// Node names "c01" .. "c99" below 100 nodes, "c001" .. "c999", "c0001" ... above.
// Also the thread CPU clock the benchmarks time with.

#include <time.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "rub/model/dof_map.hpp"
#include "rub/model/linear_model.hpp"

namespace rub::bench {

// The calling thread's CPU time, s (a loaded machine gives the same figures, less
// some cache interference).
inline double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The model row of `label` ("disk.x"); exits 2 when the model has none.
inline Index dof_row(const LinearModel& m, const std::string& label) {
  const auto i = m.dofs().find(label);
  if (!i) {
    std::fprintf(stderr, "benchmark: no DOF %s in the model\n", label.c_str());
    std::exit(2);
  }
  return *i;
}

// Casing ring node i (1-based) of a ring of `nodes` nodes.
inline std::string ring_node(int i, int nodes) {
  char name[16];
  std::snprintf(name, sizeof name, nodes < 100 ? "c%02d" : nodes < 1000 ? "c%03d" : "c%04d", i);
  return name;
}

inline LinearModel rotor_with_ring(const LinearModel& paper, int nodes) {
  using std::numbers::pi;
  Index n_rotor = 0;
  while (n_rotor < paper.size() && paper.dofs()[n_rotor].partition == Partition::rotor) ++n_rotor;
  double ring_mass = 0.0;
  for (Index i = n_rotor; i < paper.size(); ++i) {
    if (paper.dofs()[i].partition != Partition::casing) {
      std::fprintf(stderr, "benchmark: the paper model's rotor DOFs do not come first\n");
      std::exit(2);
    }
    if (paper.dofs()[i].component == "x") ring_mass += paper.mass().coeff(i, i);
  }
  constexpr double kRadius = 0.35, kEA = 2.1e11 * 0.012 * 0.05;  // m, N (the paper ring's)
  constexpr double kRadialTotal = 4.8e8, kTangentialTotal = 1.2e8;  // N/m, summed over the nodes
  const Index n = n_rotor + 2 * nodes;
  std::vector<Eigen::Triplet<double>> m, k;
  for (const SparseMatrix* a : {&paper.mass(), &paper.stiffness()})
    for (Index c = 0; c < a->outerSize(); ++c)
      for (SparseMatrix::InnerIterator it(*a, c); it; ++it)
        if (it.row() < n_rotor && it.col() < n_rotor)
          (a == &paper.mass() ? m : k).emplace_back(it.row(), it.col(), it.value());
  std::vector<DofInfo> dofs(paper.dofs().all().begin(), paper.dofs().all().begin() + n_rotor);
  const double chord = 2.0 * kRadius * std::sin(pi / nodes);
  auto add2 = [&k](Index a, Index b, const Eigen::Matrix2d& x) {
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) k.emplace_back(a + r, b + c, x(r, c));
  };
  for (int i = 0; i < nodes; ++i) {
    const std::string node = ring_node(i + 1, nodes);
    dofs.push_back({node, "x", Partition::casing, -1});
    dofs.push_back({node, "y", Partition::casing, -1});
    const Index r = n_rotor + 2 * i;
    m.emplace_back(r, r, ring_mass / nodes);
    m.emplace_back(r + 1, r + 1, ring_mass / nodes);
    const double a = 2.0 * pi * i / nodes, a1 = 2.0 * pi * (i + 1) / nodes;
    const Eigen::Vector2d er(std::cos(a), std::sin(a)), et(-er.y(), er.x());
    add2(r, r, (kRadialTotal / nodes) * er * er.transpose() +
                   (kTangentialTotal / nodes) * et * et.transpose());
    const Eigen::Vector2d e =
        Eigen::Vector2d(std::cos(a1) - er.x(), std::sin(a1) - er.y()).normalized();
    const Eigen::Matrix2d kc = (kEA / chord) * e * e.transpose();
    const Index s = n_rotor + 2 * ((i + 1) % nodes);
    add2(r, r, kc);
    add2(s, s, kc);
    add2(r, s, -kc);
    add2(s, r, -kc);
  }
  SparseMatrix mm(n, n), kk(n, n);
  mm.setFromTriplets(m.begin(), m.end());
  kk.setFromTriplets(k.begin(), k.end());
  return LinearModel(mm, kk, DofMap(dofs), std::nullopt, "paper rotor with a generated casing ring");
}

}  // namespace rub::bench
