// Continuation over speed: a Duffing curve is followed through both folds
// (2 turning points reported), the branch between them is unstable (Hill) and
// the others stable; points stream to the callback; failures end with a clear
// status and keep the points found so far; bad options name the [harmonic] key.

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "hb_models.hpp"
#include "rub/harmonic/continuation.hpp"
#include "rub/model/error.hpp"

using namespace rub;

namespace {

// A cubic spring that fails (Status::fatal) above a speed: to lose a branch.
class FailingAbove final : public Element {
 public:
  FailingAbove(const Element& inner, double omega) : inner_(inner), omega_(omega) {}
  std::span<const Index> dofs() const override { return inner_.dofs(); }
  Traits traits() const override { return inner_.traits(); }
  Status evaluate(const Step& s, ConstVec q, ConstVec v, const History* c, Vec f, Mat* dq,
                  Mat* dv, History* t) const override {
    if (s.to.omega > omega_) return Status::fatal;
    return inner_.evaluate(s, q, v, c, f, dq, dv, t);
  }

 private:
  const Element& inner_;
  double omega_;
};

}  // namespace

TEST_CASE("continuation passes both folds of a Duffing curve; the middle branch is unstable") {
  test::Duffing d;
  HarmonicOptions o;
  o.harmonics = 5;
  o.from_omega = 0.5;
  o.to_omega = 2.0;
  o.step = 0.02;
  o.max_step = 0.05;
  std::vector<Solution> points;
  const auto summary =
      run_harmonic(d.model, d.elements(), o, [&points](const Solution& s) { points.push_back(s); });
  MESSAGE(summary.brief());
  REQUIRE(summary.ok());
  CHECK(summary.reached_end);
  CHECK(summary.points == static_cast<long>(points.size()));
  REQUIRE(summary.turning_points == 2);
  CHECK(points.front().omega == 0.5);
  CHECK(points.back().omega == doctest::Approx(2.0).epsilon(1e-12));
  // Hardening: the resonant branch folds back at the higher speed first.
  const double upper = summary.turning_point_omegas[0], lower = summary.turning_point_omegas[1];
  CHECK(upper > lower);
  CHECK(upper == doctest::Approx(1.27).epsilon(0.03));  // single-harmonic estimate (test_duffing)
  const long i0 = summary.turning_point_indices[0], i1 = summary.turning_point_indices[1];
  REQUIRE(i1 > i0 + 2);
  // Speed rises up to the first fold, falls between the folds, rises after.
  for (long i = 1; i < i0; ++i) CHECK(points[i].omega > points[i - 1].omega);
  for (long i = i0 + 1; i < i1; ++i) CHECK(points[i].omega < points[i - 1].omega);
  for (long i = i1 + 1; i < static_cast<long>(points.size()); ++i)
    CHECK(points[i].omega > points[i - 1].omega);
  // Stability: stable outside the folds, unstable strictly between them (one
  // point on each side of a fold may straddle it).
  for (long i = 0; i < static_cast<long>(points.size()); ++i) {
    const Solution& s = points[static_cast<size_t>(i)];
    CHECK(s.stability_computed);
    CHECK(s.stability_method == "hill");
    CHECK(s.floquet_multipliers.size() == 2);
    if (i < i0 - 1 || i > i1) CHECK_MESSAGE(s.stable, "point " << i << " omega " << s.omega);
    if (i > i0 && i < i1 - 1) {
      CHECK_MESSAGE(!s.stable, "point " << i << " omega " << s.omega);
      // A saddle: one real multiplier outside the unit circle.
      CHECK(s.floquet_multipliers.cwiseAbs().maxCoeff() > 1.0);
    }
    CHECK(s.residual_norm <= o.tolerance * s.residual_scale);
  }
  // The peak amplitude, near the upper fold, follows the single-harmonic estimate
  // A = F / (c w) (the damping force balances the load at the peak) to 1 %.
  double peak = 0.0, peak_w = 0.0;
  for (const Solution& s : points) {
    const double a = harmonic_amplitudes(s, 0)[1];
    if (a > peak) peak = a, peak_w = s.omega;
  }
  CHECK(peak == doctest::Approx(0.18 / (0.05 * peak_w)).epsilon(0.01));
}

TEST_CASE("a first point that does not converge ends with status and no points") {
  test::Duffing d;
  HarmonicOptions o;
  o.harmonics = 1;
  o.from_omega = 1.1;  // the linear start leads to a least-squares minimum that is no root
  o.to_omega = 2.0;
  int calls = 0;
  const auto summary = run_harmonic(d.model, d.elements(), o, [&calls](const Solution&) { ++calls; });
  CHECK(summary.status == "not converged");
  CHECK(summary.message.find("first point") != std::string::npos);
  CHECK(summary.message.find("not a root") != std::string::npos);
  CHECK(summary.points == 0);
  CHECK(calls == 0);
}

TEST_CASE("a lost branch keeps the points already delivered") {
  test::Duffing d;
  FailingAbove failing(*d.cubic, 0.8);
  HarmonicOptions o;
  o.harmonics = 3;
  o.from_omega = 0.5;
  o.to_omega = 1.0;
  o.step = 0.05;
  o.stability = StabilityMethod::none;
  std::vector<double> omegas;
  const auto summary = run_harmonic(d.model, {&failing, d.damper.get(), d.load.get()}, o,
                                    [&omegas](const Solution& s) { omegas.push_back(s.omega); });
  CHECK(summary.status == "continuation lost");
  CHECK(summary.message.find("lost after omega") != std::string::npos);
  CHECK(summary.points == static_cast<long>(omegas.size()));
  REQUIRE(omegas.size() >= 3);
  CHECK(omegas.back() <= 0.8);
  CHECK(omegas.back() > 0.75);
}

TEST_CASE("options are validated with the [harmonic] key in the message") {
  auto message = [](auto change) {
    HarmonicOptions o;
    change(o);
    try {
      o.validate();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(message([](HarmonicOptions& o) { o.harmonics = 0; }) ==
        "[harmonic] harmonics = 0: must be >= 1");
  CHECK(message([](HarmonicOptions& o) { o.samples = 14; }).find("[harmonic] samples = 14") == 0);
  CHECK(message([](HarmonicOptions& o) { o.nu = 0; }).find("[harmonic] nu") == 0);
  CHECK(message([](HarmonicOptions& o) { o.hill_max_size = -1; }).find("[harmonic] hill_max_size") ==
        0);
  CHECK(message([](HarmonicOptions& o) { o.min_step = 2, o.max_step = 1; })
            .find("[harmonic] min_step") == 0);
  CHECK(message([](HarmonicOptions& o) { o.max_points = 0; }).find("[harmonic] max_points") == 0);
  CHECK(message([](HarmonicOptions&) {}).empty());
  HarmonicOptions o;
  o.harmonics = 7;
  CHECK(o.resolved_samples() == 32);
  o.harmonics = 21;
  CHECK(o.resolved_samples() == 128);
}
