// ModalReceptance: the receptance by modal synthesis (modal_receptance.hpp).

#include "modal_receptance.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace rub::detail {
namespace {

using Complex = std::complex<double>;

// |A - A^T| <= 1e-12 |A| (max norms).
bool symmetric(const Eigen::MatrixXd& a) {
  const double scale = a.cwiseAbs().maxCoeff();
  return (a - a.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * scale;
}

}  // namespace

std::unique_ptr<ModalReceptance> ModalReceptance::build(const LinearStructure& structure,
                                                        const std::vector<Index>& nonlinear_dofs,
                                                        const std::vector<Index>& load_rows,
                                                        std::string* why_not) {
  if (structure.speed_dependent()) {
    *why_not = "the linear part changes with the speed (K(W), gyroscopic or refreshed damping)";
    return nullptr;
  }
  const Index n = structure.size();
  const SparseMatrix ks = structure.stiffness(0.0), cs = structure.damping(0.0);
  const SparseMatrix& ms = structure.model().mass();
  const Eigen::MatrixXd k = Eigen::MatrixXd(ks), m = Eigen::MatrixXd(ms);
  if (!symmetric(k) || !symmetric(m) || !symmetric(Eigen::MatrixXd(cs))) {
    *why_not = "K, C or M is not symmetric";
    return nullptr;
  }
  if (Eigen::LLT<Eigen::MatrixXd>(m).info() != Eigen::Success) {
    *why_not = "M is not positive definite";
    return nullptr;
  }

  // The local damping: folded elements whose damping touches few rows.
  std::vector<Triplet> local;
  std::vector<Index> rows;
  for (const Element* e : structure.elements_with({ElementRole::folded})) {
    std::vector<Triplet> t;
    if (!e->linear_matrices(0.0, &t, nullptr) || t.empty()) continue;
    std::vector<Index> r;
    for (const Triplet& x : t) r.push_back(x.row()), r.push_back(x.col());
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
    if (static_cast<Index>(r.size()) > kLocalRows) continue;
    local.insert(local.end(), t.begin(), t.end());
    rows.insert(rows.end(), r.begin(), r.end());
  }
  const SparseMatrix cl = sparse_from_triplets(n, local);
  const SparseMatrix cg = cs - cl;

  std::unique_ptr<ModalReceptance> out(new ModalReceptance);
  ModalReceptance& mr = *out;
  mr.e_ = nonlinear_dofs;
  mr.e_.insert(mr.e_.end(), load_rows.begin(), load_rows.end());
  mr.e_.insert(mr.e_.end(), rows.begin(), rows.end());
  std::sort(mr.e_.begin(), mr.e_.end());
  mr.e_.erase(std::unique(mr.e_.begin(), mr.e_.end()), mr.e_.end());
  for (Index d : nonlinear_dofs)
    mr.n_pos_.push_back(std::lower_bound(mr.e_.begin(), mr.e_.end(), d) - mr.e_.begin());
  const Index ne = static_cast<Index>(mr.e_.size());
  mr.cl_ = Eigen::MatrixXd(cl)(mr.e_, mr.e_);
  mr.local_ = !local.empty();

  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(
      k, m, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  if (es.info() != Eigen::Success) {
    *why_not = "the eigenproblem K phi = lambda M phi did not converge";
    return nullptr;
  }
  mr.lambda_ = es.eigenvalues();
  if (n > 0 && !(mr.lambda_.minCoeff() > 1e-12 * mr.lambda_.cwiseAbs().maxCoeff())) {
    *why_not = "K is not positive definite (a rigid-body mode)";
    return nullptr;
  }
  mr.phi_ = es.eigenvectors();
  mr.phi_e_ = mr.phi_(mr.e_, Eigen::all);
  // Modal damping of C_g and its defect: C_g phi_j - c_j M phi_j.
  const Eigen::MatrixXd cphi = cg * mr.phi_;
  mr.c_ = mr.phi_.cwiseProduct(cphi).colwise().sum().transpose();
  const Eigen::MatrixXd g = cphi - (ms * mr.phi_) * mr.c_.asDiagonal();
  const double cmax = n > 0 ? cphi.colwise().norm().maxCoeff() : 0.0;
  mr.defect_ = cmax > 0.0 ? g.colwise().norm().maxCoeff() / cmax : 0.0;
  (void)ne;
  return out;
}

bool ModalReceptance::fill(int k, double w, int nu, const Eigen::VectorXcd& p,
                           const Eigen::VectorXcd* dp, HarmonicBlock* blk) {
  const size_t kk = static_cast<size_t>(k);
  if (g_.size() <= kk) g_.resize(kk + 1), re_.resize(kk + 1), omega_k_.resize(kk + 1);
  const double om = k * w;
  Eigen::VectorXcd& g = g_[kk];
  g.resize(lambda_.size());
  for (Index j = 0; j < lambda_.size(); ++j) {
    const double re = lambda_[j] - om * om, im = om * c_[j], d = re * re + im * im;
    g[j] = Complex(re / d, -im / d);  // 1 / (re + i im) without the library's complex division
  }
  if (!g.allFinite()) return false;
  const Index ne = boundary_size(), m = static_cast<Index>(n_pos_.size());
  const Eigen::MatrixXcd a = phi_e_.cast<Complex>() * g.asDiagonal();
  const Eigen::MatrixXcd r0 = a * phi_e_.transpose().cast<Complex>();
  Eigen::MatrixXcd& re = re_[kk];
  Eigen::PartialPivLU<Eigen::MatrixXcd> r0lu;
  const bool local = local_ && om != 0.0;
  if (local) {
    r0lu.compute(r0);
    if (!(r0lu.rcond() > 1e-15)) return false;
    const Eigen::MatrixXcd d = r0lu.inverse() + Complex(0.0, om) * cl_.cast<Complex>();
    Eigen::PartialPivLU<Eigen::MatrixXcd> dlu(d);
    if (!(dlu.rcond() > 1e-15)) return false;
    re = dlu.inverse();
  } else {
    re = r0;
  }
  omega_k_[kk] = om;
  Eigen::VectorXcd pe(ne);
  for (Index i = 0; i < ne; ++i) pe[i] = p[e_[static_cast<size_t>(i)]];
  const Eigen::MatrixXcd ren = re(n_pos_, Eigen::all);  // m x |E|
  blk->r = ren(Eigen::all, n_pos_);
  blk->qlin = ren * pe;
  if (m > 0) {
    Eigen::PartialPivLU<Eigen::MatrixXcd> rlu(blk->r);
    if (!(rlu.rcond() > 1e-15)) return false;
    blk->s = rlu.inverse();
  } else {
    blk->s.resize(0, 0);
  }
  blk->x.resize(0, 0);
  blk->z.resize(0);
  if (dp) {
    // dg/dW = -g^2 (-2 Omega + i c) dOmega/dW, dOmega/dW = k / nu.
    const double dom = static_cast<double>(k) / nu;
    Eigen::VectorXcd dg(g.size());
    for (Index j = 0; j < g.size(); ++j)
      dg[j] = -(g[j] * g[j]) * Complex(-2.0 * om * dom, c_[j] * dom);
    const Eigen::MatrixXcd dr0 =
        phi_e_.cast<Complex>() * dg.asDiagonal() * phi_e_.transpose().cast<Complex>();
    Eigen::MatrixXcd dre;
    if (local) {
      const Eigen::MatrixXcd r0i = r0lu.inverse();
      const Eigen::MatrixXcd dd = -(r0i * dr0 * r0i) + Complex(0.0, dom) * cl_.cast<Complex>();
      dre = -(re * dd * re);
    } else {
      dre = dr0;
    }
    Eigen::VectorXcd dpe(ne);
    for (Index i = 0; i < ne; ++i) dpe[i] = (*dp)[e_[static_cast<size_t>(i)]];
    const Eigen::MatrixXcd dren = dre(n_pos_, Eigen::all);
    const Eigen::MatrixXcd dr = dren(Eigen::all, n_pos_);
    blk->ds = m > 0 ? Eigen::MatrixXcd(-(blk->s * dr * blk->s)) : Eigen::MatrixXcd(0, 0);
    blk->dqlin = dren * pe + ren * dpe;
  }
  return blk->r.allFinite() && blk->s.allFinite() && blk->qlin.allFinite();
}

void ModalReceptance::response(const std::vector<Eigen::VectorXcd>& p, const Eigen::MatrixXcd& f,
                               Eigen::MatrixXcd* q) const {
  const Index n = size(), ne = boundary_size(), h1 = static_cast<Index>(g_.size());
  Eigen::MatrixXd eta(n, 2 * h1);
  Eigen::VectorXcd fe(ne), qe(ne);
  for (Index k = 0; k < h1; ++k) {
    const size_t kk = static_cast<size_t>(k);
    for (Index i = 0; i < ne; ++i) fe[i] = p[kk][e_[static_cast<size_t>(i)]];
    for (size_t j = 0; j < n_pos_.size(); ++j) fe[n_pos_[j]] += f(static_cast<Index>(j), k);
    if (local_ && omega_k_[kk] != 0.0) {
      qe.noalias() = re_[kk] * fe;
      fe.noalias() -= Complex(0.0, omega_k_[kk]) * (cl_.cast<Complex>() * qe);
    }
    const Eigen::VectorXcd t = (phi_e_.transpose().cast<Complex>() * fe).cwiseProduct(g_[kk]);
    eta.col(2 * k) = t.real();
    eta.col(2 * k + 1) = t.imag();
  }
  const Eigen::MatrixXd qq = phi_ * eta;
  q->resize(n, h1);
  for (Index k = 0; k < h1; ++k) {
    q->col(k).real() = qq.col(2 * k);
    q->col(k).imag() = qq.col(2 * k + 1);
  }
}

}  // namespace rub::detail
