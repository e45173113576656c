// SparseCholesky on CHOLMOD directly: supernodal L L^T with CHOLMOD's choice of
// fill-reducing ordering (AMD or METIS), solves through cholmod_solve2 with the
// workspace kept between calls, so the Lanczos loop does not allocate.
#include "rub/model/sparse_cholesky.hpp"

#include <cholmod.h>

#include <cmath>
#include <cstring>

#include "rub/model/error.hpp"

namespace rub {

struct SparseCholesky::Impl {
  cholmod_common common;
  cholmod_factor* factor = nullptr;
  // Workspace of cholmod_solve2, kept between solves of the same width.
  cholmod_dense* x = nullptr;
  cholmod_dense* y = nullptr;
  cholmod_dense* e = nullptr;
  Index n = 0;
  bool ok = false;

  Impl() {
    cholmod_start(&common);
    common.print = 0;            // no messages on stderr: ok() reports failure
    common.supernodal = CHOLMOD_SUPERNODAL;
    common.final_ll = 1;
  }
  ~Impl() {
    if (x) cholmod_free_dense(&x, &common);
    if (y) cholmod_free_dense(&y, &common);
    if (e) cholmod_free_dense(&e, &common);
    if (factor) cholmod_free_factor(&factor, &common);
    cholmod_finish(&common);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  // b (n x k, column-major, contiguous) -> out (n x k).
  void solve(const double* b, double* out, Index k) {
    cholmod_dense rhs;
    std::memset(&rhs, 0, sizeof rhs);
    rhs.nrow = static_cast<size_t>(n);
    rhs.ncol = static_cast<size_t>(k);
    rhs.nzmax = rhs.nrow * rhs.ncol;
    rhs.d = rhs.nrow;
    rhs.x = const_cast<double*>(b);
    rhs.xtype = CHOLMOD_REAL;
    rhs.dtype = CHOLMOD_DOUBLE;
    const int status = cholmod_solve2(CHOLMOD_A, factor, &rhs, nullptr, &x, nullptr, &y, &e, &common);
    RUB_DEMAND(status != 0 && x != nullptr, "CHOLMOD solve failed");
    std::memcpy(out, x->x, sizeof(double) * rhs.nzmax);
  }
};

SparseCholesky::SparseCholesky(const SparseMatrix& a) : impl_(std::make_unique<Impl>()) {
  RUB_DEMAND(a.rows() == a.cols(), "SparseCholesky: the matrix must be square");
  RUB_DEMAND(a.isCompressed(), "SparseCholesky: the matrix must be compressed");
  impl_->n = a.rows();
  // A view of `a` as CHOLMOD's symmetric matrix: stype -1 reads the lower triangle only.
  cholmod_sparse view;
  std::memset(&view, 0, sizeof view);
  view.nrow = static_cast<size_t>(a.rows());
  view.ncol = static_cast<size_t>(a.cols());
  view.nzmax = static_cast<size_t>(a.nonZeros());
  view.p = const_cast<int*>(a.outerIndexPtr());
  view.i = const_cast<int*>(a.innerIndexPtr());
  view.x = const_cast<double*>(a.valuePtr());
  view.stype = -1;
  view.itype = CHOLMOD_INT;
  view.xtype = CHOLMOD_REAL;
  view.dtype = CHOLMOD_DOUBLE;
  view.sorted = 1;
  view.packed = 1;
  cholmod_common& c = impl_->common;
  impl_->factor = cholmod_analyze(&view, &c);
  if (!impl_->factor) return;
  cholmod_factorize(&view, impl_->factor, &c);
  // CHOLMOD_NOT_POSDEF: a pivot <= 0 (the factor stops at column `minor`).
  if (c.status != CHOLMOD_OK || impl_->factor->minor != impl_->factor->n) return;
  // A positive pivot at rounding level (a singular matrix that rounding made
  // barely positive) is as useless as a failed factorisation: CHOLMOD's cheap
  // reciprocal condition estimate (min/max diagonal of L, squared) catches it.
  const double rcond = cholmod_rcond(impl_->factor, &c);
  impl_->ok = std::isfinite(rcond) && rcond > 1e-15;
}

SparseCholesky::~SparseCholesky() = default;
SparseCholesky::SparseCholesky(SparseCholesky&&) noexcept = default;
SparseCholesky& SparseCholesky::operator=(SparseCholesky&&) noexcept = default;

bool SparseCholesky::ok() const { return impl_->ok; }
Index SparseCholesky::rows() const { return impl_->n; }

double SparseCholesky::factor_nonzeros() const {
  return impl_->common.lnz;
}

Eigen::MatrixXd SparseCholesky::solve(const Eigen::Ref<const Eigen::MatrixXd>& b) const {
  RUB_DEMAND(impl_->ok, "SparseCholesky::solve on a failed factorisation");
  RUB_DEMAND(b.rows() == impl_->n, "SparseCholesky::solve: wrong number of rows");
  const Eigen::MatrixXd rhs = b;  // contiguous column-major
  Eigen::MatrixXd out(b.rows(), b.cols());
  if (b.cols() > 0) impl_->solve(rhs.data(), out.data(), b.cols());
  return out;
}

void SparseCholesky::solve(const double* x, double* y) const {
  RUB_DEMAND(impl_->ok, "SparseCholesky::solve on a failed factorisation");
  impl_->solve(x, y, 1);
}

}  // namespace rub
