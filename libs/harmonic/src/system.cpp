// The condensed harmonic-balance residual and its Jacobians (see system.hpp).

#include "rub/harmonic/system.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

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
  Index ne = 0;
  std::vector<Index> pos;   // position in N of each element dof
  std::vector<Index> pair;  // ne * ne: pair column of (i, j), row-major
  bool velocity = false;
  Eigen::VectorXd q, v, f;
  Eigen::MatrixXd dq, dv;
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
  linear_ = std::make_unique<LinearPart>(structure_, nl_, h_, n_, nu_);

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
          pair_velocity_.push_back(false);
        }
        local->pair.push_back(it->second);
        if (local->velocity) pair_velocity_[static_cast<size_t>(it->second)] = true;
      }
    local->q.resize(local->ne);
    local->v.resize(local->ne);
    local->f.resize(local->ne);
    local->dq.resize(local->ne, local->ne);
    local->dv.resize(local->ne, local->ne);
    if (t.has_history) {
      local->initial = e->initial_history();
      RUB_DEMAND(local->initial != nullptr, "an element with has_history gave no history");
      local->committed = local->initial->clone();
      local->trial = local->initial->clone();
    }
    locals_.push_back(std::move(local));
  }

  const Index c = 2 * h_ + 1, dim = unknowns();
  qs_.resize(n_, m_);
  vs_.resize(n_, m_);
  fs_.setZero(n_, m_);
  fp_.resize(n_, m_);
  fm_.resize(n_, m_);
  fc_.resize(m_, c);
  fcw_.resize(m_, c);
  vc_.resize(m_, c);
  jqs_.resize(n_, pairs_);
  jvs_.resize(n_, pairs_);
  jq_.resize(dim, dim);
  jv_.resize(dim, dim);
  dfw_.resize(dim);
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

bool HarmonicSystem::sample_forces(double omega, bool jacobians, Eigen::MatrixXd* fs) {
  const double w = omega / nu_;
  const double dt = 2.0 * std::numbers::pi / (n_ * w);
  fs->setZero();
  if (jacobians) {
    jqs_.setZero();
    jvs_.setZero();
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
        const Status st =
            l.element->evaluate(Step{from, to}, l.q, l.v, history ? l.committed.get() : nullptr,
                                l.f, want_j ? &dq : nullptr, want_j && l.velocity ? &dv : nullptr,
                                history ? l.trial.get() : nullptr);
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
        for (Index i = 0; i < l.ne; ++i)
          for (Index j = 0; j < l.ne; ++j) {
            const Index p = l.pair[static_cast<size_t>(i * l.ne + j)];
            jqs_(s, p) += l.dq(i, j);
            if (l.velocity) jvs_(s, p) += l.dv(i, j);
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

void HarmonicSystem::assemble_jacobians(double) {
  jq_.setZero();
  jv_.setZero();
  for (Index p = 0; p < pairs_; ++p) {
    const auto [row, col] = pair_rows_[static_cast<size_t>(p)];
    aft_->spectrum(jqs_.col(p).data(), spec_.data());
    aft_->add_jacobian_block(spec_.data(), row, col, m_, 1.0, jq_);
    if (!pair_velocity_[static_cast<size_t>(p)]) continue;
    aft_->spectrum(jvs_.col(p).data(), spec_.data());
    aft_->add_jacobian_block(spec_.data(), row, col, m_, 1.0, jv_);
  }
}

bool HarmonicSystem::evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double omega,
                              Eigen::Ref<Eigen::VectorXd> r, Eigen::Ref<Eigen::MatrixXd>* jacobian,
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
  if (need_j) assemble_jacobians(w);
  if (dr_domega) {
    // Explicit speed dependence of the elements at fixed q, v samples.
    const double h = 1e-6 * std::max(omega, 1.0);
    if (!sample_forces(omega + h, false, &fp_) || !sample_forces(omega - h, false, &fm_))
      return false;
    fp_ -= fm_;
    fp_ *= 1.0 / (2.0 * h);
    aft_->forward(fp_, fcw_);
  }
  stats_.aft_s += seconds_since(t0);

  const Index m = m_;
  double load2 = 0.0;
  if (jacobian) jacobian->setZero();  // off-diagonal harmonic blocks of S are zero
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
    if (jacobian) {
      Eigen::Ref<Eigen::MatrixXd>& j = *jacobian;
      if (k == 0) {
        j.block(0, 0, m, m) = blk.s.real();
      } else {
        j.block(ca * m, ca * m, m, m) = blk.s.real();
        j.block(ca * m, cb * m, m, m) = blk.s.imag();
        j.block(cb * m, ca * m, m, m) = -blk.s.imag();
        j.block(cb * m, cb * m, m, m) = blk.s.real();
      }
    }
    if (dr_domega) {
      sq_.noalias() = blk.ds * qk_;
      sq_.noalias() -= blk.ds * blk.qlin;
      sq_.noalias() -= blk.s * blk.dqlin;
      dr_domega->segment(ca * m, m) = sq_.real() - fcw_.col(ca);
      if (k > 0) dr_domega->segment(cb * m, m) = -sq_.imag() - fcw_.col(cb);
    }
  }
  scale_ = std::sqrt(load2) + fc_.norm();
  if (jacobian) {
    Eigen::Ref<Eigen::MatrixXd>& j = *jacobian;
    j -= jq_;
    // J_nl = Jq + Jv Nabla: Nabla a_l = -l w b_l, Nabla b_l = l w a_l.
    for (int l = 1; l <= h_; ++l) {
      const Index ca = cosine_column(l), cb = sine_column(l);
      j.middleCols(ca * m, m) += (l * w) * jv_.middleCols(cb * m, m);
      j.middleCols(cb * m, m) -= (l * w) * jv_.middleCols(ca * m, m);
    }
  }
  if (dr_domega) {
    // Velocity part of dF/dW: v = Nabla x scales with w = W / nu.
    const Eigen::Map<const Eigen::VectorXd> xv(vc_.data(), vc_.size());
    dfw_.noalias() = jv_ * xv;
    *dr_domega -= dfw_ / omega;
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
  assemble_jacobians(omega / nu_);
  *jq = jq_;
  *jv = jv_;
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
  Eigen::VectorXcd f(m_), q(n);
  for (int k = 0; k <= h_; ++k) {
    const HarmonicBlock& blk = linear_->block(k);
    f.real() = fc_.col(cosine_column(k));
    if (k > 0)
      f.imag() = -fc_.col(sine_column(k));
    else
      f.imag().setZero();
    q = blk.z;
    if (m_ > 0) q += blk.x * f;
    out.col(cosine_column(k)) = q.real();
    if (k > 0) out.col(sine_column(k)) = -q.imag();
  }
  return out;
}

}  // namespace rub
