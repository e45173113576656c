// evaluate() does not allocate: a replaced global operator new and interposed
// malloc/calloc/realloc (Eigen allocates with malloc) count every allocation made
// by this executable while elements are evaluated repeatedly.
#include <doctest/doctest.h>

#include "allocation_counter.hpp"
#include "element_test_support.hpp"
#include "ring_model.hpp"
#include "rub/elements/annular_snub.hpp"
#include "rub/elements/centreline_snub.hpp"
#include "rub/elements/gyroscopic.hpp"
#include "rub/elements/loads.hpp"
#include "rub/elements/textbook.hpp"
#include "rub/elements/tip_contact.hpp"
#include "tip_contact_fixture.hpp"

using namespace rub;
using namespace rub::testing;

namespace {

// Allocations made by `calls` evaluations with every output requested.
long allocations_of(const Element& e, int calls, double theta0, const Eigen::VectorXd& q0) {
  const Index n = static_cast<Index>(e.dofs().size());
  Eigen::VectorXd q = q0, v = Eigen::VectorXd::Constant(n, 0.01), f(n);
  Eigen::MatrixXd jq(n, n), jv(n, n);
  Eigen::Ref<Eigen::MatrixXd> rq(jq), rv(jv);
  Step s = step_at(0.0, theta0, 300.0);
  const long before = allocations();
  for (int i = 0; i < calls; ++i) {
    s.to.theta = theta0 + 0.013 * i;
    s.to.t = 1e-4 * i;
    e.evaluate(s, q, v, nullptr, f, &rq, &rv, nullptr);
    e.evaluate(s, q, v, nullptr, f, nullptr, nullptr, nullptr);
  }
  return allocations() - before;
}

}  // namespace

TEST_CASE("the allocation counter sees allocations") {
  const long before = allocations();
  // Called as a function (new-expressions may be elided by the optimiser).
  void* p = ::operator new(64);
  ::operator delete(p);
  CHECK(allocations() - before == 1);
  const long eigen_before = allocations();
  Eigen::VectorXd x = Eigen::VectorXd::Random(100);  // Eigen's heap storage: malloc
  CHECK(x.size() == 100);
  CHECK(allocations() - eigen_before >= 1);
}

TEST_CASE("annular_snub evaluate() does not allocate (rigid with profiles, and flexible ring)") {
  CasingProfileParams spot{.kind = ProfileKind::high_spot, .angle = 1.0, .width = 0.5,
                           .height = 5e-5};
  AnnularSnub rigid({.blades = 24, .stiffness = 1e6, .clearance = 1e-4, .friction = 0.1,
                     .profiles = {spot}, .radius = 0.3});
  Eigen::VectorXd q = Eigen::Vector2d(1.5e-4, -0.5e-4);
  CHECK(allocations_of(rigid, 1000, 0.0, q) == 0);

  const int nodes = 24;
  AnnularSnubParams p{.blades = 12, .stiffness = 1e6, .clearance = 1e-4, .friction = 0.1};
  for (int i = 0; i < nodes; ++i) {
    p.ring_x.push_back(2 + 2 * i);
    p.ring_y.push_back(3 + 2 * i);
    p.ring_angles.push_back(2 * 3.14159265358979 * i / nodes);
  }
  AnnularSnub flexible(p);
  Eigen::VectorXd qf = Eigen::VectorXd::Constant(2 + 2 * nodes, 1e-6);
  qf.head(2) << 2e-4, 1e-4;
  // Sanity: some blades are in contact, so the contact path is exercised.
  Eigen::VectorXd f(2 + 2 * nodes);
  flexible.evaluate(step_at(0, 0, 300), qf, qf, nullptr, f, nullptr, nullptr, nullptr);
  REQUIRE(f.head(2).norm() > 0.0);
  CHECK(allocations_of(flexible, 1000, 0.0, qf) == 0);

  // The sparse path, with lists reserved once by the caller.
  std::vector<Triplet> tq, tv;
  tq.reserve(static_cast<size_t>(flexible.max_jacobian_entries()));
  tv.reserve(static_cast<size_t>(flexible.max_jacobian_entries()));
  Eigen::VectorXd vf = Eigen::VectorXd::Constant(qf.size(), 0.01);
  Step s = step_at(0.0, 0.0, 300.0);
  const long before = allocations();
  for (int i = 0; i < 1000; ++i) {
    s.to.theta = 0.013 * i;
    flexible.evaluate_sparse(s, qf, vf, nullptr, f, &tq, &tv, nullptr);
  }
  CHECK(allocations() - before == 0);
  CHECK(!tq.empty());
}

TEST_CASE("tip_contact evaluate(), evaluate_sparse(), probes and contact states do not allocate") {
  StageSpec spec;  // 3 blades x 3 points, 2 tip nodes each, lean, hade, a 6-node ring
  const TipContact e(stage_params(spec));
  std::mt19937 rng(9);
  const StageState st = random_state(e, spec, rng, 3.0);
  Eigen::VectorXd f(st.q.size());
  e.evaluate(step_at(0, 0.0, 0.3), st.q, st.v, nullptr, f, nullptr, nullptr, nullptr);
  REQUIRE(f.norm() > 0.0);  // the contact path is exercised
  CHECK(allocations_of(e, 1000, 0.0, st.q) == 0);
  std::vector<Triplet> tq, tv;
  tq.reserve(static_cast<size_t>(e.max_jacobian_entries()));
  tv.reserve(static_cast<size_t>(e.max_jacobian_entries()));
  Eigen::VectorXd p(static_cast<Index>(e.probe_names().size()));
  std::vector<unsigned char> in(static_cast<size_t>(e.contact_points()));
  Step s = step_at(0.0, 0.0, 0.3);
  const long before = allocations();
  for (int i = 0; i < 1000; ++i) {
    s.to.theta = 0.013 * i;
    e.evaluate_sparse(s, st.q, st.v, nullptr, f, &tq, &tv, nullptr);
    e.probe(s, st.q, st.v, nullptr, p);
    e.contact_states(s, st.q, st.v, nullptr, in);
    e.step_hint(s, st.q, st.v, nullptr);
  }
  CHECK(allocations() - before == 0);
  CHECK(!tq.empty());
}

TEST_CASE("tip_contact with the broad phase active does not allocate, in and out of contact") {
  StageSpec spec;  // 12 dynamic blades x 3 points, lean, hade, a ring with z, an ovality
  spec.blades = 12;
  TipContactParams prm = stage_params(spec);
  prm.profiles.push_back(
      {.kind = ProfileKind::segment, .angle = 1.0, .width = 0.3, .height = 1.5e-4, .taper = 0.05});
  const TipContact e(prm);
  std::mt19937 rng(19);
  std::vector<unsigned char> open(static_cast<size_t>(e.contact_points()));
  std::vector<unsigned char> in(open.size());
  std::vector<Triplet> tq, tv;
  tq.reserve(static_cast<size_t>(e.max_jacobian_entries()));
  tv.reserve(static_cast<size_t>(e.max_jacobian_entries()));
  const Index n = static_cast<Index>(e.dofs().size());
  Eigen::VectorXd f(n), p(static_cast<Index>(e.probe_names().size()));
  // Small motion (points skipped, a few under the segment touching), some points
  // in contact, and far in.
  const double pushes[] = {0.3, 1.05, 3.0};
  for (double push : pushes) {
    StageState st = random_state(e, spec, rng, push);
    if (push < 1.0) st.q *= 0.3;
    int skipped = 0, touching = 0;
    for (int i = 0; i < 200; ++i) {
      const Step s = step_at(1e-4 * i, 0.013 * i, 300.0);
      skipped += e.proved_open(s, st.q, open);
      e.contact_states(s, st.q, st.v, nullptr, in);
      for (unsigned char c : in) touching += c;
    }
    INFO("push ", push, ": ", skipped, " points skipped, ", touching, " touching in 200 states");
    if (push < 1.0) CHECK(skipped > 100 * e.contact_points());
    if (push > 1.0 && push < 2.0) CHECK((skipped > 0 && touching > 0));
    CHECK(touching > 0);
    CHECK(allocations_of(e, 1000, 0.0, st.q) == 0);
    Step s = step_at(0.0, 0.0, 300.0);
    const long before = allocations();
    for (int i = 0; i < 1000; ++i) {
      s.to.theta = 0.013 * i;
      e.evaluate_sparse(s, st.q, st.v, nullptr, f, &tq, &tv, nullptr);
      e.probe(s, st.q, st.v, nullptr, p);
      e.contact_states(s, st.q, st.v, nullptr, in);
      e.step_hint(s, st.q, st.v, nullptr);
      e.proved_open(s, st.q, open);
    }
    CHECK(allocations() - before == 0);
  }
}

TEST_CASE("the other elements' evaluate() does not allocate") {
  Eigen::VectorXd q2 = Eigen::Vector2d(2e-4, 0.0);
  CHECK(allocations_of(CentrelineSnub({.clearance = 1e-4, .stiffness = 1e7, .friction = 0.1,
                                       .radius = 0.2}),
                       200, 0.0, q2) == 0);
  CHECK(allocations_of(Gyroscopic({.dof_rx = 0, .dof_ry = 1, .polar_inertia = 0.1}), 200, 0.0,
                       q2) == 0);
  auto unbalance = make_unbalance({.dof_x = 0, .dof_y = 1, .me = 1e-3});
  CHECK(allocations_of(*unbalance, 200, 0.0, q2) == 0);
  auto gap = make_gap_spring({.dof_a = 0, .dof_b = 1, .gap = 1e-4, .stiffness = 1e6});
  CHECK(allocations_of(*gap, 200, 0.0, q2) == 0);
  auto cubic = make_cubic_spring({.dof_a = 0, .dof_b = 1, .k3 = 1e9});
  CHECK(allocations_of(*cubic, 200, 0.0, q2) == 0);
}
