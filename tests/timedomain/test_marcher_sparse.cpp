// The marcher with a SparseJacobian element (annular_snub on a flexible ring):
// the triplet path gives the same steps as the dense Jacobians
// (MarcherOptions::sparse_jacobians = false), in the condensed and the full
// Newton, and is the path actually taken.
//
// A dropped or sign-flipped triplet leaves Newton converging to nearly the same
// states, only more slowly: the Newton iteration counts are therefore compared
// exactly, together with the step counts and the history (1e-12 relative).

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "marcher_fixtures.hpp"
#include "rub/elements/annular_snub.hpp"
#include "rub/elements/loads.hpp"

using namespace rub;
using namespace rub::test;
using std::numbers::pi;

namespace {

// Six blades with regularised friction (slip_velocity of the order of the tip
// speed, so dfdv is non-zero) on a 16-node ring whose first node is off the
// blades' angles.
AnnularSnubParams snub_params(const RingFixture& ring) {
  AnnularSnubParams p;
  p.rotor_x = 0;
  p.rotor_y = 1;
  p.blades = 6;
  p.stiffness = 2e6;
  p.clearance = 1e-4;
  p.friction = 0.2;
  p.blade_angle = 0.05;
  p.radius = 0.05;
  p.slip_velocity = 5.0;
  for (int i = 0; i < ring.nodes; ++i) {
    p.ring_x.push_back(2 + 2 * i);
    p.ring_y.push_back(3 + 2 * i);
  }
  p.ring_angles = ring.angles();
  return p;
}

// Forwards to an AnnularSnub and counts the calls that ask for Jacobians.
class CountingSnub final : public Element, public SparseJacobian {
 public:
  CountingSnub(const AnnularSnub& e, long* dense, long* sparse)
      : e_(e), dense_(dense), sparse_(sparse) {}
  std::span<const Index> dofs() const override { return e_.dofs(); }
  Traits traits() const override { return e_.traits(); }
  std::string describe() const override { return e_.describe(); }
  Status evaluate(const Step& step, ConstVec q, ConstVec v, const History* c, Vec force,
                  Mat* dfdq, Mat* dfdv, History* trial) const override {
    if (dfdq || dfdv) ++*dense_;
    return e_.evaluate(step, q, v, c, force, dfdq, dfdv, trial);
  }
  Index max_jacobian_entries() const override { return e_.max_jacobian_entries(); }
  Status evaluate_sparse(const Step& step, ConstVec q, ConstVec v, const History* c, Vec force,
                         std::vector<Triplet>* dfdq, std::vector<Triplet>* dfdv,
                         History* trial) const override {
    if (dfdq || dfdv) ++*sparse_;
    return e_.evaluate_sparse(step, q, v, c, force, dfdq, dfdv, trial);
  }

 private:
  const AnnularSnub& e_;
  long* dense_;
  long* sparse_;
};

struct Trace {
  MarcherSummary summary;
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q, v;
  long steps_in_contact = 0;  // accepted steps ending with a blade in contact
  long blade_contacts = 0;    // blades in contact, summed over the accepted steps
};

Trace march(const LinearModel& model, const AnnularSnub& snub,
              const std::vector<const Element*>& elements, const SpeedSchedule& schedule,
              const MarcherOptions& o, double duration) {
  Marcher m(model, elements, schedule, o);
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(model.size()), v0 = q0;
  q0[0] = 3e-4;  // three clearances out: blades in contact from the start
  v0[1] = 0.05;
  m.set_state(0.0, q0, v0);
  Trace h;
  const auto d = snub.dofs();
  Eigen::VectorXd ql(static_cast<Index>(d.size())), vl = ql;
  std::vector<unsigned char> in_contact(static_cast<size_t>(snub.contact_points()));
  h.summary = m.advance_to(duration, [&](const MarchPoint& from, const MarchPoint& to) {
    h.t.push_back(to.instant.t);
    h.q.push_back(*to.q);
    h.v.push_back(*to.v);
    for (size_t i = 0; i < d.size(); ++i) {
      ql[static_cast<Index>(i)] = (*to.q)[d[i]];
      vl[static_cast<Index>(i)] = (*to.v)[d[i]];
    }
    snub.contact_states(Step{from.instant, to.instant}, ql, vl, nullptr, in_contact);
    long n = 0;
    for (unsigned char c : in_contact) n += c;
    h.steps_in_contact += n > 0;
    h.blade_contacts += n;
  });
  return h;
}

// Largest |a - b|_inf over the history, relative to the largest |b|_inf.
double history_difference(const std::vector<Eigen::VectorXd>& a,
                          const std::vector<Eigen::VectorXd>& b) {
  double diff = 0.0, scale = 0.0;
  for (size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    diff = std::max(diff, (a[k] - b[k]).lpNorm<Eigen::Infinity>());
    scale = std::max(scale, b[k].lpNorm<Eigen::Infinity>());
  }
  return diff / scale;
}

void check_same(const Trace& s, const Trace& d) {
  REQUIRE(s.summary.ok());
  REQUIRE(d.summary.ok());
  INFO("sparse: " << s.summary.brief() << "; dense: " << d.summary.brief());
  CHECK(s.summary.steps == d.summary.steps);
  CHECK(s.summary.rejected_steps == d.summary.rejected_steps);
  CHECK(s.summary.newton_iterations == d.summary.newton_iterations);
  CHECK(s.summary.factorizations == d.summary.factorizations);
  CHECK(s.summary.contact_events == d.summary.contact_events);
  REQUIRE(s.t.size() == d.t.size());
  double dt = 0.0;
  for (size_t k = 0; k < s.t.size(); ++k) dt = std::max(dt, std::abs(s.t[k] - d.t[k]));
  CHECK(dt <= 1e-12 * d.t.back());
  const double dq = history_difference(s.q, d.q), dv = history_difference(s.v, d.v);
  INFO("history difference: q " << dq << ", v " << dv);
  CHECK(dq <= 1e-12);
  CHECK(dv <= 1e-12);
  // Blades were in contact for much of the run, several at a time.
  INFO("steps in contact " << s.steps_in_contact << " of " << s.summary.steps
                           << ", blade contacts " << s.blade_contacts);
  CHECK(s.steps_in_contact == d.steps_in_contact);
  CHECK(s.steps_in_contact >= s.summary.steps / 4);
  CHECK(s.blade_contacts > s.steps_in_contact);
  CHECK(s.summary.contact_events >= 4);
}

// The ring with the snub and an unbalance, which two comparisons below march.
struct UnbalancedRing {
  RingFixture ring;
  LinearModel model = ring.model();
  AnnularSnub snub{snub_params(ring)};
  std::unique_ptr<Element> unbalance = make_unbalance({.dof_x = 0, .dof_y = 1, .me = 2e-3});
  std::vector<const Element*> elements{unbalance.get(), &snub};
  std::unique_ptr<SpeedSchedule> schedule = constant_speed(2.0 * pi * 20.0);
};

// compare(options, duration) with adaptive steps and with fixed steps of each
// scheme (two doctest subcases).
template <class Compare>
void adaptive_and_fixed(Compare&& compare) {
  SUBCASE("adaptive steps") {
    MarcherOptions o;
    o.tolerance = 1e-6;
    o.dt_max = 1e-4;
    o.newton_tolerance = 1e-12;
    compare(o, 0.06);
  }
  SUBCASE("fixed steps, each scheme") {
    for (Scheme sc : kSchemes) {
      CAPTURE(int(sc));
      compare(fixed(sc, 2.5e-5), 0.03);
    }
  }
}

}  // namespace

TEST_CASE("sparse Jacobians: an annular snub on a ring marches as with dense Jacobians") {
  const UnbalancedRing r;
  // The same run with sparse (the default) and with dense Jacobians.
  auto sparse_vs_dense = [&](MarcherOptions o, double duration) {
    const Trace s = march(r.model, r.snub, r.elements, *r.schedule, o, duration);
    o.sparse_jacobians = false;
    const Trace d = march(r.model, r.snub, r.elements, *r.schedule, o, duration);
    check_same(s, d);
  };
  adaptive_and_fixed(sparse_vs_dense);  // condensed Newton
  SUBCASE("full Newton") {
    MarcherOptions o = fixed(Scheme::generalized_alpha, 2.5e-5);
    o.condensed_newton = false;
    o.newton_tolerance = 1e-12;
    sparse_vs_dense(o, 0.03);
  }
}

TEST_CASE("sparse Jacobians: the marcher asks a SparseJacobian element for triplets only") {
  const RingFixture ring;
  const LinearModel model = ring.model();
  const AnnularSnub snub(snub_params(ring));
  const auto schedule = constant_speed(2.0 * pi * 20.0);
  for (bool condensed : {true, false}) {
    CAPTURE(condensed);
    long dense[2] = {0, 0}, sparse[2] = {0, 0};
    Trace h[2];
    for (int k = 0; k < 2; ++k) {
      const CountingSnub counting(snub, &dense[k], &sparse[k]);
      MarcherOptions o = fixed(Scheme::generalized_alpha, 2.5e-5);
      o.condensed_newton = condensed;
      o.sparse_jacobians = k == 0;
      h[k] = march(model, snub, {&counting}, *schedule, o, 0.01);
      REQUIRE(h[k].summary.ok());
    }
    CHECK(dense[0] == 0);
    CHECK(sparse[0] > h[0].summary.steps);
    CHECK(sparse[1] == 0);
    CHECK(dense[1] == sparse[0]);
    CHECK(history_difference(h[0].q, h[1].q) <= 1e-12);
  }
}

TEST_CASE("condensed Newton: the full sparse tangent (many touched DOFs) gives the dense solve's steps") {
  // condensed_sparse_above = 0 takes the sparse tangent (S - (1-af) B G B^T) X = -S B r at
  // every correction; the default (120) keeps this 16-node ring on the dense condensed
  // solve. Same Newton corrections up to round-off: same steps, iterations, history.
  const UnbalancedRing r;
  adaptive_and_fixed([&](MarcherOptions o, double duration) {
    o.condensed_sparse_above = 0;
    const Trace s = march(r.model, r.snub, r.elements, *r.schedule, o, duration);
    o.condensed_sparse_above = MarcherOptions{}.condensed_sparse_above;
    const Trace d = march(r.model, r.snub, r.elements, *r.schedule, o, duration);
    check_same(s, d);
  });
}
