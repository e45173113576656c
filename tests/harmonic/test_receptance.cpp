// The receptance methods of the linear part (condensation.hpp, issue 13 item 4)
// against the direct solve R_k = B^T D_k^{-1} B, qlin_k = B^T D_k^{-1} P_k with
// D_k = K - (k w)^2 M + i k w C (dense LU in the test):
//  - modal synthesis, Rayleigh damping plus local dashpots: R_k, S_k, qlin_k, their
//    W-derivatives and the full response to 1e-10 at speeds below, near and above
//    resonances (exact: the defect of the modal damping is rounding);
//  - factorised by KLU (n > 200) to the same 1e-10, with the analysis kept;
//  - modal synthesis on non-proportional damping (a Rayleigh matrix of another
//    stiffness): automatic falls back to factorised; forced modal drops the
//    off-diagonal modal damping and its error is stated (and bounded) here.

#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <complex>
#include <cstdio>

#include "hb_models.hpp"
#include "rub/elements/damping.hpp"
#include "rub/harmonic/condensation.hpp"
#include "rub/model/error.hpp"
#include "rub/structure/linear_structure.hpp"

using namespace rub;
using Complex = std::complex<double>;

namespace {

// A chain of n masses (ground spring at the left end), masses and springs varied
// so that no two modes coincide.
LinearModel varied_chain(int n) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n), k = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    m(i, i) = 1.0 + 0.3 * std::sin(1.7 * i);
    const double ki = 400.0 * (1.0 + 0.2 * std::cos(0.9 * i));
    k(i, i) += ki;
    if (i > 0) k(i - 1, i - 1) += ki, k(i - 1, i) -= ki, k(i, i - 1) -= ki;
  }
  return test::dense_model(m, k);
}

struct Case {
  LinearModel model;
  std::vector<std::unique_ptr<Element>> owned;
  std::vector<const Element*> elements;
  std::vector<Index> nl;
  explicit Case(int n, bool proportional) : model(varied_chain(n)) {
    if (proportional) {
      owned.push_back(make_rayleigh_damping({0.3, 2e-4, "", false}, model));
    } else {
      // beta K' with K' the chain with other springs: not diagonal in the modes.
      const LinearModel other = test::dense_model(Eigen::MatrixXd(model.mass()),
                                                  Eigen::MatrixXd(varied_chain(n).stiffness()) +
                                                      200.0 * Eigen::MatrixXd::Identity(n, n));
      Eigen::MatrixXd ko = Eigen::MatrixXd(other.stiffness());
      ko(0, 0) *= 3.0;
      const LinearModel skewed = test::dense_model(Eigen::MatrixXd(model.mass()), ko);
      owned.push_back(make_rayleigh_damping({0.0, 4e-4, "", false}, skewed));
    }
    owned.push_back(make_dashpot({n - 1, kGround, 0.8, ""}));         // local, at a non-linear DOF
    owned.push_back(make_dashpot({n / 3, n / 3 + 1, 0.5, ""}));       // local, inside the chain
    owned.push_back(make_harmonic_force({n / 2, 2.0, 1.0, 0.2, ""}));
    owned.push_back(make_harmonic_force({1, 0.5, 3.0, -0.4, ""}));
    owned.push_back(make_cubic_spring({n - 1, kGround, 1e3, ""}));
    owned.push_back(make_cubic_spring({n / 4, kGround, 1e3, ""}));
    for (const auto& e : owned) elements.push_back(e.get());
  }
};

// R_k, qlin_k and the full response to F by dense LU of D_k (k w = om).
struct Direct {
  Eigen::MatrixXcd r;
  Eigen::VectorXcd qlin, q;
};
Direct direct(const LinearStructure& s, const std::vector<Index>& nl, double om,
              const Eigen::VectorXcd& p, const Eigen::VectorXcd& f) {
  const Eigen::MatrixXd k = Eigen::MatrixXd(s.stiffness(0.0)), c = Eigen::MatrixXd(s.damping(0.0));
  const Eigen::MatrixXd m = Eigen::MatrixXd(s.model().mass());
  const Eigen::MatrixXcd d = k.cast<Complex>() - om * om * m.cast<Complex>() +
                             Complex(0.0, om) * c.cast<Complex>();
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(d);
  const Index n = k.rows(), nn = static_cast<Index>(nl.size());
  Eigen::MatrixXcd b = Eigen::MatrixXcd::Zero(n, nn);
  for (Index j = 0; j < nn; ++j) b(nl[static_cast<size_t>(j)], j) = 1.0;
  const Eigen::MatrixXcd x = lu.solve(b);
  const Eigen::VectorXcd z = lu.solve(p);
  Direct out;
  out.r = b.transpose() * x;
  out.qlin = b.transpose() * z;
  out.q = z + x * f;
  return out;
}

double rel(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) {
  return (a - b).norm() / b.norm();
}

// Largest relative differences of R, qlin and the full response from the direct
// solve over harmonics 0..H at the speeds, and of S', qlin' from central differences.
struct Errors {
  double r = 0.0, qlin = 0.0, q = 0.0, ds = 0.0, dqlin = 0.0;
};
Errors compare(const Case& c, ReceptanceMethod method, std::initializer_list<double> speeds,
               std::string* used = nullptr) {
  LinearStructure s(c.model, c.elements);
  const std::vector<Index> nl = s.dofs_of({ElementRole::nonlinear});
  const int h = 4;
  LinearPart lp(s, nl, h, 16, 1, method);
  Errors e;
  const Index nn = static_cast<Index>(nl.size());
  Eigen::MatrixXcd f = Eigen::MatrixXcd::Random(nn, h + 1);
  for (double omega : speeds) {
    REQUIRE(lp.update(omega, true));
    Eigen::MatrixXcd q;
    lp.full_response(f, &q);
    for (int k = 0; k <= h; ++k) {
      const HarmonicBlock& blk = lp.block(k);
      const Direct d = direct(s, nl, k * omega, lp.load(k), f.col(k));
      e.r = std::max(e.r, rel(blk.r, d.r));
      if (d.qlin.norm() > 0.0) e.qlin = std::max(e.qlin, rel(blk.qlin, d.qlin));
      e.q = std::max(e.q, rel(q.col(k), d.q));
    }
    // Derivatives against central differences of this method's own blocks.
    const double dw = 1e-5 * omega;
    std::vector<HarmonicBlock> plus, minus, at;
    for (int k = 0; k <= h; ++k) at.push_back(lp.block(k));
    REQUIRE(lp.update(omega + dw, false));
    for (int k = 0; k <= h; ++k) plus.push_back(lp.block(k));
    REQUIRE(lp.update(omega - dw, false));
    for (int k = 0; k <= h; ++k) minus.push_back(lp.block(k));
    for (int k = 1; k <= h; ++k) {
      const Eigen::MatrixXcd fd = (plus[k].s - minus[k].s) / (2.0 * dw);
      e.ds = std::max(e.ds, rel(at[static_cast<size_t>(k)].ds, fd));
      const Eigen::VectorXcd fq = (plus[k].qlin - minus[k].qlin) / (2.0 * dw);
      // Harmonics without a load have qlin = 0 up to rounding: nothing to difference.
      if (at[static_cast<size_t>(k)].qlin.norm() > 1e-12) e.dqlin = std::max(e.dqlin, rel(at[static_cast<size_t>(k)].dqlin, fq));
    }
  }
  if (used) *used = lp.method_name();
  return e;
}

}  // namespace

TEST_CASE("modal synthesis equals the direct solve for Rayleigh plus local damping") {
  const Case c(60, true);
  std::string used;
  // The first modes are near 2.5, 7.5, 12 rad/s: below, near and between them.
  const Errors e = compare(c, ReceptanceMethod::modal, {0.9, 2.55, 6.0}, &used);
  CHECK(used == "modal");
  MESSAGE("modal, proportional: R " << e.r << ", qlin " << e.qlin << ", full response " << e.q
                                    << ", S' " << e.ds << ", qlin' " << e.dqlin);
  CHECK(e.r < 1e-10);
  CHECK(e.qlin < 1e-10);
  CHECK(e.q < 1e-10);
  // Central differences of step 1e-5 omega, near a resonance: truncation ~1e-6.
  CHECK(e.ds < 1e-4);
  CHECK(e.dqlin < 1e-4);
}

TEST_CASE("KLU with its analysis kept equals the direct solve") {
  const Case c(240, false);  // above the dense limit (200 DOFs)
  std::string used;
  const Errors e = compare(c, ReceptanceMethod::factorised, {0.9, 2.55, 6.0}, &used);
  CHECK(used == "factorised (KLU)");
  MESSAGE("KLU: R " << e.r << ", qlin " << e.qlin << ", full response " << e.q << ", S' " << e.ds
                    << ", qlin' " << e.dqlin);
  CHECK(e.r < 1e-10);
  CHECK(e.qlin < 1e-10);
  CHECK(e.q < 1e-10);
  CHECK(e.ds < 1e-4);
  CHECK(e.dqlin < 1e-4);
}

TEST_CASE("automatic picks modal only where it is exact") {
  std::string used;
  (void)compare(Case(240, true), ReceptanceMethod::automatic, {2.0}, &used);
  CHECK(used == "modal");
  (void)compare(Case(240, false), ReceptanceMethod::automatic, {2.0}, &used);
  CHECK(used == "factorised (KLU)");
  (void)compare(Case(60, true), ReceptanceMethod::automatic, {2.0}, &used);
  CHECK(used == "factorised (dense LU)");  // small: the dense LU is as cheap
}

TEST_CASE("modal synthesis on non-proportional damping: the error of the approximation") {
  const Case c(60, false);
  LinearStructure s(c.model, c.elements);
  LinearPart probe(s, s.dofs_of({ElementRole::nonlinear}), 2, 8, 1, ReceptanceMethod::modal);
  REQUIRE(probe.update(1.0, false));
  CHECK(probe.method_name() == "modal (modal-damping approximation)");
  const double defect = probe.damping_defect();
  CHECK(defect > 1e-3);  // far from proportional: not claimed exact
  std::string used;
  const Errors e = compare(c, ReceptanceMethod::modal, {0.9, 2.55, 6.0}, &used);
  MESSAGE("modal-damping approximation (damping defect " << defect << "): R " << e.r << ", qlin "
                                                         << e.qlin << ", full response " << e.q);
  std::printf("modal-damping approximation, damping defect %.3g: max relative error of R %.3g, "
              "qlin %.3g, full response %.3g (speeds 0.9, 2.55, 6 rad/s, H = 4)\n",
              defect, e.r, e.qlin, e.q);
  // The error is real (the test would catch a method claimed exact) and bounded
  // by the damping's share of the dynamic stiffness.
  CHECK(e.r > 1e-8);
  CHECK(e.r < 0.5);
}

TEST_CASE("modal on a speed-dependent structure is bad input naming the key") {
  const Case c(30, true);
  // K(W) by the square law between K0 at rest and 1.2 K0 at 10 rad/s, and a Rayleigh
  // damping refreshed from it (beta K(W)): the linear part changes with the speed.
  SpeedStiffness two_speeds;
  two_speeds.k1 = 1.2 * c.model.stiffness();
  two_speeds.omega1 = 10.0;
  LinearModel model(c.model.mass(), c.model.stiffness(), c.model.dofs(), two_speeds);
  std::vector<const Element*> elements = c.elements;
  auto refreshed = make_rayleigh_damping({0.0, 1e-4, "", true}, model);
  elements.push_back(refreshed.get());
  LinearStructure s(model, elements);
  REQUIRE(s.speed_dependent());
  LinearPart lp(s, s.dofs_of({ElementRole::nonlinear}), 2, 8, 1, ReceptanceMethod::modal);
  // Twice: the second update after the refusal once crashed (the object was left
  // half-built); it must refuse again with the same message.
  std::string first;
  for (int call = 0; call < 2; ++call) {
    bool refused = false;
    try {
      lp.update(1.0 + call, call == 1);
    } catch (const InputError& err) {
      refused = true;
      const std::string what = err.what();
      CHECK(what.find("receptance = modal") != std::string::npos);
      if (call == 0) first = what;
      else CHECK(what == first);
    }
    CHECK(refused);
  }
}
