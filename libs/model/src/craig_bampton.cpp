// Craig-Bampton reduction (craig_bampton.hpp): blocks of the partitioned
// matrices, constraint modes by one sparse Cholesky of K_ii, interface modes by
// shift-invert Lanczos on the same factor, and T^T A T by sparse-dense products.
#include "rub/model/craig_bampton.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "rub/model/error.hpp"
#include "rub/model/sparse_cholesky.hpp"
#include "rub/model/sparse_eigen.hpp"
#include "rub/model/stopwatch.hpp"

namespace rub {

void CraigBamptonOptions::validate() const {
  if (modes < 0)
    throw InputError("Craig-Bampton: modes = " + std::to_string(modes) + ": must be >= 0");
  if (!std::isfinite(shift)) throw InputError("Craig-Bampton: the shift must be finite");
  if (!(degenerate_gap >= 0.0) || degenerate_gap >= 1.0)
    throw InputError("Craig-Bampton: degenerate_gap must be in [0, 1)");
  if (lookahead < 1) throw InputError("Craig-Bampton: lookahead must be >= 1");
}

namespace {



// The blocks of a symmetric full matrix in the (boundary, interior) split.
struct Blocks {
  SparseMatrix ii;          // n_i x n_i, both triangles
  SparseMatrix ib;          // n_i x n_b
  Eigen::MatrixXd bb;       // n_b x n_b
};

// where[k] >= 0: interior position; where[k] < 0: boundary position -1 - where[k].
std::vector<Index> positions(Index n, const std::vector<Index>& boundary) {
  std::vector<Index> where(static_cast<size_t>(n), 0);
  for (size_t k = 0; k < boundary.size(); ++k) where[static_cast<size_t>(boundary[k])] = -1 - static_cast<Index>(k);
  Index next = 0;
  for (Index k = 0; k < n; ++k)
    if (where[static_cast<size_t>(k)] >= 0) where[static_cast<size_t>(k)] = next++;
  return where;
}

Blocks split(const SparseMatrix& a, const std::vector<Index>& where, Index nb) {
  const Index n = a.rows();
  const Index ni = n - nb;
  std::vector<Eigen::Triplet<double>> ii, ib;
  ii.reserve(static_cast<size_t>(a.nonZeros()));
  Blocks out;
  out.bb = Eigen::MatrixXd::Zero(nb, nb);
  for (Index col = 0; col < a.outerSize(); ++col) {
    const Index wc = where[static_cast<size_t>(col)];
    for (SparseMatrix::InnerIterator it(a, col); it; ++it) {
      const Index wr = where[static_cast<size_t>(it.row())];
      if (wr >= 0 && wc >= 0) ii.emplace_back(wr, wc, it.value());
      else if (wr >= 0) ib.emplace_back(wr, -1 - wc, it.value());
      else if (wc < 0) out.bb(-1 - wr, -1 - wc) = it.value();
    }
  }
  out.ii.resize(ni, ni);
  out.ii.setFromTriplets(ii.begin(), ii.end());
  out.ii.makeCompressed();
  out.ib.resize(ni, nb);
  out.ib.setFromTriplets(ib.begin(), ib.end());
  return out;
}

// T^T A T from the blocks of A and V = [Psi Phi].
Eigen::MatrixXd project_blocks(const Blocks& a, const Eigen::MatrixXd& psi, const Eigen::MatrixXd& phi) {
  const Index nb = psi.cols();
  const Index m = phi.cols();
  Eigen::MatrixXd v(psi.rows(), nb + m);
  v << psi, phi;
  const Eigen::MatrixXd w = a.ii * v;                          // A_ii V
  const Eigen::MatrixXd g = v.transpose() * w;                 // V^T A_ii V
  const Eigen::MatrixXd c = (a.ib.transpose() * v).eval();     // A_bi V
  Eigen::MatrixXd r = g;
  r.topLeftCorner(nb, nb) += a.bb + c.leftCols(nb) + c.leftCols(nb).transpose();
  r.topRightCorner(nb, m) += c.rightCols(m);
  r.bottomLeftCorner(m, nb) = r.topRightCorner(nb, m).transpose();
  return 0.5 * (r + r.transpose());  // symmetric to the last bit
}

std::string hz(double lambda) {
  std::ostringstream s;
  s.precision(7);
  s << std::sqrt(std::max(lambda, 0.0)) / (2.0 * std::numbers::pi);
  return s.str();
}

bool clean_cut(const Eigen::VectorXd& lambda, Index m, double gap) {
  // Cut after mode m (1-based): between lambda(m-1) and lambda(m).
  if (m <= 0 || m >= lambda.size()) return true;
  const double f0 = std::sqrt(std::max(lambda(m - 1), 0.0));
  const double f1 = std::sqrt(std::max(lambda(m), 0.0));
  return !(f1 - f0 < gap * f1);
}

}  // namespace

CraigBamptonReduction craig_bampton(const SparseMatrix& mass, const SparseMatrix& stiffness,
                                    const std::vector<Index>& boundary,
                                    const CraigBamptonOptions& options) {
  options.validate();
  const Index n = stiffness.rows();
  if (n == 0 || stiffness.cols() != n || mass.rows() != n || mass.cols() != n)
    throw InputError("Craig-Bampton: mass and stiffness must be square and of one size");
  const Index nb = static_cast<Index>(boundary.size());
  if (nb == 0) throw InputError("Craig-Bampton: the boundary is empty: give at least one boundary DOF");
  {
    std::vector<Index> sorted = boundary;
    std::sort(sorted.begin(), sorted.end());
    if (sorted.front() < 0 || sorted.back() >= n)
      throw InputError("Craig-Bampton: a boundary row is outside the model's " + std::to_string(n) + " rows");
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      throw InputError("Craig-Bampton: a boundary DOF is given twice");
  }
  const Index ni = n - nb;
  const int m = options.modes;
  if (ni < 1) throw InputError("Craig-Bampton: every DOF is on the boundary: nothing to reduce");
  if (m > 0 && m + 2 >= ni)
    throw InputError("Craig-Bampton: modes = " + std::to_string(m) + ": the interior has only " +
                     std::to_string(ni) + " DOFs (at most " + std::to_string(std::max<Index>(ni - 3, 0)) +
                     " interface modes)");

  CraigBamptonReduction r;
  r.boundary = boundary;
  const std::vector<Index> where = positions(n, boundary);
  r.interior.reserve(static_cast<size_t>(ni));
  for (Index k = 0; k < n; ++k)
    if (where[static_cast<size_t>(k)] >= 0) r.interior.push_back(k);

  Stopwatch watch;
  const Blocks k = split(stiffness, where, nb);
  const Blocks mb = split(mass, where, nb);
  const SparseCholesky kii(k.ii);
  if (!kii.ok())
    throw InputError(
        "Craig-Bampton: the interior stiffness K_ii is singular: the boundary does not hold the "
        "structure (a free-free model needs boundary nodes that fix its rigid-body motion, at "
        "least three nodes not in a line)");
  r.constraint_modes = -kii.solve(Eigen::MatrixXd(k.ib));
  watch.stop(&r.timings.constraint_modes_s, &r.timings.constraint_modes_cpu_s);

  watch = Stopwatch();
  if (m > 0) {
    SparseEigenOptions eo;
    eo.count = static_cast<int>(std::min<Index>(m + options.lookahead, ni - 2));
    SparseEigenResult modes;
    if (options.shift == 0.0) {
      modes = lowest_eigenpairs(k.ii, mb.ii, kii, 0.0, eo);
    } else {
      eo.shift = options.shift;
      modes = lowest_eigenpairs(k.ii, mb.ii, eo);
    }
    r.interface_lambda = modes.lambda;
    r.interface_modes = modes.vectors.leftCols(m);
    if (!clean_cut(modes.lambda, m, options.degenerate_gap)) {
      Index below = m - 1, above = m + 1;
      while (below > 0 && !clean_cut(modes.lambda, below, options.degenerate_gap)) --below;
      while (above < modes.lambda.size() && !clean_cut(modes.lambda, above, options.degenerate_gap)) ++above;
      std::string msg = "the mode cut m = " + std::to_string(m) +
                        " falls inside a (near-)degenerate pair of fixed-interface modes: f" +
                        std::to_string(m) + " = " + hz(modes.lambda(m - 1)) + " Hz, f" +
                        std::to_string(m + 1) + " = " + hz(modes.lambda(m)) +
                        " Hz (a cyclic structure would lose its symmetry); clean cuts nearby: m = " +
                        std::to_string(below);
      if (above < modes.lambda.size()) msg += " or m = " + std::to_string(above);
      r.warnings.push_back(msg);
    }
  } else {
    r.interface_modes.resize(ni, 0);
    r.interface_lambda.resize(0);
  }
  watch.stop(&r.timings.interface_modes_s, &r.timings.interface_modes_cpu_s);

  watch = Stopwatch();
  r.mass = project_blocks(mb, r.constraint_modes, r.interface_modes);
  // K_r = diag(K_bb + K_bi Psi, Lambda): the coupling vanishes exactly (K_ii Psi = -K_ib).
  r.stiffness = Eigen::MatrixXd::Zero(nb + m, nb + m);
  const Eigen::MatrixXd kbb = k.bb + k.ib.transpose() * r.constraint_modes;
  r.stiffness.topLeftCorner(nb, nb) = 0.5 * (kbb + kbb.transpose());
  for (int j = 0; j < m; ++j) r.stiffness(nb + j, nb + j) = r.interface_lambda(j);
  watch.stop(&r.timings.projection_s, &r.timings.projection_cpu_s);
  return r;
}

Eigen::MatrixXd project(const CraigBamptonReduction& reduction, const SparseMatrix& a) {
  const Index nb = static_cast<Index>(reduction.boundary.size());
  const Index n = nb + static_cast<Index>(reduction.interior.size());
  RUB_DEMAND(a.rows() == n && a.cols() == n, "project: the matrix is not of the full model's size");
  const std::vector<Index> where = positions(n, reduction.boundary);
  return project_blocks(split(a, where, nb), reduction.constraint_modes, reduction.interface_modes);
}

Eigen::MatrixXd expand(const CraigBamptonReduction& reduction, const Eigen::MatrixXd& reduced) {
  const Index nb = static_cast<Index>(reduction.boundary.size());
  const Index m = reduction.modes();
  RUB_DEMAND(reduced.rows() == nb + m, "expand: the vectors are not of the reduced size");
  const Index n = nb + static_cast<Index>(reduction.interior.size());
  const Eigen::MatrixXd inner =
      reduction.constraint_modes * reduced.topRows(nb) + reduction.interface_modes * reduced.bottomRows(m);
  Eigen::MatrixXd full(n, reduced.cols());
  for (Index k = 0; k < nb; ++k) full.row(reduction.boundary[static_cast<size_t>(k)]) = reduced.row(k);
  for (size_t k = 0; k < reduction.interior.size(); ++k)
    full.row(reduction.interior[k]) = inner.row(static_cast<Index>(k));
  return full;
}

DofMap reduced_dof_map(const DofMap& full, const CraigBamptonReduction& reduction,
                       Partition mode_partition, int mode_blade) {
  std::vector<DofInfo> dofs;
  dofs.reserve(static_cast<size_t>(reduction.size()));
  for (Index b : reduction.boundary) dofs.push_back(full[b]);
  for (int j = 1; j <= reduction.modes(); ++j) {
    std::string label = "q";
    label += std::to_string(j);
    dofs.push_back({label, "", mode_partition, mode_partition == Partition::blade ? mode_blade : -1});
  }
  return DofMap(std::move(dofs), "Craig-Bampton reduction");
}

std::optional<double> static_flexibility_error(const SparseCholesky& factor,
                                               const CraigBamptonReduction& reduction) {
  if (!factor.ok()) return std::nullopt;
  const Index nb = static_cast<Index>(reduction.boundary.size());
  Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(factor.rows(), nb);
  for (Index k = 0; k < nb; ++k) unit(reduction.boundary[static_cast<size_t>(k)], k) = 1.0;
  const Eigen::MatrixXd x = factor.solve(unit);
  Eigen::MatrixXd full(nb, nb);
  for (Index k = 0; k < nb; ++k) full.row(k) = x.row(reduction.boundary[static_cast<size_t>(k)]);
  const Eigen::MatrixXd kbb = reduction.stiffness.topLeftCorner(nb, nb);
  const Eigen::LLT<Eigen::MatrixXd> llt(kbb);
  if (llt.info() != Eigen::Success) return std::nullopt;
  const Eigen::MatrixXd reduced = llt.solve(Eigen::MatrixXd::Identity(nb, nb));
  return (reduced - full).cwiseAbs().maxCoeff() / full.cwiseAbs().maxCoeff();
}

}  // namespace rub
