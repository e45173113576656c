// The structured HB Jacobian and its Woodbury solves (see jacobian.hpp).

#include "rub/harmonic/jacobian.hpp"

#include <cmath>

#include "rub/harmonic/solution.hpp"
#include "rub/model/error.hpp"

namespace rub {
namespace {

using Complex = std::complex<double>;

// Applies the complex m x m matrix `a` (or its adjoint) to harmonic k of x in the
// real layout (Q = a_k - i b_k) and writes harmonic k of y.
void apply_block(const Eigen::MatrixXcd& a, int k, Index m,
                 const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> y,
                 bool adjoint) {
  if (k == 0) {
    y.head(m).noalias() = adjoint ? Eigen::MatrixXd(a.real().transpose()) * x.head(m)
                                  : Eigen::MatrixXd(a.real()) * x.head(m);
    return;
  }
  const Index ca = cosine_column(k) * m, cb = sine_column(k) * m;
  Eigen::VectorXcd q(m);
  q.real() = x.segment(ca, m);
  q.imag() = -x.segment(cb, m);
  const Eigen::VectorXcd w = adjoint ? Eigen::VectorXcd(a.adjoint() * q) : Eigen::VectorXcd(a * q);
  y.segment(ca, m) = w.real();
  y.segment(cb, m) = -w.imag();
}

}  // namespace

Eigen::Map<const Eigen::MatrixXd> HbJacobian::jn() const {
  const Index na = active_unknowns();
  return Eigen::Map<const Eigen::MatrixXd>(jn_storage_.data(), na, na);
}

void HbJacobian::reserve(Index a, Index m, int harmonics) {
  active_.reserve(static_cast<size_t>(m));
  const Index na = a * (2 * harmonics + 1);
  if (jn_storage_.size() < static_cast<size_t>(na * na))
    jn_storage_.resize(static_cast<size_t>(na * na));
}

Eigen::Map<Eigen::MatrixXd> HbJacobian::reset(const LinearPart& linear, int harmonics,
                                              const std::vector<Index>& active) {
  linear_ = &linear;
  m_ = static_cast<Index>(linear.nonlinear_dofs().size());
  c_ = 2 * harmonics + 1;
  active_ = active;
  const Index na = active_unknowns();
  if (jn_storage_.size() < static_cast<size_t>(na * na))
    jn_storage_.resize(static_cast<size_t>(na * na));
  Eigen::Map<Eigen::MatrixXd> j(jn_storage_.data(), na, na);
  j.setZero();
  return j;
}

void HbJacobian::gather(const Eigen::Ref<const Eigen::VectorXd>& full,
                        Eigen::Ref<Eigen::VectorXd> a) const {
  const Index na = static_cast<Index>(active_.size());
  for (Index c = 0; c < c_; ++c)
    for (Index p = 0; p < na; ++p) a[c * na + p] = full[c * m_ + active_[static_cast<size_t>(p)]];
}

void HbJacobian::apply_receptance(const Eigen::Ref<const Eigen::VectorXd>& x,
                                  Eigen::Ref<Eigen::VectorXd> y, bool transpose) const {
  const int h = harmonics();
  for (int k = 0; k <= h; ++k) apply_block(linear_->block(k).r, k, m_, x, y, transpose);
}

void HbJacobian::apply(const Eigen::Ref<const Eigen::VectorXd>& x,
                       Eigen::Ref<Eigen::VectorXd> y) const {
  apply_product(x, y, false);
}

void HbJacobian::apply_transpose(const Eigen::Ref<const Eigen::VectorXd>& x,
                                 Eigen::Ref<Eigen::VectorXd> y) const {
  apply_product(x, y, true);
}

void HbJacobian::apply_product(const Eigen::Ref<const Eigen::VectorXd>& x,
                               Eigen::Ref<Eigen::VectorXd> y, bool transpose) const {
  const int h = harmonics();
  for (int k = 0; k <= h; ++k) apply_block(linear_->block(k).s, k, m_, x, y, transpose);
  const Index na = static_cast<Index>(active_.size());
  if (na == 0) return;
  Eigen::VectorXd xa(active_unknowns());
  gather(x, xa);
  const Eigen::VectorXd t =
      transpose ? Eigen::VectorXd(jn().transpose() * xa) : Eigen::VectorXd(jn() * xa);
  for (Index c = 0; c < c_; ++c)
    for (Index p = 0; p < na; ++p) y[c * m_ + active_[static_cast<size_t>(p)]] -= t[c * na + p];
}

void HbJacobian::to_dense(Eigen::Ref<Eigen::MatrixXd> j) const {
  RUB_ASSERT(j.rows() == unknowns() && j.cols() == unknowns());
  j.setZero();
  const int h = harmonics();
  const Index m = m_;
  for (int k = 0; k <= h; ++k) {
    const Eigen::MatrixXcd& s = linear_->block(k).s;
    const Index ca = cosine_column(k), cb = sine_column(k);
    if (k == 0) {
      j.block(0, 0, m, m) = s.real();
    } else {
      j.block(ca * m, ca * m, m, m) = s.real();
      j.block(ca * m, cb * m, m, m) = s.imag();
      j.block(cb * m, ca * m, m, m) = -s.imag();
      j.block(cb * m, cb * m, m, m) = s.real();
    }
  }
  const Index na = static_cast<Index>(active_.size());
  const auto jn_ = jn();
  for (Index ci = 0; ci < c_; ++ci)
    for (Index p = 0; p < na; ++p)
      for (Index cj = 0; cj < c_; ++cj)
        for (Index q = 0; q < na; ++q)
          j(ci * m + active_[static_cast<size_t>(p)], cj * m + active_[static_cast<size_t>(q)]) -=
              jn_(ci * na + p, cj * na + q);
}

bool HbJacobian::factorize(const Eigen::VectorXd* d, const Eigen::VectorXd* c, double e) {
  RUB_DEMAND(linear_ != nullptr, "HbJacobian::factorize before reset()");
  RUB_DEMAND((d == nullptr) == (c == nullptr), "a border needs both d and c");
  bordered_ = d != nullptr;
  const Index a = static_cast<Index>(active_.size()), na = active_unknowns();
  const Index size = na + (bordered_ ? 1 : 0);
  if (size == 0) return true;
  g_.setZero(size, size);
  const auto j = jn();
  const int h = harmonics();
  // G11 = I - Jn R_AA, R_AA block diagonal per harmonic in the real layout.
  if (a > 0) {
    Eigen::MatrixXd rr(a, a), ri(a, a);
    for (int k = 0; k <= h; ++k) {
      const Eigen::MatrixXcd& r = linear_->block(k).r;
      for (Index p = 0; p < a; ++p)
        for (Index q = 0; q < a; ++q) {
          const Complex z = r(active_[static_cast<size_t>(p)], active_[static_cast<size_t>(q)]);
          rr(p, q) = z.real();
          ri(p, q) = z.imag();
        }
      const Index ca = cosine_column(k) * a, cb = sine_column(k) * a;
      if (k == 0) {
        g_.block(0, 0, na, a).noalias() = -j.middleCols(0, a) * rr;
        continue;
      }
      g_.block(0, ca, na, a).noalias() = -j.middleCols(ca, a) * rr;
      g_.block(0, ca, na, a).noalias() += j.middleCols(cb, a) * ri;
      g_.block(0, cb, na, a).noalias() = -j.middleCols(ca, a) * ri;
      g_.block(0, cb, na, a).noalias() -= j.middleCols(cb, a) * rr;
    }
    g_.topLeftCorner(na, na).diagonal().array() += 1.0;
  }
  if (bordered_) {
    rd_.resize(unknowns());
    apply_receptance(*d, rd_, false);
    Eigen::VectorXd rtc(unknowns()), ya(na), ca(na);
    apply_receptance(*c, rtc, true);
    gather(rd_, ya);
    gather(rtc, ca);
    g_.col(na).head(na).noalias() = j * ya;
    g_.row(na).head(na) = ca.transpose();
    g_(na, na) = e - c->dot(rd_);
    c_vec_ = *c;
  }
  lu_.compute(g_);
  const double rc = lu_.rcond();
  return std::isfinite(rc) && rc > 0.0 && lu_.matrixLU().allFinite();
}

void HbJacobian::solve(const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Ref<Eigen::VectorXd> x,
                       double beta, double* w) const {
  RUB_ASSERT(b.size() == unknowns() && x.size() == unknowns());
  RUB_DEMAND(!bordered_ || w != nullptr, "a bordered solve needs w");
  const Index a = static_cast<Index>(active_.size()), na = active_unknowns();
  const Index size = na + (bordered_ ? 1 : 0);
  Eigen::VectorXd y(unknowns());
  apply_receptance(b, y, false);
  if (size == 0) {
    x = y;
    return;
  }
  Eigen::VectorXd rhs(size), ya(na);
  gather(y, ya);
  rhs.head(na).noalias() = jn() * ya;
  if (bordered_) rhs[na] = beta - c_vec_.dot(y);
  const Eigen::VectorXd uw = lu_.solve(rhs);
  x = y;
  if (bordered_) {
    *w = uw[na];
    x.noalias() -= uw[na] * rd_;
  }
  if (a == 0) return;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(unknowns()), ru(unknowns());
  for (Index c = 0; c < c_; ++c)
    for (Index p = 0; p < a; ++p) u[c * m_ + active_[static_cast<size_t>(p)]] = uw[c * a + p];
  apply_receptance(u, ru, false);
  x += ru;
}

}  // namespace rub
