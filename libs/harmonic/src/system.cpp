// The condensed harmonic-balance residual and its Jacobians (see system.hpp).

#include "rub/harmonic/system.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "rub/elements/sparse_jacobian.hpp"
#include "rub/harmonic/solution.hpp"
#include "rub/model/error.hpp"

namespace rub {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

struct HarmonicSystem::Local {
  const Element* element = nullptr;
  const SparseJacobian* sparse = nullptr;  // non-null: Jacobians as triplets
  Index ne = 0;
  std::vector<Index> pos;   // position in N of each element dof
  std::vector<Index> pair;  // ne * ne: pair id of (i, j), row-major
  bool velocity = false;
  Eigen::VectorXd q, v, f;
  Eigen::MatrixXd dq, dv;                // dense Jacobians (sparse == nullptr)
  std::vector<Triplet> dq_t, dv_t;       // sparse Jacobians (capacity max_jacobian_entries())
  std::unique_ptr<History> initial, committed, trial;
};

int resolved_samples(const HarmonicOptions& options, const std::vector<const Element*>& elements) {
  bool smooth = true;
  for (const Element* e : elements)
    if (classify_element(*e) == ElementRole::nonlinear) smooth = smooth && e->traits().smooth;
  return options.resolved_samples(smooth);
}

HarmonicSystem::HarmonicSystem(const LinearModel& model, std::vector<const Element*> elements,
                               const HarmonicOptions& options)
    : model_(model),
      all_(std::move(elements)),
      structure_(model_, all_),
      nonlinear_(structure_.elements_with({ElementRole::nonlinear})),
      nl_(structure_.dofs_of({ElementRole::nonlinear})) {
  options.validate();
  h_ = options.harmonics;
  nu_ = options.nu;
  n_ = resolved_samples(options, nonlinear_);
  m_ = static_cast<Index>(nl_.size());

  aft_ = std::make_unique<Aft>(h_, n_);
  linear_ = std::make_unique<LinearPart>(structure_, nl_, h_, n_, nu_, options.receptance);

  std::map<std::pair<Index, Index>, Index> pair_index;
  for (const Element* e : nonlinear_) {
    auto local = std::make_unique<Local>();
    local->element = e;
    const auto dofs = e->dofs();
    local->ne = static_cast<Index>(dofs.size());
    const Traits t = e->traits();
    local->velocity = t.uses_velocity;
    for (Index d : dofs)
      local->pos.push_back(std::lower_bound(nl_.begin(), nl_.end(), d) - nl_.begin());
    for (Index i = 0; i < local->ne; ++i)
      for (Index j = 0; j < local->ne; ++j) {
        const auto key = std::make_pair(local->pos[static_cast<size_t>(i)],
                                        local->pos[static_cast<size_t>(j)]);
        auto it = pair_index.find(key);
        if (it == pair_index.end()) {
          it = pair_index.emplace(key, pairs_++).first;
          pair_rows_.push_back(key);
        }
        local->pair.push_back(it->second);
      }
    local->q.resize(local->ne);
    local->v.resize(local->ne);
    local->f.resize(local->ne);
    local->sparse = options.sparse_jacobians ? dynamic_cast<const SparseJacobian*>(e) : nullptr;
    if (local->sparse) {
      const auto cap = static_cast<size_t>(local->sparse->max_jacobian_entries());
      local->dq_t.reserve(cap);
      local->dv_t.reserve(cap);
    } else {
      local->dq.resize(local->ne, local->ne);
      local->dv.resize(local->ne, local->ne);
    }
    if (t.has_history) {
      local->initial = e->initial_history();
      RUB_DEMAND(local->initial != nullptr, "an element with has_history gave no history");
      local->committed = local->initial->clone();
      local->trial = local->initial->clone();
    }
    locals_.push_back(std::move(local));
  }

  const Index c = 2 * h_ + 1;
  qs_.resize(n_, m_);
  vs_.resize(n_, m_);
  fs_.setZero(n_, m_);
  fp_.resize(n_, m_);
  fm_.resize(n_, m_);
  fc_.resize(m_, c);
  fcw_.resize(m_, c);
  vc_.resize(m_, c);
  // Pair slots: every pair when they fit in kSlotDoubles samples, else a pool that
  // grows with the pairs in contact (allocating only when it grows).
  slot_of_.assign(static_cast<size_t>(pairs_), -1);
  used_pairs_.reserve(static_cast<size_t>(pairs_));
  grow_slots(std::min<Index>(pairs_, std::max<Index>(256, kSlotDoubles / n_)));
  // The active set and its Jacobian blocks: room for every non-linear DOF when
  // that is small, else grown on demand.
  active_.reserve(static_cast<size_t>(m_));
  active_pos_.assign(static_cast<size_t>(m_), -1);
  const Index a0 = (m_ * c) * (m_ * c) <= kSlotDoubles ? m_ : std::min<Index>(m_, 8);
  reserve_active(a0);
  jacobian_.reserve(a0, m_, h_);
  spec_.resize(static_cast<size_t>(n_ / 2 + 1));
  qk_.resize(m_);
  sq_.resize(m_);
  sl_.resize(m_);
}

HarmonicSystem::~HarmonicSystem() = default;

bool HarmonicSystem::prepare(double omega, bool derivatives) {
  if (!(omega > 0.0) || !std::isfinite(omega)) {
    message_ = "harmonic balance needs a rotor speed > 0 (omega = " + std::to_string(omega) + ")";
    return false;
  }
  if ((linear_->has_derivatives() || !derivatives) && linear_->omega() == omega) return true;
  const auto t0 = Clock::now();
  const bool ok = linear_->update(omega, derivatives);
  stats_.linear_s += seconds_since(t0);
  ++stats_.linear_updates;
  if (!ok) message_ = linear_->message();
  return ok;
}

void HarmonicSystem::sample_state(const Eigen::Ref<const Eigen::VectorXd>& x, double w) {
  const Eigen::Map<const Eigen::MatrixXd> xc(x.data(), m_, 2 * h_ + 1);
  aft_->inverse(xc, qs_);
  // Velocity coefficients: d/dt (a cos kwt + b sin kwt) = k w (b cos - a sin).
  vc_.col(0).setZero();
  for (int k = 1; k <= h_; ++k) {
    vc_.col(cosine_column(k)) = (k * w) * xc.col(sine_column(k));
    vc_.col(sine_column(k)) = (-k * w) * xc.col(cosine_column(k));
  }
  aft_->inverse(vc_, vs_);
}

void HarmonicSystem::grow_slots(Index capacity) {
  capacity = std::max<Index>(capacity, 1);
  jqs_.conservativeResize(n_, capacity);
  jvs_.conservativeResize(n_, capacity);
  slot_velocity_.resize(static_cast<size_t>(capacity), 0);
}

void HarmonicSystem::reserve_active(Index a) {
  const Index na = a * (2 * h_ + 1);
  if (jq_storage_.size() < static_cast<size_t>(na * na)) {
    jq_storage_.resize(static_cast<size_t>(na * na));
    jv_storage_.resize(static_cast<size_t>(na * na));
  }
  if (dfw_.size() < na) dfw_.resize(na);
  if (xa_.size() < na) xa_.resize(na);
}

inline void HarmonicSystem::add_sample(Index pair, int sample, double value, bool velocity) {
  if (value == 0.0) return;
  Index slot = slot_of_[static_cast<size_t>(pair)];
  if (slot < 0) {
    slot = static_cast<Index>(used_pairs_.size());
    if (slot >= jqs_.cols()) grow_slots(2 * jqs_.cols());
    used_pairs_.push_back(pair);
    slot_of_[static_cast<size_t>(pair)] = slot;
    jqs_.col(slot).setZero();
    jvs_.col(slot).setZero();
    slot_velocity_[static_cast<size_t>(slot)] = 0;
  }
  if (velocity) {
    jvs_(sample, slot) += value;
    slot_velocity_[static_cast<size_t>(slot)] = 1;
  } else {
    jqs_(sample, slot) += value;
  }
}

bool HarmonicSystem::sample_forces(double omega, bool jacobians, Eigen::MatrixXd* fs) {
  const double w = omega / nu_;
  const double dt = 2.0 * std::numbers::pi / (n_ * w);
  fs->setZero();
  if (jacobians) {
    for (Index p : used_pairs_) slot_of_[static_cast<size_t>(p)] = -1;
    used_pairs_.clear();
  }
  for (auto& lp : locals_) {
    Local& l = *lp;
    const bool history = l.committed != nullptr;
    const int passes = history ? 2 : 1;
    if (history) l.committed->assign(*l.initial);
    Eigen::Ref<Eigen::MatrixXd> dq(l.dq), dv(l.dv);
    for (int pass = 0; pass < passes; ++pass) {
      const bool last = pass == passes - 1;
      const bool want_j = jacobians && last;
      for (int s = 0; s < n_; ++s) {
        const double t = s * dt;
        const Instant to{t, omega * t, omega, 0.0};
        const Instant from = history ? Instant{t - dt, omega * (t - dt), omega, 0.0} : to;
        for (Index i = 0; i < l.ne; ++i) {
          l.q[i] = qs_(s, l.pos[static_cast<size_t>(i)]);
          l.v[i] = vs_(s, l.pos[static_cast<size_t>(i)]);
        }
        const Step step{from, to};
        const History* committed = history ? l.committed.get() : nullptr;
        History* trial = history ? l.trial.get() : nullptr;
        const bool want_v = want_j && l.velocity;
        const Status st =
            l.sparse ? l.sparse->evaluate_sparse(step, l.q, l.v, committed, l.f,
                                                 want_j ? &l.dq_t : nullptr,
                                                 want_v ? &l.dv_t : nullptr, trial)
                     : l.element->evaluate(step, l.q, l.v, committed, l.f, want_j ? &dq : nullptr,
                                           want_v ? &dv : nullptr, trial);
        if (st != Status::ok) {
          message_ = l.element->describe() + (st == Status::retry ? " asked to retry" : " failed") +
                     " at sample " + std::to_string(s) + " (omega = " + std::to_string(omega) +
                     " rad/s)";
          return false;
        }
        if (history) l.committed->assign(*l.trial);
        if (!last) continue;
        for (Index i = 0; i < l.ne; ++i) (*fs)(s, l.pos[static_cast<size_t>(i)]) += l.f[i];
        if (!want_j) continue;
        const Index* pair = l.pair.data();
        if (l.sparse) {
          for (const Triplet& e : l.dq_t) add_sample(pair[e.row() * l.ne + e.col()], s, e.value(), false);
          if (want_v)
            for (const Triplet& e : l.dv_t) add_sample(pair[e.row() * l.ne + e.col()], s, e.value(), true);
          continue;
        }
        for (Index j = 0; j < l.ne; ++j)
          for (Index i = 0; i < l.ne; ++i) {
            add_sample(pair[i * l.ne + j], s, l.dq(i, j), false);
            if (want_v) add_sample(pair[i * l.ne + j], s, l.dv(i, j), true);
          }
      }
    }
  }
  if (!fs->allFinite()) {
    message_ = "a non-linear element force is not finite (omega = " + std::to_string(omega) + ")";
    return false;
  }
  return true;
}

void HarmonicSystem::assemble_jacobians() {
  // The active DOFs: every row and column of a pair with a non-zero sample.
  for (Index p : used_pairs_) {
    const auto [row, col] = pair_rows_[static_cast<size_t>(p)];
    active_pos_[static_cast<size_t>(row)] = 0;
    active_pos_[static_cast<size_t>(col)] = 0;
  }
  active_.clear();
  for (Index i = 0; i < m_; ++i)
    if (active_pos_[static_cast<size_t>(i)] == 0) {
      active_pos_[static_cast<size_t>(i)] = static_cast<Index>(active_.size());
      active_.push_back(i);
    }
  const Index a = static_cast<Index>(active_.size()), na = a * (2 * h_ + 1);
  reserve_active(a);
  velocity_ = false;
  auto jq = Eigen::Map<Eigen::MatrixXd>(jq_storage_.data(), na, na);
  auto jv = Eigen::Map<Eigen::MatrixXd>(jv_storage_.data(), na, na);
  jq.setZero();
  for (size_t slot = 0; slot < used_pairs_.size(); ++slot)
    if (slot_velocity_[slot]) velocity_ = true;
  if (velocity_) jv.setZero();
  for (size_t slot = 0; slot < used_pairs_.size(); ++slot) {
    const auto [row, col] = pair_rows_[static_cast<size_t>(used_pairs_[slot])];
    const Index ra = active_pos_[static_cast<size_t>(row)], ca = active_pos_[static_cast<size_t>(col)];
    const Index sl = static_cast<Index>(slot);
    aft_->spectrum(jqs_.col(sl).data(), spec_.data());
    aft_->add_jacobian_block(spec_.data(), ra, ca, a, 1.0, jq);
    if (!slot_velocity_[slot]) continue;
    aft_->spectrum(jvs_.col(sl).data(), spec_.data());
    aft_->add_jacobian_block(spec_.data(), ra, ca, a, 1.0, jv);
  }
  for (Index i : active_) active_pos_[static_cast<size_t>(i)] = -1;
}

bool HarmonicSystem::evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double omega,
                              Eigen::Ref<Eigen::VectorXd> r, Eigen::Ref<Eigen::MatrixXd>* jacobian,
                              Eigen::Ref<Eigen::VectorXd>* dr_domega) {
  if (!evaluate_structured(x, omega, r, jacobian ? &jacobian_ : nullptr, dr_domega)) return false;
  if (jacobian) jacobian_.to_dense(*jacobian);
  return true;
}

bool HarmonicSystem::evaluate_structured(const Eigen::Ref<const Eigen::VectorXd>& x,
                                         double omega, Eigen::Ref<Eigen::VectorXd> r,
                                         HbJacobian* jacobian,
                                         Eigen::Ref<Eigen::VectorXd>* dr_domega) {
  RUB_ASSERT(x.size() == unknowns() && r.size() == unknowns());
  if (!prepare(omega, dr_domega != nullptr)) return false;
  ++stats_.residuals;
  if (jacobian) ++stats_.jacobians;
  const auto t0 = Clock::now();
  const double w = omega / nu_;
  const bool need_j = jacobian || dr_domega;
  sample_state(x, w);
  if (!sample_forces(omega, need_j, &fs_)) return false;
  aft_->forward(fs_, fc_);
  if (need_j) assemble_jacobians();
  if (dr_domega) {
    // Explicit speed dependence of the elements at fixed q, v samples.
    const double h = 1e-6 * std::max(omega, 1.0);
    if (!sample_forces(omega + h, false, &fp_) || !sample_forces(omega - h, false, &fm_))
      return false;
    fp_ -= fm_;
    fp_ *= 1.0 / (2.0 * h);
    aft_->forward(fp_, fcw_);
  }
  const Index m = m_, a = static_cast<Index>(active_.size()), na = a * (2 * h_ + 1);
  const auto jq = Eigen::Map<const Eigen::MatrixXd>(jq_storage_.data(), na, na);
  const auto jv = Eigen::Map<const Eigen::MatrixXd>(jv_storage_.data(), na, na);
  if (jacobian) {
    // Jn = Jq + Jv Nabla on the active unknowns: Nabla a_l = -l w b_l, Nabla b_l = l w a_l.
    Eigen::Map<Eigen::MatrixXd> jn = jacobian->reset(*linear_, h_, active_);
    jn = jq;
    if (velocity_)
      for (int l = 1; l <= h_; ++l) {
        const Index ca = cosine_column(l), cb = sine_column(l);
        jn.middleCols(ca * a, a) -= (l * w) * jv.middleCols(cb * a, a);
        jn.middleCols(cb * a, a) += (l * w) * jv.middleCols(ca * a, a);
      }
  }
  stats_.aft_s += seconds_since(t0);

  double load2 = 0.0;
  for (int k = 0; k <= h_; ++k) {
    const HarmonicBlock& blk = linear_->block(k);
    const Index ca = cosine_column(k), cb = sine_column(k);
    const Eigen::Map<const Eigen::MatrixXd> xc(x.data(), m, 2 * h_ + 1);
    if (k == 0) {
      qk_.real() = xc.col(0);
      qk_.imag().setZero();
    } else {
      qk_.real() = xc.col(ca);
      qk_.imag() = -xc.col(cb);
    }
    sl_.noalias() = blk.s * blk.qlin;
    sq_.noalias() = blk.s * qk_;
    sq_ -= sl_;
    load2 += sl_.squaredNorm();
    r.segment(ca * m, m) = sq_.real() - fc_.col(ca);
    if (k > 0) r.segment(cb * m, m) = -sq_.imag() - fc_.col(cb);
    if (dr_domega) {
      sq_.noalias() = blk.ds * qk_;
      sq_.noalias() -= blk.ds * blk.qlin;
      sq_.noalias() -= blk.s * blk.dqlin;
      dr_domega->segment(ca * m, m) = sq_.real() - fcw_.col(ca);
      if (k > 0) dr_domega->segment(cb * m, m) = -sq_.imag() - fcw_.col(cb);
    }
  }
  scale_ = std::sqrt(load2) + fc_.norm();
  if (dr_domega && velocity_) {
    // Velocity part of dF/dW: v = Nabla x scales with w = W / nu.
    auto xa = xa_.head(na);
    for (Index c = 0; c < 2 * h_ + 1; ++c)
      for (Index p = 0; p < a; ++p) xa[c * a + p] = vc_(active_[static_cast<size_t>(p)], c);
    auto dfw = dfw_.head(na);
    dfw.noalias() = jv * xa;
    for (Index c = 0; c < 2 * h_ + 1; ++c)
      for (Index p = 0; p < a; ++p)
        (*dr_domega)[c * m + active_[static_cast<size_t>(p)]] -= dfw[c * a + p] / omega;
  }
  if (!r.allFinite()) {
    message_ = "the harmonic-balance residual is not finite (omega = " + std::to_string(omega) + ")";
    return false;
  }
  return true;
}

bool HarmonicSystem::nonlinear_jacobians(const Eigen::Ref<const Eigen::VectorXd>& x,
                                         double omega, Eigen::MatrixXd* jq, Eigen::MatrixXd* jv) {
  if (!prepare(omega, false)) return false;
  sample_state(x, omega / nu_);
  if (!sample_forces(omega, true, &fs_)) return false;
  assemble_jacobians();
  const Index c = 2 * h_ + 1, dim = unknowns(), a = static_cast<Index>(active_.size());
  const auto jqa = Eigen::Map<const Eigen::MatrixXd>(jq_storage_.data(), a * c, a * c);
  const auto jva = Eigen::Map<const Eigen::MatrixXd>(jv_storage_.data(), a * c, a * c);
  jq->setZero(dim, dim);
  jv->setZero(dim, dim);
  for (Index ci = 0; ci < c; ++ci)
    for (Index p = 0; p < a; ++p)
      for (Index cj = 0; cj < c; ++cj)
        for (Index q = 0; q < a; ++q) {
          const Index row = ci * m_ + active_[static_cast<size_t>(p)];
          const Index col = cj * m_ + active_[static_cast<size_t>(q)];
          (*jq)(row, col) = jqa(ci * a + p, cj * a + q);
          if (velocity_) (*jv)(row, col) = jva(ci * a + p, cj * a + q);
        }
  return true;
}

Eigen::VectorXd HarmonicSystem::linear_start(double omega) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(unknowns());
  if (!prepare(omega, false)) return x;
  for (int k = 0; k <= h_; ++k) {
    const HarmonicBlock& blk = linear_->block(k);
    x.segment(cosine_column(k) * m_, m_) = blk.qlin.real();
    if (k > 0) x.segment(sine_column(k) * m_, m_) = -blk.qlin.imag();
  }
  return x;
}

Eigen::MatrixXd HarmonicSystem::full_coefficients(const Eigen::Ref<const Eigen::VectorXd>& x,
                                                  double omega) {
  const Index n = model_.size();
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(n, 2 * h_ + 1);
  if (!prepare(omega, false)) return out;
  if (m_ > 0) {
    sample_state(x, omega / nu_);
    if (!sample_forces(omega, false, &fs_)) fs_.setZero();
    aft_->forward(fs_, fc_);
  }
  Eigen::MatrixXcd f(m_, h_ + 1), q;
  for (int k = 0; k <= h_; ++k) {
    f.col(k).real() = fc_.col(cosine_column(k));
    if (k > 0)
      f.col(k).imag() = -fc_.col(sine_column(k));
    else
      f.col(k).imag().setZero();
  }
  linear_->full_response(f, &q);
  for (int k = 0; k <= h_; ++k) {
    out.col(cosine_column(k)) = q.col(k).real();
    if (k > 0) out.col(sine_column(k)) = -q.col(k).imag();
  }
  return out;
}

}  // namespace rub
