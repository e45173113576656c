// Hill's sparse matrices and the shift-invert Arnoldi on their companion form (hill.hpp).

#include "hill.hpp"

// GCC 12's -Wuse-after-free reports a false positive inside Eigen's SparseLU
// (Memory.h aligned_free) when it is inlined here.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12
#pragma GCC diagnostic ignored "-Wuse-after-free"
#endif

#include <Spectra/GenEigsRealShiftSolver.h>

#include <Eigen/SparseLU>
#include <algorithm>
#include <stdexcept>
#include <vector>

#include "rub/harmonic/solution.hpp"

namespace rub::detail {
namespace {

using Sparse = Eigen::SparseMatrix<double>;
using T = Eigen::Triplet<double>;

// Adds s * A into block (r, c) (blocks of order n) of a triplet list.
void add_block(std::vector<T>* out, const Sparse& a, double s, Index n, Index r, Index c) {
  if (s == 0.0) return;
  for (Index j = 0; j < a.outerSize(); ++j)
    for (Sparse::InnerIterator it(a, j); it; ++it)
      out->emplace_back(r * n + it.row(), c * n + it.col(), s * it.value());
}

// (A - sigma I)^-1 for the companion matrix A = [0 I; -D2^-1 D0, -D2^-1 D1]:
// (A - sigma I) [u; w] = [x; y] gives Q(sigma) u = -(D2 (y + sigma x) + D1 x),
// Q = D0 + sigma D1 + sigma^2 D2, and w = x + sigma u.
class CompanionShiftInvert {
 public:
  using Scalar = double;
  explicit CompanionShiftInvert(const HillMatrices& h) : h_(h), dim_(h.d0.rows()), rhs_(dim_) {}
  Index rows() const { return 2 * dim_; }
  Index cols() const { return 2 * dim_; }
  void set_shift(double sigma) {
    sigma_ = sigma;
    Sparse q = h_.d0 + sigma * h_.d1 + (sigma * sigma) * h_.d2;
    q.makeCompressed();
    lu_.analyzePattern(q);
    lu_.factorize(q);
    if (lu_.info() != Eigen::Success) throw std::runtime_error("singular at the shift");
  }
  void perform_op(const double* in, double* out) const {
    const Eigen::Map<const Eigen::VectorXd> x(in, dim_), y(in + dim_, dim_);
    Eigen::Map<Eigen::VectorXd> u(out, dim_), w(out + dim_, dim_);
    rhs_.noalias() = h_.d2 * (y + sigma_ * x);
    rhs_.noalias() += h_.d1 * x;
    rhs_ = -rhs_;
    u = lu_.solve(rhs_);
    w = x + sigma_ * u;
  }

 private:
  const HillMatrices& h_;
  Index dim_;
  double sigma_ = 0.0;
  mutable Eigen::VectorXd rhs_;
  mutable Eigen::SparseLU<Sparse> lu_;
};

}  // namespace

bool hill_matrices(HarmonicSystem& system, const Eigen::VectorXd& x, double omega,
                   HillMatrices* out, std::string* message) {
  const Index n = system.model().size(), m = system.nonlinear_size();
  const int h = system.harmonics();
  const Index c = 2 * h + 1, dim = n * c;
  Eigen::MatrixXd jq, jv;
  if (m > 0 && !system.nonlinear_jacobians(x, omega, &jq, &jv)) {
    *message = system.message();
    return false;
  }
  const double w = omega / system.nu();
  out->w = w;
  const Sparse& mm = system.model().mass();
  const Sparse kk = system.linear_part().stiffness(omega);
  const Sparse cc = system.linear_part().damping(omega);
  std::vector<T> t0, t1, t2;
  const size_t nnz = static_cast<size_t>(kk.nonZeros() + cc.nonZeros() + mm.nonZeros());
  t0.reserve(2 * c * nnz + static_cast<size_t>(c * c * m * m));
  t1.reserve(2 * c * nnz + static_cast<size_t>(c * c * m * m));
  t2.reserve(static_cast<size_t>(c * mm.nonZeros()));
  add_block(&t0, kk, 1.0, n, 0, 0);
  add_block(&t1, cc, 1.0, n, 0, 0);
  add_block(&t2, mm, 1.0, n, 0, 0);
  for (int k = 1; k <= h; ++k) {
    const Index a = cosine_column(k), b = sine_column(k);
    const double kw = k * w;
    for (Index p : {a, b}) {
      add_block(&t0, kk, 1.0, n, p, p);
      add_block(&t0, mm, -kw * kw, n, p, p);
      add_block(&t1, cc, 1.0, n, p, p);
      add_block(&t2, mm, 1.0, n, p, p);
    }
    add_block(&t0, cc, kw, n, a, b);
    add_block(&t0, cc, -kw, n, b, a);
    add_block(&t1, mm, 2.0 * kw, n, a, b);
    add_block(&t1, mm, -2.0 * kw, n, b, a);
  }
  if (m > 0) {
    // J_nl = Jq + Jv Nabla (Nabla a_l = -l w b_l, Nabla b_l = l w a_l), scattered to the full
    // layout.
    Eigen::MatrixXd jn = jq;
    for (int l = 1; l <= h; ++l) {
      jn.middleCols(cosine_column(l) * m, m) -= (l * w) * jv.middleCols(sine_column(l) * m, m);
      jn.middleCols(sine_column(l) * m, m) += (l * w) * jv.middleCols(cosine_column(l) * m, m);
    }
    const auto& nl = system.nonlinear_dofs();
    for (Index ci = 0; ci < c; ++ci)
      for (Index i = 0; i < m; ++i)
        for (Index cj = 0; cj < c; ++cj)
          for (Index j = 0; j < m; ++j) {
            const Index row = ci * n + nl[static_cast<size_t>(i)];
            const Index col = cj * n + nl[static_cast<size_t>(j)];
            const double a = jn(ci * m + i, cj * m + j), b = jv(ci * m + i, cj * m + j);
            if (a != 0.0) t0.emplace_back(row, col, -a);
            if (b != 0.0) t1.emplace_back(row, col, -b);
          }
  }
  for (auto [mat, trip] : {std::pair{&out->d0, &t0}, {&out->d1, &t1}, {&out->d2, &t2}}) {
    mat->resize(dim, dim);
    mat->setFromTriplets(trip->begin(), trip->end());
    mat->makeCompressed();
  }
  return true;
}

ArnoldiResult hill_arnoldi(const HillMatrices& h, int nev, double sigma) {
  ArnoldiResult out;
  out.shift = sigma;
  const Index size = 2 * h.d0.rows();
  const Index k = std::clamp<Index>(nev, 1, size - 2);
  const Index ncv = std::min<Index>(size, std::max<Index>(2 * k + 1, 20));
  try {
    CompanionShiftInvert op(h);
    Spectra::GenEigsRealShiftSolver<CompanionShiftInvert> eigs(op, k, ncv, sigma);
    eigs.init();
    eigs.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10);
    out.operations = static_cast<int>(eigs.num_operations());
    if (eigs.info() != Spectra::CompInfo::Successful) {
      out.message = "the Arnoldi iteration did not converge (" +
                    std::to_string(eigs.eigenvalues().size()) + " of " + std::to_string(k) +
                    " eigenvalues)";
      return out;
    }
    out.eigenvalues = eigs.eigenvalues();
  } catch (const std::exception& e) {
    out.message =
        std::string("shift-invert Arnoldi at sigma = ") + std::to_string(sigma) + ": " + e.what();
    return out;
  }
  for (Index i = 0; i < out.eigenvalues.size(); ++i)
    out.radius = std::max(out.radius, std::abs(out.eigenvalues[i] - sigma));
  out.ok = true;
  return out;
}

}  // namespace rub::detail
