// Element classification, the linear matrices and the factorisation cache.

#include "linear_part.hpp"

#include <algorithm>
#include <cmath>

#include "rub/model/error.hpp"

namespace rub::detail {
namespace {

SparseMatrix from_triplets(Index n, const std::vector<Triplet>& t) {
  SparseMatrix m(n, n);
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

double max_abs(const SparseMatrix& a) {
  double m = 0.0;
  for (Index k = 0; k < a.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(a, k); it; ++it) m = std::max(m, std::abs(it.value()));
  return m;
}

bool nearly_equal(const SparseMatrix& a, const SparseMatrix& b) {
  const double scale = std::max(max_abs(a), max_abs(b));
  return max_abs(SparseMatrix(a - b)) <= 1e-13 * scale;
}

bool is_symmetric(const SparseMatrix& a) {
  return max_abs(SparseMatrix(SparseMatrix(a.transpose()) - a)) <= 1e-13 * max_abs(a);
}

// Scatters global triplets into a local dense matrix over `dofs`.
void localise(const std::vector<Triplet>& t, const std::vector<Index>& dofs, Eigen::MatrixXd& out,
              const Element& e) {
  out.setZero(static_cast<Index>(dofs.size()), static_cast<Index>(dofs.size()));
  auto local = [&](Index g) {
    const auto it = std::find(dofs.begin(), dofs.end(), g);
    RUB_DEMAND(it != dofs.end(), "linear_matrices of a speed-dependent element touches a row "
                                 "outside its dofs()");
    (void)e;
    return static_cast<Index>(it - dofs.begin());
  };
  for (const Triplet& x : t) out(local(x.row()), local(x.col())) += x.value();
}

}  // namespace

LinearPart::LinearPart(const LinearModel& model, std::vector<ElementSlot>& slots,
                       Index dense_limit)
    : model_(model), n_(model.size()), dense_(model.size() <= dense_limit) {
  std::vector<Triplet> c_fold, k_fold;
  // Speeds at which the linear elements are probed for speed dependence.
  constexpr double kProbe[] = {0.0, 377.0, 1234.5};
  for (ElementSlot& s : slots) {
    const Element& e = *s.element;
    s.traits = e.traits();
    const auto d = e.dofs();
    s.dofs.assign(d.begin(), d.end());
    for (Index g : s.dofs) RUB_DEMAND(g >= 0 && g < n_, "an element DOF lies outside the model");
    if (s.traits.state_independent) {
      s.kind = SlotKind::load;
      continue;
    }
    s.kind = SlotKind::nonlinear;
    if (!s.traits.linear || s.traits.has_history) continue;
    std::vector<Triplet> c[3], k[3];
    bool linear = true;
    for (int i = 0; i < 3; ++i) linear = linear && e.linear_matrices(kProbe[i], &c[i], &k[i]);
    if (!linear) continue;
    const SparseMatrix c0 = from_triplets(n_, c[0]), k0 = from_triplets(n_, k[0]);
    bool constant = true;
    for (int i = 1; i < 3; ++i)
      constant = constant && nearly_equal(c0, from_triplets(n_, c[i])) &&
                 nearly_equal(k0, from_triplets(n_, k[i]));
    if (constant) {
      s.kind = SlotKind::folded;
      c_fold.insert(c_fold.end(), c[0].begin(), c[0].end());
      k_fold.insert(k_fold.end(), k[0].begin(), k[0].end());
    } else {
      s.kind = SlotKind::speed_linear;
      speed_dependent_ = true;
    }
  }
  speed_dependent_ = speed_dependent_ || model.speed_dependent();

  c_const_ = from_triplets(n_, c_fold);
  k_const_ = from_triplets(n_, k_fold);
  if (!model.speed_dependent()) {
    k_const_ = k_const_ + model.stiffness();
  } else {
    dk_ = model.speed_stiffness()->k1 - model.stiffness();
  }
  c_const_.makeCompressed();
  k_const_.makeCompressed();
  if (dense_) {
    c_dense_ = Eigen::MatrixXd(c_const_);
    k_dense_ = Eigen::MatrixXd(k_const_);
  }

  // B: the union of the DOFs Newton iterates on, sorted.
  for (const ElementSlot& s : slots)
    if (s.kind == SlotKind::nonlinear || s.kind == SlotKind::speed_linear)
      b_dofs_.insert(b_dofs_.end(), s.dofs.begin(), s.dofs.end());
  std::sort(b_dofs_.begin(), b_dofs_.end());
  b_dofs_.erase(std::unique(b_dofs_.begin(), b_dofs_.end()), b_dofs_.end());
  for (ElementSlot& s : slots) {
    if (s.kind != SlotKind::nonlinear && s.kind != SlotKind::speed_linear) continue;
    s.zmap.clear();
    for (Index g : s.dofs)
      s.zmap.push_back(static_cast<Index>(
          std::lower_bound(b_dofs_.begin(), b_dofs_.end(), g) - b_dofs_.begin()));
  }
  set_reference(0.0, slots);
}

void LinearPart::constant_force(const Eigen::VectorXd& q, const Eigen::VectorXd& v, double omega,
                                Eigen::VectorXd& out) const {
  if (dense_) {
    out.noalias() = c_dense_ * v;
    out.noalias() += k_dense_ * q;
  } else {
    out.noalias() = c_const_ * v;
    out.noalias() += k_const_ * q;
  }
  if (model_.speed_dependent()) {
    const double fe = model_.modulus_factor(omega);
    const double s = model_.square_law_weight(omega);
    out.noalias() += fe * (model_.stiffness() * q);
    out.noalias() += (fe * s) * (dk_ * q);
  }
}

void LinearPart::add_reference_force(const std::vector<ElementSlot>& slots,
                                     const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                     Eigen::VectorXd& out) const {
  for (const ElementSlot& s : slots) {
    if (s.kind != SlotKind::speed_linear) continue;
    const Index m = s.size();
    for (Index i = 0; i < m; ++i) {
      double f = 0.0;
      for (Index j = 0; j < m; ++j) {
        const Index g = s.dofs[static_cast<size_t>(j)];
        f += s.c_ref(i, j) * v[g] + s.k_ref(i, j) * q[g];
      }
      out[s.dofs[static_cast<size_t>(i)]] += f;
    }
  }
}

bool LinearPart::needs_refresh(double omega, double fraction) const {
  if (!speed_dependent_) return false;
  const double scale = std::max({std::abs(omega_ref_), std::abs(omega), 1.0});
  return std::abs(omega - omega_ref_) > fraction * scale;
}

void LinearPart::set_reference(double omega, std::vector<ElementSlot>& slots) {
  omega_ref_ = omega;
  ++generation_;
  c_ref_ = c_const_;
  k_ref_ = k_const_;
  if (model_.speed_dependent()) k_ref_ = k_ref_ + model_.stiffness_at(omega);
  std::vector<Triplet> ct, kt;
  for (ElementSlot& s : slots) {
    if (s.kind != SlotKind::speed_linear) continue;
    std::vector<Triplet> c, k;
    s.element->linear_matrices(omega, &c, &k);
    localise(c, s.dofs, s.c_ref, *s.element);
    localise(k, s.dofs, s.k_ref, *s.element);
    ct.insert(ct.end(), c.begin(), c.end());
    kt.insert(kt.end(), k.begin(), k.end());
  }
  if (!ct.empty()) c_ref_ = c_ref_ + from_triplets(n_, ct);
  if (!kt.empty()) k_ref_ = k_ref_ + from_triplets(n_, kt);
  c_ref_.makeCompressed();
  k_ref_.makeCompressed();
  symmetric_ = is_symmetric(c_ref_) && is_symmetric(k_ref_);
}

SparseMatrix LinearPart::effective(double cm, double cc, double ck) const {
  SparseMatrix s = cm * model_.mass() + cc * c_ref_ + ck * k_ref_;
  s.makeCompressed();
  return s;
}

Eigen::MatrixXd LinearPart::force_derivative(double cv) const {
  if (!dense_ || model_.speed_dependent()) return {};
  return k_dense_ + cv * c_dense_;
}

SparseMatrix LinearPart::stiffness_defect(double omega) const {
  if (!model_.speed_dependent()) return SparseMatrix(n_, n_);
  return model_.stiffness_at(omega) - model_.stiffness_at(omega_ref_);
}

Factorization::Factorization(const SparseMatrix& s, bool dense, bool symmetric,
                             const std::vector<Index>& b) {
  const Index n = s.rows();
  const Index nb = static_cast<Index>(b.size());
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(n, nb);
  for (Index j = 0; j < nb; ++j) e(b[static_cast<size_t>(j)], j) = 1.0;
  if (dense) {
    const Eigen::MatrixXd d(s);
    if (symmetric) {
      kind_ = Kind::dense_ldlt;
      ldlt_.compute(d);
      ok_ = ldlt_.info() == Eigen::Success && (ldlt_.vectorD().array() != 0.0).all();
      if (ok_ && nb > 0) w_ = ldlt_.solve(e);
    } else {
      kind_ = Kind::dense_lu;
      lu_.compute(d);
      ok_ = (lu_.matrixLU().diagonal().array() != 0.0).all();
      if (ok_ && nb > 0) w_ = lu_.solve(e);
    }
  } else if (symmetric) {
    kind_ = Kind::sparse_ldlt;
    sldlt_.compute(s);
    ok_ = sldlt_.info() == Eigen::Success;
    if (ok_ && nb > 0) w_ = sldlt_.solve(e);
  } else {
    kind_ = Kind::sparse_lu;
    slu_.analyzePattern(s);
    slu_.factorize(s);
    ok_ = slu_.info() == Eigen::Success;
    if (ok_ && nb > 0) w_ = slu_.solve(e);
  }
  if (!ok_) return;
  if (nb == 0) w_.resize(n, 0);  // no non-linear DOFs: nothing to solve for
  ok_ = w_.allFinite();
  wb_.resize(nb, nb);
  for (Index i = 0; i < nb; ++i) wb_.row(i) = w_.row(b[static_cast<size_t>(i)]);
}

void Factorization::solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& out) const {
  switch (kind_) {
    case Kind::dense_ldlt: out = ldlt_.solve(rhs); break;
    case Kind::dense_lu: out = lu_.solve(rhs); break;
    case Kind::sparse_ldlt: out = sldlt_.solve(rhs); break;
    case Kind::sparse_lu: out = slu_.solve(rhs); break;
  }
}

const Factorization* FactorCache::get(double h, const SchemeCoefficients& c,
                                      const LinearPart& linear, Index dense_limit,
                                      long* factorizations) {
  ++clock_;
  for (auto& e : entries_)
    if (e->h == h && e->generation == linear.generation()) {
      e->last_used = clock_;
      return e->ok() ? e.get() : nullptr;
    }
  // Drop stale entries (another reference speed), then the least recently used.
  std::erase_if(entries_, [&](const auto& e) { return e->generation != linear.generation(); });
  if (static_cast<int>(entries_.size()) >= capacity_) {
    auto lru = std::min_element(entries_.begin(), entries_.end(),
                                [](const auto& a, const auto& b) { return a->last_used < b->last_used; });
    entries_.erase(lru);
  }
  const double cm = (1.0 - c.am) / (c.beta * h * h);
  const double cc = (1.0 - c.af) * c.gamma / (c.beta * h);
  const double ck = 1.0 - c.af;
  auto f = std::make_unique<Factorization>(linear.effective(cm, cc, ck),
                                           linear.size() <= dense_limit, linear.symmetric(),
                                           linear.b_dofs());
  ++*factorizations;
  f->force_derivative = linear.force_derivative(c.gamma / (c.beta * h));
  f->h = h;
  f->generation = linear.generation();
  f->last_used = clock_;
  entries_.push_back(std::move(f));
  return entries_.back()->ok() ? entries_.back().get() : nullptr;
}

}  // namespace rub::detail
