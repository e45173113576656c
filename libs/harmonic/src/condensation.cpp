// The linear part of harmonic balance condensed onto the non-linear DOFs (see
// condensation.hpp for the equations).

#include "rub/harmonic/condensation.hpp"

#include <Eigen/LU>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "rub/harmonic/solution.hpp"
#include "rub/model/error.hpp"

namespace rub {
namespace {

using Complex = std::complex<double>;
using ComplexSparse = Eigen::SparseMatrix<Complex>;

}  // namespace

LinearPart::LinearPart(const LinearStructure& structure, std::vector<Index> nonlinear_dofs,
                       int harmonics, int samples, int nu)
    : structure_(structure),
      model_(structure.model()),
      loads_(structure.elements_with({ElementRole::load})),
      nl_(std::move(nonlinear_dofs)),
      load_rows_(structure.dofs_of({ElementRole::load})),
      h_(harmonics),
      n_(samples),
      nu_(nu),
      aft_(harmonics, samples),
      blocks_(static_cast<size_t>(harmonics + 1)),
      loads_k_(static_cast<size_t>(harmonics + 1)) {}

bool LinearPart::load_amplitudes(double omega, std::vector<Eigen::VectorXcd>* out) {
  const Index n = model_.size();
  out->assign(static_cast<size_t>(h_ + 1), Eigen::VectorXcd::Zero(n));
  if (load_rows_.empty()) return true;
  const Index rows = static_cast<Index>(load_rows_.size());
  Eigen::MatrixXd samples = Eigen::MatrixXd::Zero(n_, rows);
  const double w = omega / nu_;
  for (const Element* e : loads_) {
    const auto dofs = e->dofs();
    const Index ne = static_cast<Index>(dofs.size());
    Eigen::VectorXd zero = Eigen::VectorXd::Zero(ne), f(ne);
    std::vector<Index> col(dofs.size());
    for (size_t i = 0; i < dofs.size(); ++i)
      col[i] = std::lower_bound(load_rows_.begin(), load_rows_.end(), dofs[i]) - load_rows_.begin();
    for (int s = 0; s < n_; ++s) {
      // t_n = n T / N with T = 2 pi / w; theta = omega t.
      const double t = (w > 0.0) ? 2.0 * std::numbers::pi * s / (n_ * w) : 0.0;
      const Instant at{t, omega * t, omega, 0.0};
      const Status st = e->evaluate(Step{at, at}, zero, zero, nullptr, f, nullptr, nullptr,
                                    nullptr);
      if (st != Status::ok || !f.allFinite()) {
        message_ = e->describe() + " failed at omega = " + std::to_string(omega) + " rad/s";
        return false;
      }
      for (Index i = 0; i < ne; ++i) samples(s, col[static_cast<size_t>(i)]) += f[i];
    }
  }
  Eigen::MatrixXd coef(rows, 2 * h_ + 1);
  aft_.forward(samples, coef);
  for (Index r = 0; r < rows; ++r) {
    const Index row = load_rows_[static_cast<size_t>(r)];
    (*out)[0][row] = coef(r, 0);
    for (int k = 1; k <= h_; ++k)
      (*out)[static_cast<size_t>(k)][row] = Complex(coef(r, cosine_column(k)),
                                                    -coef(r, sine_column(k)));
  }
  return true;
}

namespace {

// Models up to this size use dense complex LU (no sparse analysis overhead).
constexpr Index kDenseLimit = 200;

// The blocks of harmonic k from a factorised D_k (dense or sparse solver).
// dd is D'_k (only read when derivatives); returns false when not finite.
template <class Solver, class Matrix>
bool fill_block(Solver& lu, const Eigen::MatrixXcd& b, const std::vector<Index>& nl,
                const Eigen::VectorXcd& p, const Eigen::VectorXcd* dp, const Matrix* dd,
                HarmonicBlock* blk) {
  const Index m = static_cast<Index>(nl.size());
  // Eigen's triangular solve takes a reference to element (0, 0) of the right-hand
  // side, undefined for an empty one (no non-linear DOFs): skip the solve then.
  if (m > 0) {
    blk->x = lu.solve(b);
  } else {
    blk->x.resize(b.rows(), 0);
  }
  blk->z = lu.solve(p);
  Eigen::MatrixXcd& r = blk->r;
  r.resize(m, m);
  blk->qlin.resize(m);
  for (Index i = 0; i < m; ++i) {
    r.row(i) = blk->x.row(nl[static_cast<size_t>(i)]);
    blk->qlin[i] = blk->z[nl[static_cast<size_t>(i)]];
  }
  if (m > 0) {
    blk->s = Eigen::PartialPivLU<Eigen::MatrixXcd>(r).inverse();
  } else {
    blk->s.resize(0, 0);
  }
  if (!blk->x.allFinite() || !blk->z.allFinite() || !blk->s.allFinite()) return false;
  if (dd && m == 0) {
    blk->ds.resize(0, 0);
    blk->dqlin.resize(0);
  } else if (dd) {
    const Eigen::MatrixXcd y = lu.transpose().solve(b);
    const Eigen::MatrixXcd dr = -(y.transpose() * ((*dd) * blk->x));
    blk->ds = -(blk->s * dr * blk->s);
    blk->dqlin = y.transpose() * (*dp - (*dd) * blk->z);
  }
  return true;
}

}  // namespace

bool LinearPart::update(double omega, bool derivatives) {
  if (valid_ && omega == omega_ && (!derivatives || derivatives_)) return true;
  valid_ = false;
  omega_ = -1.0;  // the blocks are rewritten below
  const Index n = model_.size();
  const Index m = static_cast<Index>(nl_.size());
  const ComplexSparse kc = stiffness(omega).cast<Complex>();
  const ComplexSparse cc = damping(omega).cast<Complex>();
  const ComplexSparse mc = model_.mass().cast<Complex>();
  if (!load_amplitudes(omega, &loads_k_)) return false;

  ComplexSparse dk, dc;
  std::vector<Eigen::VectorXcd> dp;
  if (derivatives) {
    const double h = 1e-6 * std::max(std::abs(omega), 1.0);
    dk = ((stiffness(omega + h) - stiffness(omega - h)) / (2.0 * h)).cast<Complex>();
    dc = ((damping(omega + h) - damping(omega - h)) / (2.0 * h)).cast<Complex>();
    std::vector<Eigen::VectorXcd> pp, pm;
    if (!load_amplitudes(omega + h, &pp) || !load_amplitudes(omega - h, &pm)) return false;
    dp.resize(pp.size());
    for (size_t k = 0; k < pp.size(); ++k) dp[k] = (pp[k] - pm[k]) / (2.0 * h);
  }

  Eigen::MatrixXcd b = Eigen::MatrixXcd::Zero(n, m);
  for (Index j = 0; j < m; ++j) b(nl_[static_cast<size_t>(j)], j) = 1.0;
  const double w = omega / nu_;
  const bool dense = n <= kDenseLimit;
  Eigen::MatrixXcd kd, cd, md, dkd, dcd;
  if (dense) {
    kd = Eigen::MatrixXcd(kc), cd = Eigen::MatrixXcd(cc), md = Eigen::MatrixXcd(mc);
    if (derivatives) dkd = Eigen::MatrixXcd(dk), dcd = Eigen::MatrixXcd(dc);
  }
  Eigen::SparseLU<ComplexSparse, Eigen::COLAMDOrdering<int>> slu;
  Eigen::PartialPivLU<Eigen::MatrixXcd> dlu;
  for (int k = 0; k <= h_; ++k) {
    HarmonicBlock& blk = blocks_[static_cast<size_t>(k)];
    const double kw = k * w;
    const Complex ik(0.0, static_cast<double>(k) / nu_), ikw(0.0, kw);
    const double dm = 2.0 * k * k * w / nu_;
    std::ostringstream where;
    where << "the dynamic stiffness of harmonic " << k << " at omega = " << omega
          << " rad/s is singular";
    const Eigen::VectorXcd* dpk = derivatives ? &dp[static_cast<size_t>(k)] : nullptr;
    bool ok;
    if (dense) {
      dlu.compute(kd + ikw * cd - (kw * kw) * md);
      if (!(dlu.rcond() > 1e-15)) {
        message_ = where.str();
        return false;
      }
      Eigen::MatrixXcd dd;
      if (derivatives) dd = dkd + ik * cd + ikw * dcd - dm * md;
      ok = fill_block(dlu, b, nl_, loads_k_[static_cast<size_t>(k)], dpk,
                      derivatives ? &dd : nullptr, &blk);
    } else {
      ComplexSparse d = kc + ikw * cc - (kw * kw) * mc;
      d.makeCompressed();
      slu.compute(d);
      if (slu.info() != Eigen::Success) {
        message_ = where.str() + " (" + slu.lastErrorMessage() + ")";
        return false;
      }
      ComplexSparse dd;
      if (derivatives) dd = dk + ik * cc + ikw * dc - dm * mc;
      ok = fill_block(slu, b, nl_, loads_k_[static_cast<size_t>(k)], dpk,
                      derivatives ? &dd : nullptr, &blk);
    }
    if (!ok) {
      message_ = where.str();
      return false;
    }
  }
  omega_ = omega;
  derivatives_ = derivatives;
  valid_ = true;
  return true;
}

}  // namespace rub
