// KluLu: KLU's complex LU with its analysis and pivot order kept (klu_lu.hpp).

#include "klu_lu.hpp"

#include <klu.h>

#include <algorithm>

namespace rub::detail {

struct KluLu::Impl {
  klu_common common;
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;
  int n = 0;
  void free_numeric() {
    if (numeric) klu_z_free_numeric(&numeric, &common);
  }
  void free_symbolic() {
    free_numeric();
    if (symbolic) klu_free_symbolic(&symbolic, &common);
  }
};

KluLu::KluLu() : impl_(new Impl) { klu_defaults(&impl_->common); }

KluLu::~KluLu() {
  impl_->free_symbolic();
  delete impl_;
}

bool KluLu::factorize(const Matrix& a) {
  Impl& k = *impl_;
  const int n = static_cast<int>(a.rows());
  int* ap = const_cast<int*>(a.outerIndexPtr());
  int* ai = const_cast<int*>(a.innerIndexPtr());
  double* ax = reinterpret_cast<double*>(const_cast<std::complex<double>*>(a.valuePtr()));
  const int nnz = ap[n];
  const bool same = k.symbolic && n == k.n &&
                    std::equal(ap, ap + n + 1, outer_.begin(), outer_.end()) &&
                    std::equal(ai, ai + nnz, inner_.begin(), inner_.end());
  if (!same) {
    k.free_symbolic();
    k.n = n;
    outer_.assign(ap, ap + n + 1);
    inner_.assign(ai, ai + nnz);
    k.symbolic = klu_analyze(n, ap, ai, &k.common);
    ++analyses_;
    if (!k.symbolic) {
      message_ = "KLU analysis failed (status " + std::to_string(k.common.status) + ")";
      return false;
    }
  }
  if (k.numeric) {
    if (klu_z_refactor(ap, ai, ax, k.symbolic, k.numeric, &k.common) &&
        klu_z_rcond(k.symbolic, k.numeric, &k.common) &&
        k.common.rcond >= 1e-3 * rcond_factor_) {
      ++refactorisations_;
      return true;
    }
    k.free_numeric();
  }
  k.numeric = klu_z_factor(ap, ai, ax, k.symbolic, &k.common);
  ++factorisations_;
  if (!k.numeric || !klu_z_rcond(k.symbolic, k.numeric, &k.common) || !(k.common.rcond > 1e-15)) {
    message_ = k.common.status == KLU_SINGULAR ? "singular (KLU)"
                                               : "near singular (KLU rcond " +
                                                     std::to_string(k.common.rcond) + ")";
    k.free_numeric();
    return false;
  }
  rcond_factor_ = k.common.rcond;
  return true;
}

void KluLu::solve(std::complex<double>* b, Eigen::Index rows, Eigen::Index cols, bool transpose) {
  Impl& k = *impl_;
  if (cols == 0) return;
  double* data = reinterpret_cast<double*>(b);
  const int ld = static_cast<int>(rows), nrhs = static_cast<int>(cols);
  if (transpose)
    klu_z_tsolve(k.symbolic, k.numeric, ld, nrhs, data, 0, &k.common);
  else
    klu_z_solve(k.symbolic, k.numeric, ld, nrhs, data, &k.common);
}

}  // namespace rub::detail
