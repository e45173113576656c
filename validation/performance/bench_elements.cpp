// Cost of one annular_snub evaluate() with Jacobians for 12 and 120 blades on
// 24- and 240-node flexible rings, with one blade or every blade in contact.
// Printed as ns of CPU time per call; never asserted. Columns:
//   jac      evaluate() with dfdq and dfdv
//   force    evaluate() without Jacobians
//   zero     reference floor: zeroing the two dense (2 + 2M)^2 Jacobians alone
//   sparse   evaluate_sparse(): Jacobians as triplets (the SparseJacobian capability)
//   rigid    the same blades on a rigid casing (dofs: the rotor only), with Jacobians
// The element's own work grows with the blades in contact; with Jacobians the
// zeroing of the dense outputs (which the contract asks for) grows with M^2.
// Then tip_contact with three points per blade (LE/MC/TE, radius 0.3 m, the
// exact geometry, sliding friction) on the same rings: points in contact, and
// evaluate() with dense Jacobians, force only, evaluate_sparse().

#include <Eigen/Core>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <numbers>
#include <vector>

#include "rub/elements/annular_snub.hpp"
#include "rub/elements/tip_contact.hpp"

using namespace rub;

namespace {

constexpr double kPi = std::numbers::pi;

// The thread's CPU time (not wall time, so that a loaded machine shows the same
// figures, less a little cache interference).
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

template <class F>
double ns_per_call(F&& f) {
  long calls = 0;
  const double start = cpu_seconds();
  double elapsed = 0.0;
  do {
    for (int i = 0; i < 64; ++i) f(calls + i);
    calls += 64;
    elapsed = cpu_seconds() - start;
  } while (elapsed < 0.1);
  return 1e9 * elapsed / static_cast<double>(calls);
}

AnnularSnubParams params(int blades, int nodes, bool all_in_contact) {
  AnnularSnubParams p{.blades = blades, .stiffness = 1e6, .clearance = 1e-4, .friction = 0.1};
  // A segment of the casing closer than the clearance: over the whole circle (every
  // blade in contact) or narrower than one blade pitch (one blade at most).
  const double width = all_in_contact ? 2 * kPi : 0.9 * 2 * kPi / blades;
  p.profiles.push_back({.kind = ProfileKind::segment, .angle = 0.0, .width = width,
                        .height = 2e-4});
  for (int i = 0; i < nodes; ++i) {
    p.ring_x.push_back(2 + 2 * i);
    p.ring_y.push_back(3 + 2 * i);
    p.ring_angles.push_back(2 * kPi * i / nodes);
  }
  return p;
}

// Three points per blade on a rotor node (rows 0, 1) against a ring (rows 2 ...).
TipContactParams tip_params(int blades, int nodes, bool all_in_contact) {
  TipContactParams p;
  p.blades = blades;
  p.points = {{.name = "LE", .angle = 0.0506, .axial = -0.015, .radius = 0.3},
              {.name = "MC", .angle = 0.0, .axial = 0.0, .radius = 0.3},
              {.name = "TE", .angle = -0.0506, .axial = 0.015, .radius = 0.3}};
  p.clearance = 1e-4;
  p.rotor = RotorRows{.x = 0, .y = 1};
  const double width = all_in_contact ? 2 * kPi : 0.9 * 2 * kPi / blades;
  p.profiles.push_back({.kind = ProfileKind::segment, .angle = 0.0, .width = width,
                        .height = 2e-4});
  for (int i = 0; i < nodes; ++i) {
    p.ring.push_back(NodeRows{.x = 2 + 2 * i, .y = 3 + 2 * i});
    p.ring_angles.push_back(2 * kPi * i / nodes);
  }
  p.law = std::make_shared<PenaltyLaw>(1e6, 0.1);
  return p;
}

// The costs of one stage element (an annular_snub is a tip_contact): contacts at
// theta = 0, and ns per evaluate() with dense Jacobians, force only, and sparse
// Jacobians. Small angle changes keep the same contacts while defeating any caching.
struct StageTimes {
  int contacts = 0;
  double jac = 0.0, force = 0.0, sparse = 0.0;
  bool finite = true;
};

StageTimes time_stage(const TipContact& e, int blades) {
  StageTimes out;
  const Index n = static_cast<Index>(e.dofs().size());
  Eigen::VectorXd q = Eigen::VectorXd::Constant(n, 1e-6), v = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd f(n);
  Eigen::MatrixXd jq(n, n), jv(n, n);
  Eigen::Ref<Eigen::MatrixXd> rq(jq), rv(jv);
  Step s;
  s.to = {0.0, 0.0, 300.0, 0.0};
  std::vector<unsigned char> in(static_cast<size_t>(e.contact_points()));
  e.contact_states(s, q, v, nullptr, in);
  for (unsigned char c : in) out.contacts += c;
  const double jiggle = 1e-3 * 2 * kPi / blades;
  out.jac = ns_per_call([&](long i) {
    s.to.theta = jiggle * static_cast<double>(i % 7);
    e.evaluate(s, q, v, nullptr, f, &rq, &rv, nullptr);
  });
  out.force = ns_per_call([&](long i) {
    s.to.theta = jiggle * static_cast<double>(i % 7);
    e.evaluate(s, q, v, nullptr, f, nullptr, nullptr, nullptr);
  });
  std::vector<Triplet> tq, tv;
  tq.reserve(static_cast<size_t>(e.max_jacobian_entries()));
  tv.reserve(static_cast<size_t>(e.max_jacobian_entries()));
  out.sparse = ns_per_call([&](long i) {
    s.to.theta = jiggle * static_cast<double>(i % 7);
    e.evaluate_sparse(s, q, v, nullptr, f, &tq, &tv, nullptr);
  });
  out.finite = f.allFinite() && jq.allFinite();
  return out;
}

int bench_tip_contact() {
  std::printf("\ntip_contact evaluate(), 3 points per blade: ns per call\n");
  std::printf("%7s %6s %9s %12s %12s %12s\n", "blades", "ring", "points in", "jac", "force",
              "sparse");
  for (int blades : {12, 120})
    for (int nodes : {24, 240})
      for (bool many : {false, true}) {
        const StageTimes t = time_stage(TipContact(tip_params(blades, nodes, many)), blades);
        std::printf("%7d %6d %9d %12.0f %12.0f %12.0f\n", blades, nodes, t.contacts, t.jac, t.force,
                    t.sparse);
        if (!t.finite) return 1;
      }
  return 0;
}

}  // namespace

int main() {
  std::printf("annular_snub evaluate(): ns per call\n");
  std::printf("%7s %6s %9s %12s %12s %12s %12s %12s\n", "blades", "ring", "contacts", "jac",
              "force", "zero", "sparse", "rigid");
  for (int blades : {12, 120})
    for (int nodes : {24, 240})
      for (bool many : {false, true}) {
        const AnnularSnub e(params(blades, nodes, many));
        AnnularSnubParams rp = params(blades, nodes, many);
        rp.ring_x.clear(), rp.ring_y.clear(), rp.ring_angles.clear();
        const AnnularSnub rigid(rp);
        // The segment is centred on blade 1.
        const StageTimes t = time_stage(e, blades);
        const Index n = static_cast<Index>(e.dofs().size());
        Eigen::MatrixXd jq(n, n), jv(n, n);
        Eigen::Ref<Eigen::MatrixXd> rq(jq), rv(jv);
        const double t_zero = ns_per_call([&](long) {
          rq.setZero();
          rv.setZero();
        });
        Eigen::VectorXd q2 = Eigen::VectorXd::Constant(2, 1e-6), v2 = Eigen::VectorXd::Zero(2), f2(2);
        Eigen::MatrixXd jq2(2, 2), jv2(2, 2);
        Eigen::Ref<Eigen::MatrixXd> rq2(jq2), rv2(jv2);
        Step s;
        s.to = {0.0, 0.0, 300.0, 0.0};
        const double jiggle = 1e-3 * 2 * kPi / blades;
        const double t_rigid = ns_per_call([&](long i) {
          s.to.theta = jiggle * static_cast<double>(i % 7);
          rigid.evaluate(s, q2, v2, nullptr, f2, &rq2, &rv2, nullptr);
        });
        std::printf("%7d %6d %9d %12.0f %12.0f %12.0f %12.0f %12.0f\n", blades, nodes, t.contacts,
                    t.jac, t.force, t_zero, t.sparse, t_rigid);
        if (!t.finite || !f2.allFinite()) return 1;
      }
  return bench_tip_contact();
}
