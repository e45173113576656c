// The AFT Jacobian of the condensed HB residual against central finite
// differences, both dr/dx and dr/domega, on a 3-DOF model with a cubic spring
// between two DOFs, a gap spring in contact over part of the period, a
// speed-dependent non-linear damper (velocity part and explicit omega
// dependence), a linear dashpot, loads, and a speed-dependent stiffness (square
// law) so that dS/domega and dqlin/domega are non-trivial.

#include <doctest/doctest.h>

#include <cmath>

#include "hb_models.hpp"
#include "rub/harmonic/solution.hpp"
#include "rub/harmonic/system.hpp"

using namespace rub;

namespace {

LinearModel speed_model() {
  Eigen::MatrixXd m = Eigen::Vector3d(1.0, 1.5, 0.8).asDiagonal();
  Eigen::MatrixXd k{{300.0, -100.0, 0.0}, {-100.0, 250.0, -80.0}, {0.0, -80.0, 180.0}};
  Eigen::MatrixXd k1 = 1.2 * k;
  std::vector<DofInfo> dofs(3);
  for (int i = 0; i < 3; ++i) dofs[static_cast<size_t>(i)].node = std::string("q").append(std::to_string(i + 1));
  SpeedStiffness sp;
  sp.k1 = k1.sparseView();
  sp.omega0 = 0.0;
  sp.omega1 = 30.0;
  return LinearModel(m.sparseView(), k.sparseView(), DofMap(dofs), sp, "speed model");
}

// Relative central-difference comparison of column j of `analytic`.
double column_error(const Eigen::VectorXd& analytic, const Eigen::VectorXd& fd) {
  const double scale = std::max(analytic.norm(), fd.norm());
  return scale == 0.0 ? 0.0 : (analytic - fd).norm() / scale;
}

}  // namespace

TEST_CASE("AFT Jacobian dr/dx and dr/domega agree with central differences") {
  const LinearModel model = speed_model();
  auto cubic = make_cubic_spring({0, 2, 4000.0, ""});
  auto gap = make_gap_spring({1, kGround, 0.004, 2000.0, ""});
  auto dash = make_dashpot({0, kGround, 0.5, ""});
  auto force = make_harmonic_force({0, 3.0, 1.0, 0.2, ""});
  auto force2 = make_harmonic_force({1, 1.0, 2.0, 0.0, ""});
  test::SpeedDamper damper(2, 0.3, 12.0);
  for (int h : {1, 3, 5}) {
    HarmonicOptions o;
    o.harmonics = h;
    o.samples = 64;
    HarmonicSystem sys(model, {cubic.get(), gap.get(), dash.get(), force.get(), force2.get(), &damper}, o);
    REQUIRE(sys.nonlinear_size() == 3);
    const Index dim = sys.unknowns();
    const double omega = 12.0;
    // A state with every harmonic present, large enough that the gap closes.
    Eigen::VectorXd x = 0.005 * Eigen::VectorXd::Random(dim);
    x.segment(sine_column(1) * 3, 3) += Eigen::Vector3d(0.01, 0.008, 0.006);
    Eigen::VectorXd r(dim), dw(dim);
    Eigen::MatrixXd j(dim, dim);
    Eigen::Ref<Eigen::MatrixXd> jr(j);
    Eigen::Ref<Eigen::VectorXd> dwr(dw);
    REQUIRE(sys.evaluate(x, omega, r, &jr, &dwr));
    // The gap must be in contact over part of the period for the check to bite.
    const Eigen::VectorXd gap_force = sys.force_samples().col(1);
    CHECK((gap_force.array() < 0.0).count() > 0);
    CHECK((gap_force.array() == 0.0).count() > 0);

    Eigen::VectorXd rp(dim), rm(dim);
    double worst = 0.0;
    for (Index c = 0; c < dim; ++c) {
      const double step = 1e-7;
      Eigen::VectorXd xp = x, xm = x;
      xp[c] += step;
      xm[c] -= step;
      REQUIRE(sys.evaluate(xp, omega, rp, nullptr, nullptr));
      REQUIRE(sys.evaluate(xm, omega, rm, nullptr, nullptr));
      worst = std::max(worst, column_error(j.col(c), (rp - rm) / (2 * step)));
    }
    // The gap spring's kink makes the force C0: a sample within step of the kink
    // costs O(step) accuracy, hence 1e-5 rather than the 1e-8 of smooth laws.
    CHECK(worst < 1e-5);
    const double hw = 1e-5 * omega;
    REQUIRE(sys.evaluate(x, omega + hw, rp, nullptr, nullptr));
    REQUIRE(sys.evaluate(x, omega - hw, rm, nullptr, nullptr));
    CHECK(column_error(dw, (rp - rm) / (2 * hw)) < 1e-6);
    // Without the explicit speed terms the check would fail: they matter here.
    CHECK(dw.norm() > 0.0);
  }
}

TEST_CASE("an element with history is marched over two periods and the second is kept") {
  // Jenkins element under q = A cos(phi), f = -k (q - s): on the settled cycle the
  // slider is left at s = A - fs/k at the top (f = -fs); going down it sticks,
  // f = k (A - q) - fs, until k (A - q) = 2 fs, then slips with f = +fs; going up
  // symmetrically. The first period starts from s = 0 and differs from this.
  Eigen::MatrixXd m = Eigen::MatrixXd::Identity(1, 1), k = 10.0 * Eigen::MatrixXd::Identity(1, 1);
  const LinearModel model = test::dense_model(m, k);
  const double kj = 5.0, fs = 1.0, a = 1.0;
  test::Jenkins jenkins(0, kj, fs);
  HarmonicOptions o;
  o.harmonics = 1;
  o.samples = 256;
  HarmonicSystem sys(model, {&jenkins}, o);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(3), r(3);
  x[cosine_column(1)] = a;
  REQUIRE(sys.evaluate(x, 2.0, r, nullptr, nullptr));
  const Eigen::VectorXd f = sys.force_samples().col(0);
  for (int s = 0; s < o.samples; ++s) {
    const double phi = 2.0 * 3.141592653589793 * s / o.samples;
    const double q = a * std::cos(phi);
    // Down stroke (the slider left at the top, f = -fs); up stroke likewise.
    const double expected = phi <= 3.141592653589793
                                ? (kj * (a - q) < 2.0 * fs ? kj * (a - q) - fs : fs)
                                : (kj * (q + a) < 2.0 * fs ? fs - kj * (q + a) : -fs);
    CHECK(f[s] == doctest::Approx(expected).epsilon(1e-12));
  }
}
