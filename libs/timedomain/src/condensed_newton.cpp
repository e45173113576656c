// The step residual, the condensed Newton on the non-linear DOFs and the full
// Newton reference (see condensed_newton.hpp).

#include "condensed_newton.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace rub::detail {
namespace {

bool any_nonzero(const std::vector<Triplet>& t) {
  for (const Triplet& x : t)
    if (x.value() != 0.0) return true;
  return false;
}

bool all_finite(const std::vector<Triplet>& t) {
  for (const Triplet& x : t)
    if (!std::isfinite(x.value())) return false;
  return true;
}

// Calls f(row, col, value) for each non-zero entry of a sparse slot's
// jac = dfdq_t + jac_cv dfdv_t (local indices; entries with the same (row, col)
// are visited separately and are to be summed).
template <class F>
void for_each_jac_entry(const ElementSlot& e, F&& f) {
  for (const Triplet& x : e.dfdq_t)
    if (x.value() != 0.0) f(x.row(), x.col(), x.value());
  if (e.jac_cv == 0.0) return;
  for (const Triplet& x : e.dfdv_t)
    if (e.jac_cv * x.value() != 0.0) f(x.row(), x.col(), e.jac_cv * x.value());
}

// Appends scale * jac of a slot (sparse or dense) to t in global DOFs: the element part of a
// sparse tangent, shared by the correction's tangent and the full sparse tangent.
void append_jacobian(const ElementSlot& e, double scale, std::vector<Triplet>& t) {
  if (e.sparse) {
    for_each_jac_entry(e, [&](Index i, Index j, double value) {
      t.emplace_back(e.dofs[static_cast<size_t>(i)], e.dofs[static_cast<size_t>(j)], scale * value);
    });
    return;
  }
  for (Index i = 0; i < e.size(); ++i)
    for (Index j = 0; j < e.size(); ++j)
      if (e.jac(i, j) != 0.0)
        t.emplace_back(e.dofs[static_cast<size_t>(i)], e.dofs[static_cast<size_t>(j)],
                       scale * e.jac(i, j));
}

}  // namespace

StepSolver::StepSolver(const LinearPart& linear, std::vector<ElementSlot>& slots)
    : linear_(linear), slots_(slots), n_(linear.size()), nb_(linear.nb()) {
  for (Eigen::VectorXd* v : {&qa_, &vt_, &x_, &xl_, &r_full_, &y_, &vel_, &acc_, &tmp_})
    v->setZero(n_);
  for (Eigen::VectorXd* v : {&z_, &zl_, &vb_, &g_, &r_, &dz_, &xb_}) v->setZero(nb_);
  apos_.assign(static_cast<size_t>(nb_), -1);
  active_.reserve(static_cast<size_t>(nb_));
  gaa_.resize(nb_, nb_);
  taa_.resize(nb_, nb_);
  u_.resize(nb_);
  rhs_a_.resize(nb_);
}

void StepSolver::predict(const StepInput& in) {
  const double h = in.h;
  qa_ = *in.q + h * *in.v + (h * h * (0.5 - in.c.beta)) * *in.a;
  vt_ = *in.v + (h * (1.0 - in.c.gamma)) * *in.a;
}

void StepSolver::velocity(const StepInput& in, const Eigen::VectorXd& x,
                          Eigen::VectorXd& v) const {
  v = vt_ + (in.c.gamma / (in.c.beta * in.h)) * (x - qa_);
}

void StepSolver::residual_linear(const StepInput& in, const Eigen::VectorXd& x,
                                 Eigen::VectorXd& out) {
  const SchemeCoefficients& c = in.c;
  const double ca = 1.0 / (c.beta * in.h * in.h);
  velocity(in, x, vel_);
  // Inertia at n+1-am.
  acc_ = (ca * (1.0 - c.am)) * (x - qa_) + c.am * *in.a;
  out.noalias() = linear_.mass() * acc_;
  // Linear forces at n+1-af.
  linear_.constant_force(x, vel_, in.step.to.omega, tmp_);
  if (&x == &qa_) {
    lc_qa_ = tmp_;
    lc_qa_valid_ = true;
  }
  linear_.add_reference_force(slots_, x, vel_, tmp_);
  out += (1.0 - c.af) * (tmp_ - *in.p) + c.af * (*in.l_committed - *in.f_committed);
}

double StepSolver::weighted_max(const Eigen::VectorXd& d, const Eigen::VectorXd& x,
                                double q_ref) const {
  double m = 0.0;
  for (Index i = 0; i < d.size(); ++i)
    m = std::max(m, std::abs(d[i]) / std::max(std::abs(x[i]) + q_ref, DBL_MIN));
  return m;
}

Status StepSolver::evaluate_b(const Step& step, const Eigen::VectorXd& z,
                              const Eigen::VectorXd& vb, bool jacobians, double cv,
                              Eigen::VectorXd& g, std::string* message) {
  g.setZero();
  for (ElementSlot& s : slots_) {
    if (s.kind != SlotKind::nonlinear && s.kind != SlotKind::speed_linear) continue;
    const Index m = s.size();
    for (Index i = 0; i < m; ++i) {
      s.q[i] = z[s.zmap[static_cast<size_t>(i)]];
      s.v[i] = vb[s.zmap[static_cast<size_t>(i)]];
    }
    const bool want_v = jacobians && s.traits.uses_velocity;
    Status st;
    if (s.sparse) {
      st = s.sparse->evaluate_sparse(step, s.q, s.v, s.committed.get(), s.f,
                                     jacobians ? &s.dfdq_t : nullptr,
                                     want_v ? &s.dfdv_t : nullptr, s.trial.get());
    } else {
      Mat dq(s.dfdq), dv(s.dfdv);
      st = s.element->evaluate(step, s.q, s.v, s.committed.get(), s.f, jacobians ? &dq : nullptr,
                               want_v ? &dv : nullptr, s.trial.get());
    }
    if (st != Status::ok || !s.f.allFinite()) {
      if (message) *message = slot_trouble(s, st);
      return st == Status::fatal ? Status::fatal : Status::retry;
    }
    for (Index i = 0; i < m; ++i) g[s.zmap[static_cast<size_t>(i)]] += s.f[i];
    if (s.kind == SlotKind::speed_linear) {
      // Defect from the reference matrices in S: f + C_ref v + K_ref q.
      for (Index i = 0; i < m; ++i)
        g[s.zmap[static_cast<size_t>(i)]] += s.c_ref.row(i).dot(s.v) + s.k_ref.row(i).dot(s.q);
    }
    if (!jacobians) continue;
    // The combined Jacobian is formed only for elements that are active now.
    s.jac_cv = want_v ? cv : 0.0;
    if (s.sparse) {
      s.active = any_nonzero(s.dfdq_t) || (want_v && any_nonzero(s.dfdv_t));
      continue;
    }
    s.active = s.kind == SlotKind::speed_linear || (m > 0 && s.dfdq.array().abs().maxCoeff() != 0.0) ||
               (want_v && s.dfdv.array().abs().maxCoeff() != 0.0);
  }
  return Status::ok;
}

bool StepSolver::form_jacobian(ElementSlot& s) const {
  // Sparse: jac stays the triplet lists, used where they are read.
  if (s.sparse) return all_finite(s.dfdq_t) && (s.jac_cv == 0.0 || all_finite(s.dfdv_t));
  s.jac = s.dfdq;
  if (s.jac_cv != 0.0) s.jac += s.jac_cv * s.dfdv;
  if (s.kind == SlotKind::speed_linear) s.jac += s.k_ref + s.jac_cv * s.c_ref;
  return s.jac.allFinite();
}

bool StepSolver::condensed_correction(const StepInput& in, const Factorization& s) {
  const double w = 1.0 - in.c.af;
  const Eigen::MatrixXd& wb = s.wb();
  // Active DOFs: rows and columns of the non-zero Jacobian entries.
  active_.clear();
  for (ElementSlot& e : slots_) {
    if ((e.kind != SlotKind::nonlinear && e.kind != SlotKind::speed_linear) || !e.active) continue;
    if (!form_jacobian(e)) return false;
    if (e.sparse) {
      // The local indices of the non-zero entries, in increasing order (as the
      // dense scan below visits them).
      e.touched.clear();
      for_each_jac_entry(e, [&e](Index i, Index j, double) {
        e.touched.push_back(i);
        e.touched.push_back(j);
      });
      std::sort(e.touched.begin(), e.touched.end());
      e.touched.erase(std::unique(e.touched.begin(), e.touched.end()), e.touched.end());
      for (Index i : e.touched) {
        const Index zi = e.zmap[static_cast<size_t>(i)];
        if (apos_[static_cast<size_t>(zi)] < 0) {
          apos_[static_cast<size_t>(zi)] = static_cast<Index>(active_.size());
          active_.push_back(zi);
        }
      }
      continue;
    }
    const Index m = e.size();
    for (Index i = 0; i < m; ++i) {
      if (!e.jac.row(i).any() && !e.jac.col(i).any()) continue;
      const Index zi = e.zmap[static_cast<size_t>(i)];
      if (apos_[static_cast<size_t>(zi)] < 0) {
        apos_[static_cast<size_t>(zi)] = static_cast<Index>(active_.size());
        active_.push_back(zi);
      }
    }
  }
  const Index na = static_cast<Index>(active_.size());
  if (na == 0) {
    dz_ = -r_;
    return true;
  }
  if (na > in.sparse_above) {
    for (Index zi : active_) apos_[static_cast<size_t>(zi)] = -1;
    return sparse_correction(in, s);
  }
  auto gaa = gaa_.topLeftCorner(na, na);
  gaa.setZero();
  for (ElementSlot& e : slots_) {
    if ((e.kind != SlotKind::nonlinear && e.kind != SlotKind::speed_linear) || !e.active) continue;
    if (e.sparse) {
      for_each_jac_entry(e, [&](Index i, Index j, double value) {
        const Index ai = apos_[static_cast<size_t>(e.zmap[static_cast<size_t>(i)])];
        const Index aj = apos_[static_cast<size_t>(e.zmap[static_cast<size_t>(j)])];
        if (ai >= 0 && aj >= 0) gaa(ai, aj) += value;
      });
      continue;
    }
    const Index m = e.size();
    for (Index i = 0; i < m; ++i) {
      const Index ai = apos_[static_cast<size_t>(e.zmap[static_cast<size_t>(i)])];
      if (ai < 0) continue;
      for (Index j = 0; j < m; ++j) {
        const Index aj = apos_[static_cast<size_t>(e.zmap[static_cast<size_t>(j)])];
        if (aj >= 0) gaa(ai, aj) += e.jac(i, j);
      }
    }
  }
  auto taa = taa_.topLeftCorner(na, na);
  // T = I - (1-af) W_AA G_AA.
  for (Index i = 0; i < na; ++i)
    for (Index j = 0; j < na; ++j) {
      double sum = 0.0;
      for (Index k = 0; k < na; ++k) sum += wb(active_[static_cast<size_t>(i)], active_[static_cast<size_t>(k)]) * gaa(k, j);
      taa(i, j) = (i == j ? 1.0 : 0.0) - w * sum;
    }
  auto rhs = rhs_a_.head(na);
  for (Index i = 0; i < na; ++i) rhs[i] = -r_[active_[static_cast<size_t>(i)]];
  small_lu_.compute(taa);  // allocates only when the number of active DOFs changes
  dza_ = small_lu_.solve(rhs);
  auto u = u_.head(na);
  u.noalias() = gaa * dza_;
  dz_ = -r_;
  for (Index k = 0; k < na; ++k) dz_ += (w * u[k]) * wb.col(active_[static_cast<size_t>(k)]);
  for (Index zi : active_) apos_[static_cast<size_t>(zi)] = -1;
  return dz_.allFinite();
}

bool StepSolver::sparse_correction(const StepInput& in, const Factorization& s) {
  const double w = 1.0 - in.c.af;
  const auto& b = linear_.b_dofs();
  if (s.h != s_h_ || s.generation != s_generation_) {
    s_matrix_ = linear_.effective(s.cm, s.cc, s.ck);  // the matrix the factorisation holds
    s_h_ = s.h;
    s_generation_ = s.generation;
  }
  std::vector<Triplet>& t = tangent_triplets_;
  t.clear();
  for (ElementSlot& e : slots_) {
    if ((e.kind != SlotKind::nonlinear && e.kind != SlotKind::speed_linear) || !e.active) continue;
    append_jacobian(e, -w, t);
  }
  SparseMatrix gm(n_, n_);
  gm.setFromTriplets(t.begin(), t.end());
  tangent_lu_.compute(s_matrix_ + gm);
  if (tangent_lu_.info() != Eigen::Success) return false;
  br_.setZero(n_);
  for (Index i = 0; i < nb_; ++i) br_[b[static_cast<size_t>(i)]] = r_[i];
  rhs_full_.noalias() = -(s_matrix_ * br_);
  x_full_ = tangent_lu_.solve(rhs_full_);
  for (Index i = 0; i < nb_; ++i) dz_[i] = x_full_[b[static_cast<size_t>(i)]];
  return dz_.allFinite();
}

StepResult StepSolver::solve_condensed(const StepInput& in, const Factorization& s) {
  StepResult res;
  predict(in);
  const double w = 1.0 - in.c.af;
  const double cv = in.c.gamma / (in.c.beta * in.h);
  const auto& b = linear_.b_dofs();
  lc_qa_valid_ = false;
  const bool exact =
      !linear_.model_speed_dependent() || in.step.to.omega == linear_.omega_ref();
  for (int pass = 0; pass < in.max_passes; ++pass) {
    if (pass == 0 && uses_propagator(s)) {
      // S^-1 R_lin(qa) = u / cm + P [q_af - (ck/cm) u; v_af - (cc/cm) u; -f_F],
      // u = am a_n (Factorization::propagator).
      // Proportional damping: S^-1 R_lin(qa) = w / m' + P [q_af + beta v_af - (k'/m') w; -f_F],
      // w = alpha v_af + u.
      const auto& f = linear_.force_dofs();
      const Index nf = static_cast<Index>(f.size());
      const double af = in.c.af, am = in.c.am;
      const Index head = s.proportional ? n_ : 2 * n_;
      stack_.resize(head + nf);
      if (s.proportional) {
        const double mp = s.cm + s.cc * s.alpha, kp = s.ck + s.cc * s.beta;
        tmp_ = (1.0 - af) * vt_ + af * *in.v;               // v_af
        acc_ = s.alpha * tmp_ + am * *in.a;                 // w
        stack_.head(n_) = (1.0 - af) * qa_ + af * *in.q + s.beta * tmp_ - (kp / mp) * acc_;
        y_ = (1.0 / mp) * acc_;
      } else {
        stack_.segment(0, n_) = (1.0 - af) * qa_ + af * *in.q - (am * s.ck / s.cm) * *in.a;
        stack_.segment(n_, n_) = (1.0 - af) * vt_ + af * *in.v - (am * s.cc / s.cm) * *in.a;
        y_ = (am / s.cm) * *in.a;
      }
      for (Index j = 0; j < nf; ++j) {
        const Index gj = f[static_cast<size_t>(j)];
        stack_[head + j] = -((1.0 - af) * (*in.p)[gj] + af * (*in.f_committed)[gj]);
      }
      y_.noalias() += s.propagator * stack_;
      x_ = qa_;
      xl_ = qa_ - y_;
    } else {
      residual_linear(in, pass == 0 ? qa_ : x_, r_full_);
      if (pass == 0) x_ = qa_;
      s.solve(r_full_, y_);
      xl_ = x_ - y_;
    }
    if (nb_ > 0) {
      for (Index i = 0; i < nb_; ++i) zl_[i] = xl_[b[static_cast<size_t>(i)]];
      // Start: the linear solution plus the last forces (pass 0), else the current x.
      if (pass == 0) {
        z_ = zl_;
        if (in.g_guess)
          for (Index j = 0; j < nb_; ++j)
            if ((*in.g_guess)[j] != 0.0) z_ += (w * (*in.g_guess)[j]) * s.wb().col(j);
      } else {
        for (Index i = 0; i < nb_; ++i) z_[i] = x_[b[static_cast<size_t>(i)]];
      }
      bool converged = false;
      for (int it = 0;; ++it) {
        for (Index i = 0; i < nb_; ++i) {
          const Index gi = b[static_cast<size_t>(i)];
          vb_[i] = vt_[gi] + cv * (z_[i] - qa_[gi]);
        }
        const Status st = evaluate_b(in.step, z_, vb_, true, cv, g_, &res.message);
        if (st != Status::ok) {
          res.outcome = st == Status::fatal ? StepOutcome::fatal : StepOutcome::retry;
          return res;
        }
        r_ = z_ - zl_;
        for (Index j = 0; j < nb_; ++j)
          if (g_[j] != 0.0) r_ -= (w * g_[j]) * s.wb().col(j);
        if (weighted_max(r_, z_, in.q_ref) <= in.tolerance) {
          converged = true;
          break;
        }
        if (it >= in.max_iterations) break;
        if (!condensed_correction(in, s)) break;
        z_ += dz_;
        ++res.iterations;
        if (!z_.allFinite()) break;
      }
      if (!converged) {
        res.outcome = StepOutcome::no_convergence;
        res.message = "Newton did not converge in " + std::to_string(in.max_iterations) +
                      " iterations";
        return res;
      }
      xb_ = xl_;
      for (Index j = 0; j < nb_; ++j)
        if (g_[j] != 0.0) xb_ += (w * g_[j]) * s.w().col(j);
    } else {
      xb_ = xl_;
    }
    if (exact) {
      x_ = xb_;
      return res;
    }
    const bool done = pass > 0 && weighted_max(xb_ - x_, xb_, in.q_ref) <= in.tolerance;
    x_ = xb_;
    if (done) return res;
  }
  res.outcome = StepOutcome::no_convergence;
  res.message = "the speed-dependent stiffness correction did not converge";
  return res;
}

StepResult StepSolver::solve_full(const StepInput& in, Index dense_limit) {
  StepResult res;
  predict(in);
  const SchemeCoefficients& c = in.c;
  const double h = in.h;
  const double w = 1.0 - c.af;
  const double cv = c.gamma / (c.beta * h);
  const auto& b = linear_.b_dofs();
  SparseMatrix base = linear_.effective((1.0 - c.am) / (c.beta * h * h), w * cv, w);
  if (linear_.model_speed_dependent()) base = base + w * linear_.stiffness_defect(in.step.to.omega);
  const bool dense = linear_.size() <= dense_limit;
  x_ = *in.q + h * *in.v + (0.5 * h * h) * *in.a;
  for (int it = 0;; ++it) {
    velocity(in, x_, vel_);
    for (Index i = 0; i < nb_; ++i) {
      z_[i] = x_[b[static_cast<size_t>(i)]];
      vb_[i] = vel_[b[static_cast<size_t>(i)]];
    }
    const Status st = evaluate_b(in.step, z_, vb_, true, cv, g_, &res.message);
    if (st != Status::ok) {
      res.outcome = st == Status::fatal ? StepOutcome::fatal : StepOutcome::retry;
      return res;
    }
    residual_linear(in, x_, r_full_);
    for (Index i = 0; i < nb_; ++i) r_full_[b[static_cast<size_t>(i)]] -= w * g_[i];
    // Tangent S - (1-af) B G B^T, factorised afresh.
    std::vector<Triplet>& t = full_triplets_;
    t.clear();
    for (ElementSlot& e : slots_) {
      if (e.kind != SlotKind::nonlinear && e.kind != SlotKind::speed_linear) continue;
      if (!e.active) continue;
      if (!form_jacobian(e)) {
        res.outcome = StepOutcome::retry;
        res.message = e.element->describe() + ": non-finite Jacobian";
        return res;
      }
      append_jacobian(e, -w, t);
    }
    SparseMatrix gm(n_, n_);
    gm.setFromTriplets(t.begin(), t.end());
    const SparseMatrix tangent = base + gm;
    ++res.factorizations;
    if (dense) {
      // Reused storage: the reference path should cost its factorisations, not
      // the allocator's page faults.
      full_dense_ = tangent;
      full_lu_.compute(full_dense_);
      y_ = full_lu_.solve(r_full_);
    } else {
      Eigen::SparseLU<SparseMatrix> lu;
      lu.compute(tangent);
      if (lu.info() != Eigen::Success) {
        res.outcome = StepOutcome::no_convergence;
        res.message = "singular tangent";
        return res;
      }
      y_ = lu.solve(r_full_);
    }
    if (!y_.allFinite()) break;
    if (weighted_max(y_, x_, in.q_ref) <= in.tolerance) return res;
    if (it >= in.max_iterations) break;
    x_ -= y_;
    ++res.iterations;
  }
  res.outcome = StepOutcome::no_convergence;
  res.message = "full Newton did not converge in " + std::to_string(in.max_iterations) +
                " iterations";
  return res;
}

void StepSolver::linear_force_at_solution(const StepInput& in, const Factorization& s,
                                          Eigen::VectorXd& out) {
  const bool exact = !linear_.model_speed_dependent();
  if (exact && lc_qa_valid_ && s.force_derivative.size() > 0) {
    tmp_ = x_ - qa_;
    out = lc_qa_;
    out.noalias() += s.force_derivative * tmp_;
    return;
  }
  velocity(in, x_, vel_);
  linear_.constant_force(x_, vel_, in.step.to.omega, out);
}

const Eigen::VectorXd& StepSolver::residual_at_solution(const StepInput& in) {
  predict(in);
  const double w = 1.0 - in.c.af;
  const auto& b = linear_.b_dofs();
  residual_linear(in, x_, r_full_);
  for (Index i = 0; i < nb_; ++i) r_full_[b[static_cast<size_t>(i)]] -= w * g_[i];
  return r_full_;
}

}  // namespace rub::detail
