// Hill's method by shift-invert Arnoldi (hill_solver = arnoldi) against dense
// Hill and shooting: the closed-form exponents of a damped 40-DOF chain, and the
// stability verdict and largest multiplier along the Duffing, gap and Jeffcott
// rub branches (stable and unstable points, both folds).

#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "hb_models.hpp"
#include "rub/elements/centreline_snub.hpp"
#include "rub/elements/unbalance.hpp"
#include "rub/harmonic/continuation.hpp"
#include "rub/harmonic/stability.hpp"

using namespace rub;

namespace {

double max_multiplier(const StabilityResult& s) { return s.multipliers.cwiseAbs().maxCoeff(); }

// Continues the branch with Hill (dense) and checks, point by point, that the
// Arnoldi verdict and largest |multiplier| agree; shooting at one stable point and
// the middle unstable one. Returns the number of unstable points.
long compare_along_branch(const LinearModel& model, std::vector<const Element*> elements,
                          HarmonicOptions o, int shooting_steps, double shoot_tol) {
  o.stability = StabilityMethod::hill;
  o.hill_solver = HillSolver::dense;
  HarmonicSystem sys(model, elements, o);
  std::vector<Solution> points;
  const auto summary = continuation(sys, o, [&](const Solution& s) { points.push_back(s); });
  REQUIRE_MESSAGE(summary.ok(), summary.message);
  REQUIRE(summary.turning_points >= 2);
  HarmonicOptions a = o;
  a.hill_solver = HillSolver::arnoldi;
  a.hill_eigenvalues = 4;
  long unstable = 0, disagree = 0;
  double worst = 0.0;
  const Solution* stable_point = nullptr;
  std::vector<const Solution*> unstable_points;
  const Index m = sys.nonlinear_size();
  const Index c = 2 * sys.harmonics() + 1;
  for (const Solution& s : points) {
    // The condensed unknowns: the non-linear DOFs' coefficients, column by column.
    Eigen::VectorXd x(m * c);
    for (Index col = 0; col < c; ++col)
      for (Index i = 0; i < m; ++i)
        x[col * m + i] = s.coefficients(sys.nonlinear_dofs()[static_cast<size_t>(i)], col);
    const StabilityResult st = hill_stability(sys, x, s.omega, a);
    REQUIRE_MESSAGE(st.computed, st.message);
    if (st.stable != s.stable) ++disagree;
    const double dense = s.floquet_multipliers.cwiseAbs().maxCoeff();
    worst = std::max(worst, std::abs(max_multiplier(st) - dense) / dense);
    if (!s.stable) ++unstable;
    if (!s.stable) unstable_points.push_back(&s);
    if (s.stable && !stable_point && &s != &points.front()) stable_point = &s;
  }
  MESSAGE(points.size() << " points, " << unstable << " unstable; Arnoldi vs dense: " << disagree
                        << " verdicts differ, largest |mu| within " << worst);
  CHECK(disagree == 0);
  CHECK(worst < 1e-6);
  // Shooting in the middle of the unstable points: Hill is unreliable next to
  // a non-smooth fold (stability.hpp), wherever its eigenvalues come from.
  REQUIRE(!unstable_points.empty());
  const Solution* unstable_point = unstable_points[unstable_points.size() / 2];
  REQUIRE(stable_point != nullptr);
  for (const Solution* s : {stable_point, unstable_point}) {
    HarmonicOptions so = o;
    so.shooting_steps = shooting_steps;
    const StabilityResult sh = shooting_stability(sys, *s, so);
    REQUIRE_MESSAGE(sh.computed, sh.message);
    const double hill = s->floquet_multipliers.cwiseAbs().maxCoeff();
    MESSAGE("omega " << s->omega << ": max |mu| Hill " << hill << ", shooting "
                     << max_multiplier(sh));
    CHECK(sh.stable == s->stable);
    CHECK(max_multiplier(sh) == doctest::Approx(hill).epsilon(shoot_tol));
  }
  return unstable;
}

}  // namespace

TEST_CASE("Arnoldi Hill: a damped 40-DOF chain's exponents, as the dense method finds them") {
  const int n = 40;
  Eigen::MatrixXd mm = Eigen::MatrixXd::Identity(n, n), kk = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    kk(i, i) = 2.0e4;
    if (i + 1 < n) kk(i, i + 1) = kk(i + 1, i) = -1.0e4;
  }
  const LinearModel model = test::dense_model(mm, kk);
  std::vector<std::unique_ptr<Element>> owned;
  std::vector<const Element*> el;
  for (int i = 0; i < n; ++i) {
    owned.push_back(make_dashpot({i, kGround, 0.5 + 0.02 * i, ""}));
    el.push_back(owned.back().get());
  }
  owned.push_back(make_cubic_spring({n - 1, kGround, 1e3, ""}));
  el.push_back(owned.back().get());
  owned.push_back(make_harmonic_force({n - 1, 1.0, 1.0, 0.0, ""}));
  el.push_back(owned.back().get());
  HarmonicOptions o;
  o.harmonics = 5;
  o.hill_solver = HillSolver::dense;
  HarmonicSystem sys(model, el, o);
  const double omega = 37.0;
  const Eigen::VectorXd x = sys.linear_start(omega);
  const StabilityResult dense = hill_stability(sys, x, omega, o);
  REQUIRE(dense.computed);
  HarmonicOptions a = o;
  a.hill_solver = HillSolver::arnoldi;
  const StabilityResult arn = hill_stability(sys, x, omega, a);
  REQUIRE_MESSAGE(arn.computed, arn.message);
  MESSAGE(arn.message);
  // Every exponent Arnoldi returns is one of the dense method's, and the slowest
  // decay (the one that decides stability) is found.
  double far = 0.0;
  for (Index i = 0; i < arn.exponents.size(); ++i) {
    double best = 1e300;
    for (Index j = 0; j < dense.exponents.size(); ++j)
      best = std::min(best, std::abs(arn.exponents[i] - dense.exponents[j]));
    far = std::max(far, best);
  }
  CHECK(arn.exponents.size() >= 4);
  CHECK(far < 1e-7 * omega);
  CHECK(arn.exponents.real().maxCoeff() ==
        doctest::Approx(dense.exponents.real().maxCoeff()).epsilon(1e-8));
  CHECK(arn.stable == dense.stable);
}

TEST_CASE("Arnoldi Hill agrees with dense Hill and shooting along the Duffing branch") {
  const test::Duffing d;
  HarmonicOptions o;
  o.harmonics = 7;
  o.from_omega = 0.8;
  o.to_omega = 1.6;
  o.step = 0.02;
  o.max_step = 0.05;
  CHECK(compare_along_branch(d.model, d.elements(), o, 2000, 2e-3) > 0);
}

TEST_CASE("Arnoldi Hill agrees with dense Hill and shooting along the gap oscillator's branch") {
  // m q'' + c q' + k q + kc max(q - g, 0) = F cos(W t): the hardening branch folds twice.
  const LinearModel model =
      test::dense_model(Eigen::MatrixXd::Identity(1, 1), Eigen::MatrixXd::Identity(1, 1));
  auto gap = make_gap_spring({0, kGround, 1.0, 3.0, ""});
  auto damper = make_dashpot({0, kGround, 0.04, ""});
  auto load = make_harmonic_force({0, 0.12, 1.0, 0.0, ""});
  HarmonicOptions o;
  o.harmonics = 12;
  o.from_omega = 0.8;
  o.to_omega = 2.0;
  o.step = 0.01;
  o.max_step = 0.02;
  CHECK(compare_along_branch(model, {gap.get(), damper.get(), load.get()}, o, 4000, 2e-2) > 0);
}

TEST_CASE("Arnoldi Hill agrees with dense Hill and shooting along the Jeffcott rub branch") {
  // validation/jeffcott/jeffcott_rub.toml: 10 kg disk, k = 1e6 N/m, c = 300 N s/m,
  // me = 5e-4 kg m, a snubber ring at 1e-4 m (2e6 N/m, friction 0.05).
  const LinearModel model = test::dense_model(10.0 * Eigen::MatrixXd::Identity(2, 2),
                                              1e6 * Eigen::MatrixXd::Identity(2, 2));
  auto dx = make_dashpot({0, kGround, 300.0, ""});
  auto dy = make_dashpot({1, kGround, 300.0, ""});
  auto unb = make_unbalance({.dof_x = 0, .dof_y = 1, .me = 5e-4});
  CentrelineSnubParams p;
  p.clearance = 1e-4;
  p.stiffness = 2e6;
  p.friction = 0.05;
  auto snub = std::make_unique<CentrelineSnub>(p);
  HarmonicOptions o;
  o.harmonics = 5;
  o.samples = 64;
  o.from_omega = 250.0;
  o.to_omega = 600.0;
  o.max_step = 10.0;
  CHECK(compare_along_branch(model, {dx.get(), dy.get(), unb.get(), snub.get()}, o, 2000, 2e-3) >
        0);
}
