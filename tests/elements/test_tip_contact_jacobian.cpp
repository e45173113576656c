// Blade-tip contact stage: exact Jacobians against central finite differences at
// random states in every regime (dynamic blades, lean, hade, ring / centre node /
// rigid casing, sliding and fixed friction), the symmetric Jacobian without
// friction on a flat profile, and the History plumbing of a law with state.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <random>

#include "element_test_support.hpp"
#include "gradient_check.hpp"
#include "rub/elements/tip_contact.hpp"
#include "tip_contact_fixture.hpp"

using namespace rub;
using namespace rub::testing;

namespace {

constexpr double kPi = std::numbers::pi;

// Smallest |E| over the points, relative to the clearance (FD steps must not
// straddle a contact onset), and the smallest distance of a contacting point's
// angle to a ring node (where the interpolation pair changes).
double closest_to_kink(const TipContact& e, const Step& s, const StageState& st,
                       const std::vector<double>& ring_angles, double clearance) {
  double m = 1e300;
  for (int i = 0; i < e.contact_points(); ++i) {
    const auto r = e.report(s, st.q, st.v, nullptr, i);
    m = std::min(m, std::abs(r.kinematics.incursion) / clearance);
    if (r.load.contact)
      for (double a : ring_angles) {
        const double d = std::remainder(r.kinematics.angle - a, 2 * kPi);
        m = std::min(m, std::abs(d) / 1e-4);
      }
  }
  return m;
}

void check_regime(const StageSpec& spec, unsigned seed, int wanted) {
  const TipContactParams prm = stage_params(spec);
  const TipContact e(prm);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  GradientCheckOptions opt;
  opt.q_scale = 1e-5;  // FD steps ~6e-11 m: the tilt columns move the tip by h_p or R times that
  opt.v_scale = 1e-2;
  int checked = 0, loaded = 0;
  for (int trial = 0; trial < 20 * wanted && checked < wanted; ++trial) {
    const StageState st = random_state(e, spec, rng);
    // Omega R ~ the slip velocity: the regularised friction is in its curved range.
    const Step s = step_at(0.3, 2 * kPi * unit(rng), 0.3 * unit(rng));
    if (closest_to_kink(e, s, st, prm.ring_angles, spec.clearance) < 0.01) continue;
    ++checked;
    const auto r = check_gradients(e, s, st.q, st.v, nullptr, opt);
    INFO(r.message, " worst dfdq ", r.dfdq_error, " dfdv ", r.dfdv_error);
    CHECK(r.ok(1e-6));
    loaded += r.force.cwiseAbs().maxCoeff() > 0.0;
  }
  CHECK(checked == wanted);
  CHECK(loaded > wanted / 3);
}

}  // namespace

TEST_CASE("Jacobians: dynamic blades, lean, hade, flexible ring with axial DOFs, sliding friction") {
  check_regime(StageSpec{}, 1, 60);
}

TEST_CASE("Jacobians: casing centre node, negative lean and hade") {
  StageSpec s;
  s.ring_nodes = 0;
  s.centre = true;
  s.lean = -0.3;
  s.hade = -0.25;
  check_regime(s, 2, 60);
}

TEST_CASE("Jacobians: rigid casing with a profile, fixed friction sense, rotor in the plane only") {
  StageSpec s;
  s.ring_nodes = 0;
  s.rotor_axial = false;
  s.sense = FrictionSense::rotation;
  check_regime(s, 3, 60);
}

TEST_CASE("Jacobians: no rotor node (blades on a rigid shaft), ring in the plane") {
  StageSpec s;
  s.rotor = false;
  s.axial_casing = false;
  s.hade = 0.0;
  // Without a rotor push the blades must reach the casing by themselves.
  s.clearance = 2e-5;
  check_regime(s, 4, 40);
}

TEST_CASE("Jacobians: virtual blades on a ring (annular_snub with exact geometry)") {
  StageSpec s;
  s.tip_nodes = 0;
  s.lean = 0.0;
  s.hade = 0.0;
  s.rotor_axial = false;
  s.axial_casing = false;
  check_regime(s, 5, 60);
}

TEST_CASE("without friction on a flat profile the Jacobian is symmetric (a potential)") {
  for (bool centre : {false, true}) {
    StageSpec spec;
    spec.friction = 0.0;
    spec.profile = false;
    spec.ring_nodes = 0;
    spec.centre = centre;
    const TipContact e(stage_params(spec));
    std::mt19937 rng(centre ? 41 : 42);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const Index n = static_cast<Index>(e.dofs().size());
    int loaded = 0;
    for (int trial = 0; trial < 40; ++trial) {
      const StageState st = random_state(e, spec, rng);
      const Step s = step_at(0.0, kPi * unit(rng), 300.0 * unit(rng));
      Eigen::VectorXd f(n);
      Eigen::MatrixXd jq(n, n), jv(n, n);
      Eigen::Ref<Eigen::MatrixXd> rq(jq), rv(jv);
      REQUIRE(e.evaluate(s, st.q, st.v, nullptr, f, &rq, &rv, nullptr) == Status::ok);
      CHECK((jq - jq.transpose()).norm() <= 1e-12 * jq.norm());
      CHECK(jv.norm() == 0.0);
      loaded += f.norm() > 0.0;
    }
    CHECK(loaded > 10);
  }
  // With friction it is not.
  StageSpec spec;
  spec.ring_nodes = 0;
  const TipContact e(stage_params(spec));
  std::mt19937 rng(43);
  const StageState st = random_state(e, spec, rng, 3.0);
  const Index n = static_cast<Index>(e.dofs().size());
  Eigen::VectorXd f(n);
  Eigen::MatrixXd jq(n, n);
  Eigen::Ref<Eigen::MatrixXd> rq(jq);
  e.evaluate(step_at(0, 0.3, 300.0), st.q, st.v, nullptr, f, &rq, nullptr, nullptr);
  CHECK((jq - jq.transpose()).norm() > 1e-3 * jq.norm());
}

namespace {

// A law with per-point state: the largest incursion seen so far (a stand-in for
// a blade's peak deflection). P = k max(E, 0) + b max(E_peak, 0) while in
// contact, so the committed history changes the force.
class PeakHistory final : public History {
 public:
  explicit PeakHistory(size_t n) : peak(n, 0.0) {}
  std::unique_ptr<History> clone() const override { return std::make_unique<PeakHistory>(*this); }
  void assign(const History& other) override {
    peak = dynamic_cast<const PeakHistory&>(other).peak;
  }
  void save(std::vector<double>* out) const override { out->insert(out->end(), peak.begin(), peak.end()); }
  void load(std::span<const double> in) override { peak.assign(in.begin(), in.end()); }
  std::vector<double> peak;
};

class PeakLaw final : public TipNormalLaw {
 public:
  std::unique_ptr<History> initial_history(int blades, int points) const override {
    return std::make_unique<PeakHistory>(size_t(blades * points));
  }
  Status evaluate(const Step&, const TipKinematics& in, const History* committed, History* trial,
                  TipLoad* out) const override {
    const double seen = dynamic_cast<const PeakHistory*>(committed)->peak[size_t(in.point)];
    if (trial) {
      double& p = dynamic_cast<PeakHistory*>(trial)->peak[size_t(in.point)];
      p = std::max(seen, in.incursion);
    }
    *out = TipLoad{};
    if (in.incursion > 0.0) {
      out->contact = true;
      out->load = 1e6 * in.incursion + 1e5 * seen;
      out->friction = 0.1 * out->load;
      out->dload_dE = 1e6;
      out->dfriction_dE = 1e5;
    }
    return Status::ok;
  }
  std::vector<std::string> point_probe_names() const override { return {"peak"}; }
  void point_probes(const Step&, const TipKinematics& in, const History* committed,
                    std::span<double> values) const override {
    values[0] = dynamic_cast<const PeakHistory*>(committed)->peak[size_t(in.point)];
  }
  std::string describe() const override { return "peak test law"; }
};

}  // namespace

TEST_CASE("a law with state: the same committed history gives the same trial; probes read it") {
  StageSpec spec;
  TipContactParams prm = stage_params(spec);
  prm.law = std::make_shared<PeakLaw>();
  const TipContact e(prm);
  CHECK(e.traits().has_history);
  const auto committed = e.initial_history();
  REQUIRE(committed);
  std::mt19937 rng(51);
  const Index n = static_cast<Index>(e.dofs().size());
  const StageState st = random_state(e, spec, rng, 3.0);  // 3 blades: push far enough
  const Step s = step_at(0.0, 0.4, 0.2);
  // Commit one step, then evaluate twice from it into differently dirty trials.
  auto t1 = committed->clone();
  Eigen::VectorXd f1(n), f2(n), f3(n);
  REQUIRE(e.evaluate(s, st.q, st.v, committed.get(), f1, nullptr, nullptr, t1.get()) == Status::ok);
  const auto& peak = dynamic_cast<const PeakHistory&>(*t1).peak;
  int raised = 0;
  for (double p : peak) raised += p > 0.0;
  CHECK(raised > 0);
  auto a = t1->clone(), b = t1->clone();
  dynamic_cast<PeakHistory&>(*b).peak.assign(peak.size(), 7.0);  // garbage in the trial
  REQUIRE(e.evaluate(s, 0.9 * st.q, st.v, t1.get(), f2, nullptr, nullptr, a.get()) == Status::ok);
  REQUIRE(e.evaluate(s, 0.9 * st.q, st.v, t1.get(), f3, nullptr, nullptr, b.get()) == Status::ok);
  CHECK(dynamic_cast<const PeakHistory&>(*a).peak == dynamic_cast<const PeakHistory&>(*b).peak);
  CHECK(f2 == f3);
  // The committed history changes the force (the law reads it) ...
  Eigen::VectorXd f0(n);
  e.evaluate(s, 0.9 * st.q, st.v, committed.get(), f0, nullptr, nullptr, nullptr);
  CHECK((f0 - f2).norm() > 0.0);
  // ... and the law's probe channel reports it.
  const auto names = e.probe_names();
  CHECK(names[4] == "blade1.LE.peak");
  Eigen::VectorXd p(static_cast<Index>(names.size()));
  e.probe(s, st.q, st.v, t1.get(), p);
  for (int i = 0; i < e.contact_points(); ++i) CHECK(p[5 * i + 4] == peak[size_t(i)]);
  // FD Jacobians with a committed history.
  GradientCheckOptions opt;
  opt.q_scale = 1e-6;
  opt.v_scale = 1e-2;
  const auto r = check_gradients(e, s, st.q, st.v, t1.get(), opt);
  INFO(r.message);
  CHECK(r.ok(1e-6));
}
