// Element classification, the linear matrices and the factorisation cache.

#include "linear_part.hpp"

#include <algorithm>
#include <cmath>

#include "rub/model/error.hpp"

namespace rub::detail {

std::string slot_trouble(const ElementSlot& s, Status st) {
  const std::string who = s.element->describe();
  if (st == Status::fatal) return who + ": fatal";
  if (!s.f.allFinite()) return who + " returned a non-finite force (NaN or Inf)";
  return who + " asked for a shorter step";
}

namespace {

double max_abs(const SparseMatrix& a) {
  double m = 0.0;
  for (Index k = 0; k < a.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(a, k); it; ++it) m = std::max(m, std::abs(it.value()));
  return m;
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

std::vector<const Element*> elements_of(const std::vector<ElementSlot>& slots) {
  std::vector<const Element*> out;
  for (const ElementSlot& s : slots) out.push_back(s.element);
  return out;
}

}  // namespace

LinearPart::LinearPart(const LinearModel& model, std::vector<ElementSlot>& slots,
                       Index dense_limit)
    : model_(model),
      n_(model.size()),
      structure_(model, elements_of(slots)),
      dense_(model.size() <= dense_limit) {
  for (size_t i = 0; i < slots.size(); ++i) {
    ElementSlot& s = slots[i];
    s.traits = s.element->traits();
    const auto d = s.element->dofs();
    s.dofs.assign(d.begin(), d.end());
    s.kind = structure_.role(i);
  }
  speed_dependent_ = structure_.speed_dependent();
  c_base_ = structure_.folded_damping();
  k_base_ = structure_.folded_stiffness();
  if (!model.speed_dependent()) k_base_ = k_base_ + model.stiffness();
  c_base_.makeCompressed();
  k_base_.makeCompressed();
  if (!structure_.has_refreshed()) set_constant(0.0);  // else: set_reference() below

  // B: the union of the DOFs Newton iterates on, sorted.
  b_dofs_ = structure_.dofs_of({SlotKind::nonlinear, SlotKind::speed_linear});
  for (ElementSlot& s : slots) {
    if (s.kind != SlotKind::nonlinear && s.kind != SlotKind::speed_linear) continue;
    s.zmap.clear();
    for (Index g : s.dofs)
      s.zmap.push_back(static_cast<Index>(
          std::lower_bound(b_dofs_.begin(), b_dofs_.end(), g) - b_dofs_.begin()));
  }
  set_reference(0.0, slots);
  force_dofs_ = structure_.dofs_of({SlotKind::load, SlotKind::nonlinear, SlotKind::speed_linear});
  propagator_allowed_ = dense_ && !model.speed_dependent() && !speed_dependent_ &&
                        structure_.dofs_of({SlotKind::speed_linear}).empty() &&
                        4 * static_cast<Index>(force_dofs_.size()) <= n_;
  if (propagator_allowed_) {
    // C_c = alpha M + beta K_c? Least squares on the entries (Frobenius products).
    const Eigen::MatrixXd m(model.mass());
    const auto dot = [](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
      return (a.array() * b.array()).sum();
    };
    const double mm = dot(m, m), mk = dot(m, k_dense_), kk = dot(k_dense_, k_dense_);
    const double cm = dot(c_dense_, m), ck = dot(c_dense_, k_dense_);
    const double det = mm * kk - mk * mk;
    if (det > 1e-12 * mm * kk) {
      alpha_ = (cm * kk - ck * mk) / det;
      beta_ = (ck * mm - cm * mk) / det;
      proportional_ =
          (c_dense_ - alpha_ * m - beta_ * k_dense_).norm() <= 1e-12 * std::max(c_dense_.norm(), 1e-300);
    }
    if (!proportional_) alpha_ = beta_ = 0.0;
  }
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
  if (model_.speed_dependent()) model_.add_stiffness_product(omega, q, out);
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

void LinearPart::set_constant(double omega) {
  c_const_ = c_base_;
  k_const_ = k_base_;
  if (structure_.has_refreshed()) {
    std::vector<Triplet> c, k;
    structure_.refreshed_matrices(omega, &c, &k);
    if (!c.empty()) c_const_ = c_const_ + sparse_from_triplets(n_, c);
    if (!k.empty()) k_const_ = k_const_ + sparse_from_triplets(n_, k);
    c_const_.makeCompressed();
    k_const_.makeCompressed();
  }
  if (dense_) {
    c_dense_ = Eigen::MatrixXd(c_const_);
    k_dense_ = Eigen::MatrixXd(k_const_);
  }
}

void LinearPart::set_reference(double omega, std::vector<ElementSlot>& slots) {
#ifndef NDEBUG
  structure_.check_declarations(omega);  // a folded element that changes at omega stops here
#endif
  omega_ref_ = omega;
  ++generation_;
  if (structure_.has_refreshed() && (generation_ == 1 || omega != constant_omega_)) {
    set_constant(omega);
    constant_omega_ = omega;
  }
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
  if (!ct.empty()) c_ref_ = c_ref_ + sparse_from_triplets(n_, ct);
  if (!kt.empty()) k_ref_ = k_ref_ + sparse_from_triplets(n_, kt);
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

void Factorization::prepare_propagator(const LinearPart& linear) {
  if (!ok_ || (kind_ != Kind::dense_ldlt && kind_ != Kind::dense_lu)) return;
  proportional = linear.proportional();
  alpha = linear.alpha(), beta = linear.beta();
  const Index n = linear.size();
  const auto& f = linear.force_dofs();
  const Index nf = static_cast<Index>(f.size());
  const Index blocks = proportional ? 1 : 2;  // S^-1 K_c (and S^-1 C_c)
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, blocks * n + nf);
  rhs.leftCols(n) = linear.dense_stiffness();
  if (!proportional) rhs.middleCols(n, n) = linear.dense_damping();
  for (Index j = 0; j < nf; ++j) rhs(f[static_cast<size_t>(j)], blocks * n + j) = 1.0;
  propagator = kind_ == Kind::dense_ldlt ? Eigen::MatrixXd(ldlt_.solve(rhs))
                                         : Eigen::MatrixXd(lu_.solve(rhs));
  if (!propagator.allFinite()) propagator.resize(0, 0);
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
                                      long* factorizations, bool keep, bool propagator) {
  ++clock_;
  for (auto& e : entries_)
    if (e->h == h && e->generation == linear.generation()) {
      e->last_used = clock_;
      return e->ok() ? e.get() : nullptr;
    }
  if (!keep && one_off_ && one_off_->h == h && one_off_->generation == linear.generation())
    return one_off_->ok() ? one_off_.get() : nullptr;
  // Drop stale entries (another reference speed), then the least recently used.
  std::erase_if(entries_, [&](const auto& e) { return e->generation != linear.generation(); });
  if (keep && static_cast<int>(entries_.size()) >= capacity_) {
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
  f->cm = cm, f->cc = cc, f->ck = ck;
  f->force_derivative = linear.force_derivative(c.gamma / (c.beta * h));
  // A ladder step's factorisation serves many steps: its propagator (2 n^3) pays
  // after a few hundred; a one-off landing step's would not.
  if (keep && propagator && linear.propagator_allowed()) f->prepare_propagator(linear);
  f->h = h;
  f->generation = linear.generation();
  f->last_used = clock_;
  if (!keep) {
    one_off_ = std::move(f);
    return one_off_->ok() ? one_off_.get() : nullptr;
  }
  entries_.push_back(std::move(f));
  return entries_.back()->ok() ? entries_.back().get() : nullptr;
}

}  // namespace rub::detail
