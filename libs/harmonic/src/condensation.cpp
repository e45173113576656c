// The linear part of harmonic balance condensed onto the non-linear DOFs (see
// condensation.hpp for the equations).

#include "rub/harmonic/condensation.hpp"

#include <Eigen/LU>
#include <Eigen/SparseLU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "klu_lu.hpp"
#include "modal_receptance.hpp"
#include "rub/harmonic/solution.hpp"
#include "rub/model/error.hpp"

namespace rub {
namespace {

using Complex = std::complex<double>;
using ComplexSparse = Eigen::SparseMatrix<Complex>;

}  // namespace

LinearPart::LinearPart(const LinearStructure& structure, std::vector<Index> nonlinear_dofs,
                       int harmonics, int samples, int nu, ReceptanceMethod method)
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
      loads_k_(static_cast<size_t>(harmonics + 1)),
      method_(method) {}

LinearPart::~LinearPart() = default;

bool LinearPart::load_amplitudes(double omega, std::vector<Eigen::VectorXcd>* out) {
  const Index n = model_.size();
  out->resize(static_cast<size_t>(h_ + 1));  // storage kept from call to call
  for (Eigen::VectorXcd& v : *out) v.setZero(n);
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

// The blocks of harmonic k from a factorised D_k: solve(rhs) overwrites rhs with
// D_k^{-1} rhs, tsolve(rhs) with D_k^{-T} rhs (null: D_k is symmetric, Y_k = X_k).
// dd is D'_k (only read when derivatives); returns false when not finite.
template <class Solve, class TSolve, class Matrix>
bool fill_block(const Solve& solve, const TSolve* tsolve, const Eigen::MatrixXcd& b,
                const std::vector<Index>& nl, const Eigen::VectorXcd& p,
                const Eigen::VectorXcd* dp, const Matrix* dd, HarmonicBlock* blk) {
  const Index m = static_cast<Index>(nl.size());
  // Eigen's triangular solve takes a reference to element (0, 0) of the right-hand
  // side, undefined for an empty one (no non-linear DOFs): skip the solve then.
  if (m > 0) {
    blk->x = b;
    solve(&blk->x);
  } else {
    blk->x.resize(b.rows(), 0);
  }
  Eigen::MatrixXcd z = p;
  solve(&z);
  blk->z = z.col(0);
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
    Eigen::MatrixXcd y = b;
    if (tsolve)
      (*tsolve)(&y);
    else
      y = blk->x;
    const Eigen::MatrixXcd dr = -(y.transpose() * ((*dd) * blk->x));
    blk->ds = -(blk->s * dr * blk->s);
    blk->dqlin = y.transpose() * (*dp - (*dd) * blk->z);
  }
  return true;
}

// Some entry of v on `rows` (the only rows where v may be non-zero) is not zero.
bool any_nonzero(const Eigen::VectorXcd& v, const std::vector<Index>& rows) {
  for (Index r : rows)
    if (v[r] != Complex(0.0)) return true;
  return false;
}

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// |A - A^T| <= 1e-14 |A| (max norms): exactly symmetric up to rounding.
bool is_symmetric(const ComplexSparse& a) {
  const ComplexSparse d = a - ComplexSparse(a.transpose());
  double dmax = 0.0, amax = 0.0;
  for (Index i = 0; i < d.nonZeros(); ++i) dmax = std::max(dmax, std::abs(d.valuePtr()[i]));
  for (Index i = 0; i < a.nonZeros(); ++i) amax = std::max(amax, std::abs(a.valuePtr()[i]));
  return dmax <= 1e-14 * amax;
}

// automatic chooses modal between kDenseLimit and kModalAutoSize DOFs, with at most
// kModalAutoBoundary boundary rows (below kDenseLimit the dense LU is as cheap).
constexpr Index kModalAutoSize = 600;
constexpr Index kModalAutoBoundary = 64;

}  // namespace

void LinearPart::resolve() {
  // A refused method stays refused: every later update throws the same InputError
  // (the object is left valid, never half-built).
  if (!refusal_.empty()) throw InputError(refusal_);
  if (resolved_) return;
  const auto t0 = std::chrono::steady_clock::now();
  const Index n = model_.size();
  const bool try_modal =
      method_ == ReceptanceMethod::modal ||
      (method_ == ReceptanceMethod::automatic && n > kDenseLimit && n <= kModalAutoSize &&
       !structure_.speed_dependent());
  if (try_modal) {
    std::string why_not;
    modal_ = detail::ModalReceptance::build(structure_, nl_, load_rows_, &why_not);
    if (method_ == ReceptanceMethod::modal && !modal_) {
      refusal_ = "[harmonic] receptance = modal: " + why_not + "; use receptance = factorised";
      throw InputError(refusal_);
    }
    if (method_ == ReceptanceMethod::automatic && modal_ &&
        (!modal_->exact() || modal_->boundary_size() > kModalAutoBoundary))
      modal_.reset();
  }
  if (method_ == ReceptanceMethod::automatic)
    method_ = modal_ ? ReceptanceMethod::modal : ReceptanceMethod::factorised;
  resolved_ = true;
  setup_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string LinearPart::method_name() const {
  switch (method_) {
    case ReceptanceMethod::modal:
      return modal_ && !modal_->exact() ? "modal (modal-damping approximation)" : "modal";
    case ReceptanceMethod::factorised:
      return model_.size() <= kDenseLimit ? "factorised (dense LU)" : "factorised (KLU)";
    case ReceptanceMethod::sparse_lu: return "sparse_lu";
    case ReceptanceMethod::automatic: break;
  }
  return "automatic";
}

double LinearPart::damping_defect() const { return modal_ ? modal_->defect() : 0.0; }

bool LinearPart::update(double omega, bool derivatives) {
  if (valid_ && omega == omega_ && (!derivatives || derivatives_)) return true;
  resolve();
  valid_ = false;
  omega_ = -1.0;  // the blocks are rewritten below
  factorised_blocks_ = method_ != ReceptanceMethod::modal;
  bool ok = !factorised_blocks_ && update_modal(omega, derivatives);
  // A speed where a harmonic meets an undamped mode exactly (the modal sum is
  // singular although the locally damped structure is not) is factorised.
  if (!ok) {
    factorised_blocks_ = true;
    ok = update_factorised(omega, derivatives);
  }
  if (!ok) return false;
  omega_ = omega;
  derivatives_ = derivatives;
  valid_ = true;
  return true;
}

bool LinearPart::update_modal(double omega, bool derivatives) {
  if (!load_amplitudes(omega, &loads_k_)) return false;
  std::vector<Eigen::VectorXcd> dp;
  if (derivatives) {
    const double h = 1e-6 * std::max(std::abs(omega), 1.0);
    std::vector<Eigen::VectorXcd> pp, pm;
    if (!load_amplitudes(omega + h, &pp) || !load_amplitudes(omega - h, &pm)) return false;
    dp.resize(pp.size());
    for (size_t k = 0; k < pp.size(); ++k) dp[k] = (pp[k] - pm[k]) / (2.0 * h);
  }
  const double w = omega / nu_;
  for (int k = 0; k <= h_; ++k) {
    const size_t kk = static_cast<size_t>(k);
    if (!modal_->fill(k, w, nu_, loads_k_[kk], derivatives ? &dp[kk] : nullptr, &blocks_[kk])) {
      std::ostringstream where;
      where << "the modal receptance of harmonic " << k << " at omega = " << omega
            << " rad/s is singular";
      message_ = where.str();
      return false;
    }
  }
  return true;
}

void LinearPart::full_response(const Eigen::MatrixXcd& f, Eigen::MatrixXcd* q) const {
  if (!factorised_blocks_) {
    modal_->response(loads_k_, f, q);
    return;
  }
  const Index n = model_.size();
  q->resize(n, h_ + 1);
  for (int k = 0; k <= h_; ++k) {
    const HarmonicBlock& blk = blocks_[static_cast<size_t>(k)];
    q->col(k) = blk.z;
    if (f.rows() > 0) q->col(k) += blk.x * f.col(k);
  }
}

bool LinearPart::update_factorised(double omega, bool derivatives) {
  const Index n = model_.size();
  if (method_ != ReceptanceMethod::sparse_lu)
    return n > kDenseLimit ? update_klu(omega, derivatives) : update_dense(omega, derivatives);
  // sparse_lu, the reference: everything assembled and factorised afresh.
  const Index m = static_cast<Index>(nl_.size());
  const ComplexSparse kc = stiffness(omega).cast<Complex>();
  const ComplexSparse cc = damping(omega).cast<Complex>();
  const ComplexSparse mc = model_.mass().cast<Complex>();
  if (!load_amplitudes(omega, &loads_k_)) return false;

  // dK/dW and dC/dW by central differences (zero for a speed-independent
  // structure; sparse_lu takes them anyway, as before issue 13 item 4).
  ComplexSparse dk(n, n), dc(n, n);
  std::vector<Eigen::VectorXcd> dp;
  if (derivatives) {
    const double h = 1e-6 * std::max(std::abs(omega), 1.0);
    if (structure_.speed_dependent() || method_ == ReceptanceMethod::sparse_lu) {
      dk = ((stiffness(omega + h) - stiffness(omega - h)) / (2.0 * h)).cast<Complex>();
      dc = ((damping(omega + h) - damping(omega - h)) / (2.0 * h)).cast<Complex>();
    }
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
    const Eigen::MatrixXcd& pk = loads_k_[static_cast<size_t>(k)];
    bool ok;
    if (dense) {
      dlu.compute(kd + ikw * cd - (kw * kw) * md);
      if (!(dlu.rcond() > 1e-15)) {
        message_ = where.str();
        return false;
      }
      Eigen::MatrixXcd dd;
      if (derivatives) dd = dkd + ik * cd + ikw * dcd - dm * md;
      const auto solve = [&dlu](Eigen::MatrixXcd* x) { *x = dlu.solve(*x); };
      const auto tsolve = [&dlu](Eigen::MatrixXcd* x) { *x = dlu.transpose().solve(*x); };
      ok = fill_block(solve, &tsolve, b, nl_, pk, dpk, derivatives ? &dd : nullptr, &blk);
    } else {
      ComplexSparse d = kc + ikw * cc - (kw * kw) * mc;
      d.makeCompressed();
      ComplexSparse dd;
      if (derivatives) dd = dk + ik * cc + ikw * dc - dm * mc;
      slu.compute(d);
      if (slu.info() != Eigen::Success) {
        message_ = where.str() + " (" + slu.lastErrorMessage() + ")";
        return false;
      }
      const auto solve = [&slu](Eigen::MatrixXcd* x) { *x = slu.solve(*x); };
      const auto tsolve = [&slu](Eigen::MatrixXcd* x) { *x = slu.transpose().solve(*x); };
      ok = fill_block(solve, &tsolve, b, nl_, pk, dpk, derivatives ? &dd : nullptr, &blk);
    }
    if (!ok) {
      message_ = where.str();
      return false;
    }
  }
  return true;
}

// Dense LU on D_k = K + i k w C - (k w)^2 M (n <= kDenseLimit): K, C and M are
// kept dense while the structure is speed independent (assembled per update
// otherwise), as is the whole block of harmonic 0 (D_0 = K, D'_0 = 0) but for
// the load's response; a harmonic without load has z_k = 0 and no solve.
bool LinearPart::update_dense(double omega, bool derivatives) {
  const Index n = model_.size();
  const Index m = static_cast<Index>(nl_.size());
  const bool varying = structure_.speed_dependent();
  if (!dense_ready_ || varying) {
    kd_ = Eigen::MatrixXcd(stiffness(omega).cast<Complex>());
    cd_ = Eigen::MatrixXcd(damping(omega).cast<Complex>());
    md_ = Eigen::MatrixXcd(model_.mass().cast<Complex>());
    b_ = Eigen::MatrixXcd::Zero(n, m);
    for (Index j = 0; j < m; ++j) b_(nl_[static_cast<size_t>(j)], j) = 1.0;
    if (dlu_.size() != static_cast<size_t>(h_ + 1)) dlu_.resize(static_cast<size_t>(h_ + 1));
    dense_ready_ = true;
  }
  if (!load_amplitudes(omega, &loads_k_)) return false;
  Eigen::MatrixXcd dkd, dcd;
  if (derivatives) {
    const double h = 1e-6 * std::max(std::abs(omega), 1.0);
    if (varying) {
      dkd = Eigen::MatrixXcd(((stiffness(omega + h) - stiffness(omega - h)) / (2.0 * h)).cast<Complex>());
      dcd = Eigen::MatrixXcd(((damping(omega + h) - damping(omega - h)) / (2.0 * h)).cast<Complex>());
    }
    if (!load_amplitudes(omega + h, &pp_) || !load_amplitudes(omega - h, &pm_)) return false;
    dp_.resize(pp_.size());
    for (size_t k = 0; k < pp_.size(); ++k) dp_[k] = (pp_[k] - pm_[k]) / (2.0 * h);
  }
  const double w = omega / nu_;
  for (int k = 0; k <= h_; ++k) {
    const size_t kk = static_cast<size_t>(k);
    HarmonicBlock& blk = blocks_[kk];
    Eigen::PartialPivLU<Eigen::MatrixXcd>& lu = dlu_[kk];
    const double kw = k * w;
    const Complex ik(0.0, static_cast<double>(k) / nu_), ikw(0.0, kw);
    const double dm = 2.0 * k * k * w / nu_;
    const bool fixed = k == 0 && !varying;  // D_0 = K, D'_0 = 0
    auto singular = [&] {
      message_ = "the dynamic stiffness of harmonic " + std::to_string(k) + " at omega = " +
                 number(omega) + " rad/s is singular";
      return false;
    };
    if (!(fixed && static_block_ready_)) {
      lu.compute(kd_ + ikw * cd_ - (kw * kw) * md_);
      if (!(lu.rcond() > 1e-15)) return singular();
      if (m > 0) {
        blk.x = lu.solve(b_);
        if (derivatives || fixed) y0_ = lu.transpose().solve(b_);
      } else {
        blk.x.resize(n, 0);
      }
      blk.r.resize(m, m);
      for (Index i = 0; i < m; ++i) blk.r.row(i) = blk.x.row(nl_[static_cast<size_t>(i)]);
      if (m > 0)
        blk.s = Eigen::PartialPivLU<Eigen::MatrixXcd>(blk.r).inverse();
      else
        blk.s.resize(0, 0);
      if (fixed) y_fixed_ = m > 0 ? y0_ : Eigen::MatrixXcd(n, 0);  // Y_0 kept with the block
    }
    const Eigen::MatrixXcd& y = fixed ? y_fixed_ : y0_;
    const Eigen::VectorXcd& pk = loads_k_[kk];
    const bool loaded = any_nonzero(pk, load_rows_);
    if (loaded)
      blk.z = lu.solve(pk);
    else
      blk.z.setZero(n);
    blk.qlin.resize(m);
    for (Index i = 0; i < m; ++i) blk.qlin[i] = blk.z[nl_[static_cast<size_t>(i)]];
    if (!blk.x.allFinite() || !blk.z.allFinite() || !blk.s.allFinite()) return singular();
    if (fixed) static_block_ready_ = true;
    if (!derivatives) continue;
    if (m == 0) {
      blk.ds.resize(0, 0);
      blk.dqlin.resize(0);
      continue;
    }
    if (fixed) {
      blk.ds.setZero(m, m);
      blk.dqlin = y.transpose() * dp_[kk];
      continue;
    }
    Eigen::MatrixXcd dd = ik * cd_ - dm * md_;
    if (varying) dd += dkd + ikw * dcd;
    const Eigen::MatrixXcd dr = -(y.transpose() * (dd * blk.x));
    blk.ds = -(blk.s * dr * blk.s);
    blk.dqlin = loaded ? Eigen::VectorXcd(y.transpose() * (dp_[kk] - dd * blk.z))
                       : Eigen::VectorXcd(y.transpose() * dp_[kk]);
  }
  return true;
}

// KLU on D_k = K + i k w C - (k w)^2 M held on the union pattern of K, C and M:
// the pattern is assembled once for a speed-independent structure (per update
// otherwise) and each harmonic only recomputes the values.
bool LinearPart::update_klu(double omega, bool derivatives) {
  const Index n = model_.size();
  const Index m = static_cast<Index>(nl_.size());
  const bool varying = structure_.speed_dependent();
  if (!klu_ready_ || varying) {
    const ComplexSparse kc = stiffness(omega).cast<Complex>();
    const ComplexSparse cc = damping(omega).cast<Complex>();
    const ComplexSparse mc = model_.mass().cast<Complex>();
    // Sums keep every entry of the union (none is pruned), so the three share it.
    ku_ = kc + Complex(0.0) * cc + Complex(0.0) * mc;
    cu_ = Complex(0.0) * kc + cc + Complex(0.0) * mc;
    mu_ = Complex(0.0) * kc + Complex(0.0) * cc + mc;
    ku_.makeCompressed(), cu_.makeCompressed(), mu_.makeCompressed();
    RUB_DEMAND(ku_.nonZeros() == cu_.nonZeros() && ku_.nonZeros() == mu_.nonZeros(),
               "the union pattern of K, C and M");
    symmetric_ = is_symmetric(kc) && is_symmetric(cc) && is_symmetric(mc);
    d_ = ku_;
    dd_ = ku_;
    b_ = Eigen::MatrixXcd::Zero(n, m);
    for (Index j = 0; j < m; ++j) b_(nl_[static_cast<size_t>(j)], j) = 1.0;
    if (klu_.empty())
      for (int k = 0; k <= h_; ++k) klu_.push_back(std::make_unique<detail::KluLu>());
    klu_ready_ = true;
  }
  if (!load_amplitudes(omega, &loads_k_)) return false;
  // Workspace kept from update to update: fresh allocations of this size at every
  // corrector iteration cost more than the factorisations (page faults).
  ComplexSparse dk, dc;
  if (derivatives) {
    const double h = 1e-6 * std::max(std::abs(omega), 1.0);
    if (varying) {
      dk = ((stiffness(omega + h) - stiffness(omega - h)) / (2.0 * h)).cast<Complex>();
      dc = ((damping(omega + h) - damping(omega - h)) / (2.0 * h)).cast<Complex>();
    }
    if (!load_amplitudes(omega + h, &pp_) || !load_amplitudes(omega - h, &pm_)) return false;
    dp_.resize(pp_.size());
    for (size_t k = 0; k < pp_.size(); ++k) {
      dp_[k] = pp_[k] - pm_[k];
      dp_[k] /= 2.0 * h;
    }
  }
  const double w = omega / nu_;
  const Index nnz = ku_.nonZeros();
  if (!varying || kr_.size() != static_cast<size_t>(nnz)) {
    // The real parts (K, C, M are real), for the value loops below.
    kr_.resize(static_cast<size_t>(nnz)), cr_.resize(kr_.size()), mr_.resize(kr_.size());
    for (Index i = 0; i < nnz; ++i) {
      kr_[static_cast<size_t>(i)] = ku_.valuePtr()[i].real();
      cr_[static_cast<size_t>(i)] = cu_.valuePtr()[i].real();
      mr_[static_cast<size_t>(i)] = mu_.valuePtr()[i].real();
    }
  }
  const double* kv = kr_.data();
  const double* cv = cr_.data();
  const double* mv = mr_.data();
  for (int k = 0; k <= h_; ++k) {
    HarmonicBlock& blk = blocks_[static_cast<size_t>(k)];
    const double kw = k * w;
    const Complex ik(0.0, static_cast<double>(k) / nu_), ikw(0.0, kw);
    const double dm = 2.0 * k * k * w / nu_;
    detail::KluLu& lu = *klu_[static_cast<size_t>(k)];
    // D_0 = K does not depend on the speed of a speed-independent structure: its
    // factorisation, X_0, R_0 and S_0 are kept from the first update (D'_0 = 0).
    const bool keep = k == 0 && !varying && static_block_ready_;
    if (!keep) {
      Complex* dv = d_.valuePtr();
      for (Index i = 0; i < nnz; ++i) dv[i] = Complex(kv[i] - (kw * kw) * mv[i], kw * cv[i]);
      if (!lu.factorize(d_)) {
        message_ = "the dynamic stiffness of harmonic " + std::to_string(k) + " at omega = " +
                   number(omega) + " rad/s is singular (" + lu.message() + ")";
        return false;
      }
      blk.x = b_;
      lu.solve(&blk.x);
      blk.r.resize(m, m);
      for (Index i = 0; i < m; ++i) blk.r.row(i) = blk.x.row(nl_[static_cast<size_t>(i)]);
      if (m > 0) {
        blk.s = Eigen::PartialPivLU<Eigen::MatrixXcd>(blk.r).inverse();
      } else {
        blk.s.resize(0, 0);
      }
    }
    // z_k = D_k^{-1} P_k, zero without a load at this harmonic (most harmonics of a
    // harmonic force): no solve then.
    const Eigen::VectorXcd& pk = loads_k_[static_cast<size_t>(k)];
    const bool loaded = any_nonzero(pk, load_rows_);
    if (loaded) {
      blk.z = pk;
      lu.solve(&blk.z);
    } else {
      blk.z.setZero(n);
    }
    blk.qlin.resize(m);
    for (Index i = 0; i < m; ++i) blk.qlin[i] = blk.z[nl_[static_cast<size_t>(i)]];
    if (!blk.x.allFinite() || !blk.z.allFinite() || !blk.s.allFinite()) {
      message_ = "the dynamic stiffness of harmonic " + std::to_string(k) + " at omega = " +
                 number(omega) + " rad/s is singular";
      return false;
    }
    if (k == 0 && !varying) static_block_ready_ = true;
    if (derivatives) {
      const bool zero_dd = k == 0 && !varying;  // D'_0 = 0
      if (varying) {
        dd_ = dk + ik * cu_ + ikw * dc - dm * mu_;
      } else if (!zero_dd) {
        Complex* ddv = dd_.valuePtr();
        for (Index i = 0; i < nnz; ++i) ddv[i] = Complex(-dm * mv[i], ik.imag() * cv[i]);
      }
      // Y_k = D_k^{-T} B, which is X_k when D_k is symmetric.
      if (!symmetric_) {
        y_ = b_;
        lu.solve(&y_, true);
      }
      const Eigen::MatrixXcd& y = symmetric_ ? blk.x : y_;
      if (zero_dd) {
        blk.ds.setZero(m, m);
        blk.dqlin.noalias() = y.transpose() * dp_[static_cast<size_t>(k)];
        continue;
      }
      ddx_.noalias() = dd_ * blk.x;
      blk.ds.noalias() = blk.s * (y.transpose() * ddx_) * blk.s;  // -S dR S, dR = -Y^T D' X
      if (loaded) {
        ddz_.noalias() = dd_ * blk.z;
        ddz_ = dp_[static_cast<size_t>(k)] - ddz_;
        blk.dqlin.noalias() = y.transpose() * ddz_;
      } else {
        blk.dqlin.noalias() = y.transpose() * dp_[static_cast<size_t>(k)];
      }
    }
  }
  return true;
}

}  // namespace rub
