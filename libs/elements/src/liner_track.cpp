#include "rub/elements/liner_track.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>

#include "element_support.hpp"

namespace rub {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// A fresh state version: unique across the process, so that equal ids mean equal contents.
std::uint64_t next_id() {
  static std::atomic<std::uint64_t> counter{0};
  return counter.fetch_add(1, std::memory_order_relaxed) + 1;
}

double wrap_positive(double x) {
  double y = std::fmod(x, kTwoPi);
  if (y < 0.0) y += kTwoPi;
  if (y >= kTwoPi) y = 0.0;
  return y;
}

bool in_contact(LinerRegime r) { return r == LinerRegime::cutting || r == LinerRegime::casing; }

// clamp((progress - 1 + width)/width, 0, 1): the ramp over the last `width` of a
// cell, and its derivative in phi (rate = d progress / d phi) in *slope.
double end_ramp(double progress, double width, double rate, double* slope) {
  const double t = (progress - 1.0 + width) / width;
  *slope = (t > 0.0 && t < 1.0) ? rate / width : 0.0;
  return std::clamp(t, 0.0, 1.0);
}

const CutLaw& hard_liner() {
  static const CutLaw hard{};
  return hard;
}

}  // namespace

// ---------------------------------------------------------------- state

void LinerTrackState::save(std::vector<double>* out) const {
  out->insert(out->end(), wear_.begin(), wear_.end());
  out->push_back(volume_);
  for (const LinerCursor& c : cursors_) {
    out->push_back(c.cell);
    out->push_back(c.xi);
    out->push_back(c.depth);
    out->push_back(c.pending);
    out->push_back(c.incursion);
    out->push_back(static_cast<double>(c.regime));
  }
}

std::size_t LinerTrackState::saved_size() const { return wear_.size() + 1 + 6 * cursors_.size(); }

void LinerTrackState::load(std::span<const double> in, std::size_t* used) {
  RUB_DEMAND(in.size() >= saved_size(), "a liner track checkpoint of the wrong size");
  std::size_t k = 0;
  for (double& w : wear_) w = in[k++];
  volume_ = in[k++];
  for (LinerCursor& c : cursors_) {
    c.cell = static_cast<int>(in[k++]);
    c.xi = in[k++];
    c.depth = in[k++];
    c.pending = in[k++];
    c.incursion = in[k++];
    c.regime = static_cast<LinerRegime>(static_cast<int>(in[k++]));
  }
  *used = k;
  id_ = next_id();
  parent_ = 0;
  changed_.clear();
}

void LinerTrackState::set_wear(std::span<const double> wear) {
  RUB_DEMAND(wear.size() == wear_.size(), "a wear profile of the wrong size");
  std::copy(wear.begin(), wear.end(), wear_.begin());
  for (LinerCursor& c : cursors_) c = LinerCursor{};
  id_ = next_id();
  parent_ = 0;
  changed_.clear();
}

// ---------------------------------------------------------------- track

LinerTrack::LinerTrack(LinerTrackParams p) : p_(std::move(p)) {
  const std::string type = "liner";
  const std::string& w = p_.where;
  if (p_.blades < 1) detail::bad_param(w, type, "blades", p_.blades, "must be >= 1");
  if (p_.cells < 2 * p_.blades)
    detail::bad_param(w, type, "cells", p_.cells,
                      "must be >= 2 per blade (" + std::to_string(2 * p_.blades) + ")");
  detail::require_non_negative(w, type, "depth", p_.depth);
  detail::require_positive(w, type, "radius", p_.radius);
  detail::require_positive(w, type, "width", p_.width);
  detail::require_non_negative(w, type, "density", p_.density);
  detail::require_non_negative(w, type, "friction_wear", p_.friction_wear);
  detail::require_non_negative(w, type, "friction_casing", p_.friction_casing);
  detail::require_non_negative(w, type, "tip_wear_ratio", p_.tip_wear_ratio);
  if (!(p_.smoothing_linear > 0.0 && p_.smoothing_linear <= 1.0))
    detail::bad_param(w, type, "smoothing_linear", p_.smoothing_linear, "must be in (0, 1]");
  if (!(p_.smoothing_cubic > 0.0 && p_.smoothing_cubic <= 1.0))
    detail::bad_param(w, type, "smoothing_cubic", p_.smoothing_cubic, "must be in (0, 1]");
  if (p_.consumed_depth < 0.0) p_.consumed_depth = 1e-9 * p_.depth;
  detail::require_finite(w, type, "consumed_depth", p_.consumed_depth);
  dphi_ = kTwoPi / p_.cells;
  d_tol_ = p_.consumed_depth;
}

LinerTrackState LinerTrack::initial_state() const {
  LinerTrackState s;
  s.wear_.assign(static_cast<std::size_t>(p_.cells), 0.0);
  s.cursors_.assign(static_cast<std::size_t>(p_.blades), LinerCursor{});
  s.changed_.reserve(static_cast<std::size_t>(2 * p_.blades + 2));
  s.id_ = next_id();
  return s;
}

void LinerTrack::begin_trial(const LinerTrackState& committed, LinerTrackState* trial) const {
  RUB_DEMAND(trial != &committed, "a liner trial state must differ from the committed one");
  LinerTrackState& t = *trial;
  const LinerTrackState& c = committed;
  if (t.wear_.size() != c.wear_.size() || t.cursors_.size() != c.cursors_.size()) {
    t = c;  // an unrelated state of another size: the one copy that allocates
  } else if (t.id_ == c.id_) {
    // identical contents already
  } else if (t.id_ == c.parent_) {
    for (int k : c.changed_)
      t.wear_[static_cast<std::size_t>(k)] = c.wear_[static_cast<std::size_t>(k)];
  } else if (t.parent_ == c.id_) {
    for (int k : t.changed_)
      t.wear_[static_cast<std::size_t>(k)] = c.wear_[static_cast<std::size_t>(k)];
  } else {
    std::copy(c.wear_.begin(), c.wear_.end(), t.wear_.begin());
  }
  std::copy(c.cursors_.begin(), c.cursors_.end(), t.cursors_.begin());
  t.volume_ = c.volume_;
  t.changed_.clear();
  if (t.changed_.capacity() < static_cast<std::size_t>(2 * p_.blades + 2))
    t.changed_.reserve(static_cast<std::size_t>(2 * p_.blades + 2));
  t.parent_ = c.id_;
  t.id_ = next_id();
}

LinerTrack::Surface LinerTrack::surface_at(double phi, double omega,
                                           std::span<const double> wear) const {
  Surface s{};
  const int n_c = p_.cells;
  const double u = wrap_positive(phi) / dphi_;
  s.cell = std::min(static_cast<int>(std::floor(u)), n_c - 1);
  s.xi = std::clamp(u - s.cell, 0.0, 1.0);
  const int dir = omega >= 0.0 ? 1 : -1;
  s.next = (s.cell + dir + n_c) % n_c;
  const double progress = dir > 0 ? s.xi : 1.0 - s.xi;
  s.progress_rate = dir / dphi_;
  const double wj = wear[static_cast<std::size_t>(s.cell)];
  const double wn = wear[static_cast<std::size_t>(s.next)];
  // Linear smoothing of the last cell.
  double lambda_phi = 0.0;
  const double lambda = end_ramp(progress, p_.smoothing_linear, s.progress_rate, &lambda_phi);
  s.w = wj + lambda * (wn - wj);
  s.w_phi = lambda_phi * (wn - wj);
  // Cubic smoothing of the consumed-liner friction.
  const double chi_j = p_.depth - wj > d_tol_ ? 1.0 : 0.0;
  const double chi_n = p_.depth - wn > d_tol_ ? 1.0 : 0.0;
  double z_phi = 0.0;
  const double z = end_ramp(progress, p_.smoothing_cubic, s.progress_rate, &z_phi);
  const double S = z * z * (3.0 - 2.0 * z), S_phi = 6.0 * z * (1.0 - z) * z_phi;
  s.chi = chi_j + (chi_n - chi_j) * S;
  s.chi_phi = (chi_n - chi_j) * S_phi;
  return s;
}

double LinerTrack::portion_cut(double z_a, double z_b, double length, double w) const {
  const double d = p_.depth - w;
  const double ga = z_a - w, gb = z_b - w;
  const double lo = std::min(ga, gb), hi = std::max(ga, gb);
  if (hi <= 0.0 || d <= 0.0 || length <= 0.0) return 0.0;
  if (lo >= d) return d * length;
  const double span = hi - lo;
  if (!(span > 0.0)) return std::clamp(lo, 0.0, d) * length;
  double mean = 0.0;
  const double a0 = std::max(lo, 0.0), b0 = std::min(hi, d);
  if (b0 > a0) mean += (b0 - a0) / span * 0.5 * (a0 + b0);
  if (hi > d) mean += (hi - std::max(lo, d)) / span * d;
  return mean * length;
}

Status LinerTrack::raw_depth(double ez, double w, const RadialLaw& law,
                             const BladeLawState& state, double omega, double* z) const {
  if (p_.wipeout_only) {
    *z = ez;
    return Status::ok;
  }
  LoadBalance b;
  const Status st = solve_load_balance(law, state, omega, p_.cut, ez - w, p_.depth - w, &b);
  *z = ez - b.compression;
  return st;
}

Status LinerTrack::evaluate_point(int blade, double e_free, double phi, double omega,
                                  const RadialLaw& law, const BladeLawState& law_committed,
                                  const LinerTrackState& committed, LinerPointResult* out,
                                  LinerTrackState* trial, BladeLawState* law_trial) const {
  RUB_ASSERT(blade >= 0 && blade < p_.blades);
  LinerPointResult& r = *out;
  r = LinerPointResult{};
  if (!std::isfinite(e_free) || !std::isfinite(phi)) return Status::retry;
  const std::span<const double> wear = committed.wear_;
  const Surface s = surface_at(phi, omega, wear);
  const double ez = e_free - law_committed.tip_wear;  // past the original surface, worn tip
  const double d0 = p_.depth;
  const CutLaw& cut = p_.frozen ? hard_liner() : p_.cut;
  r.surface = s.w;

  // Force side, against the smoothed surface.
  LoadBalance b;
  if (p_.wipeout_only) {
    const double E = ez - s.w, d = d0 - s.w;
    b.regime = E <= 0.0 ? LinerRegime::open : (E >= d ? LinerRegime::casing : LinerRegime::cutting);
    b.cut = std::clamp(E, 0.0, d);
    b.cut_E = (E > 0.0 && E < d) ? 1.0 : 0.0;
    b.cut_d = E >= d ? 1.0 : 0.0;
  } else {
    const Status st = solve_load_balance(law, law_committed, omega, cut, ez - s.w, d0 - s.w, &b);
    if (st != Status::ok) return st;
  }
  const double mu_w = p_.friction_wear, mu_c = p_.friction_casing;
  r.regime = b.regime;
  r.compression = b.compression;
  r.load = b.load;
  r.load_e = b.load_E;
  r.load_phi = -(b.load_E + b.load_d) * s.w_phi;
  r.cut = b.cut;
  r.cut_e = b.cut_E;
  r.cut_phi = -(b.cut_E + b.cut_d) * s.w_phi;
  r.erosion_load = s.chi * b.erosion_load;
  const double erosion_e = s.chi * b.erosion_E;
  const double erosion_phi =
      -s.chi * (b.erosion_E + b.erosion_d) * s.w_phi + s.chi_phi * b.erosion_load;
  r.friction_load = mu_c * r.load + (mu_w - mu_c) * r.erosion_load;
  r.friction_e = mu_c * r.load_e + (mu_w - mu_c) * erosion_e;
  r.friction_phi = mu_c * r.load_phi + (mu_w - mu_c) * erosion_phi;

  // Wear side: the tip depth from the solve against the raw end cell.
  const double wj = wear[static_cast<std::size_t>(s.cell)];
  LoadBalance raw = b;
  if (!p_.wipeout_only && s.w != wj) {
    const Status st = solve_load_balance(law, law_committed, omega, cut, ez - wj, d0 - wj, &raw);
    if (st != Status::ok) return st;
  }
  const double z1 = p_.wipeout_only ? ez : ez - raw.compression;
  r.tip_depth = z1;
  if (p_.frozen) {
    if (trial && law_trial) {
      *law_trial = b.regime == LinerRegime::open ? law_committed
                                                 : law.advance(b.compression, omega, law_committed);
    }
    return Status::ok;
  }

  const LinerCursor& c = committed.cursors_[static_cast<std::size_t>(blade)];
  LinerCursor next{s.cell, s.xi, z1, 0.0, ez, p_.wipeout_only ? b.regime : raw.regime};
  // Cells committed this step (at most one in contact; see the skip rule).
  int commit_cell = -1;
  double commit_cut = 0.0;
  if (c.cell >= 0) {
    const int n_c = p_.cells;
    int dk = ((s.cell - c.cell) % n_c + n_c) % n_c;
    if (2 * dk >= n_c) dk -= n_c;
    const double u0 = c.xi, u1 = dk + s.xi;
    const double length = std::abs(u1 - u0);
    double pending = c.pending;
    if (length > 0.0) {
      const int dir = u1 > u0 ? 1 : -1;
      const bool far = std::abs(dk) >= 2;
      if (far && std::max(c.depth, z1) <= 0.0) {
        // Out of reach of every cell all along: leave the cell, nothing cut.
      } else {
        int offset = 0;
        double ua = u0;
        // Each portion's depths against its own cell: the cursor's at u0, z1 at u1, and
        // at a cell edge a solve at the interpolated incursion.
        const auto depth_at = [&](double u, double w, double* z) {
          if (u == u0) return *z = c.depth, Status::ok;
          if (u == u1) return *z = z1, Status::ok;
          const double e = c.incursion + (ez - c.incursion) * (u - u0) / (u1 - u0);
          return raw_depth(e, w, law, law_committed, omega, z);
        };
        while (true) {
          const double ub = dir > 0 ? std::min(u1, offset + 1.0) : std::max(u1, double(offset));
          const int m = ((c.cell + offset) % n_c + n_c) % n_c;
          const double wm = wear[static_cast<std::size_t>(m)];
          double za = 0.0, zb = 0.0;
          if (Status st = depth_at(ua, wm, &za); st != Status::ok) return st;
          if (Status st = depth_at(ub, wm, &zb); st != Status::ok) return st;
          const double a = portion_cut(za, zb, std::abs(ub - ua), wm);
          if (far && a > 0.0) return Status::retry;  // a cell skipped by a point in contact
          if (offset == 0)
            pending += a;
          else
            next.pending += a;
          if (ub == u1) break;
          offset += dir;
          ua = ub;
        }
      }
    }
    if (dk != 0) {
      commit_cell = c.cell;
      commit_cut = pending;
    } else {
      next.pending = pending;
    }
  }
  // Tip wear: a peak of the interference with the casing.
  double tip_wear = law_committed.tip_wear;
  if (p_.tip_wear_ratio > 0.0 && next.regime == LinerRegime::casing)
    tip_wear = std::max(tip_wear, p_.tip_wear_ratio * (e_free - d0));

  if (commit_cell >= 0 && commit_cut > 0.0) {
    const double w_old = trial ? trial->wear_[static_cast<std::size_t>(commit_cell)]
                               : wear[static_cast<std::size_t>(commit_cell)];
    const double w_new = std::min(d0, w_old + commit_cut);
    r.removed = cell_volume(w_new - w_old);
    if (trial) {
      trial->wear_[static_cast<std::size_t>(commit_cell)] = w_new;
      trial->volume_ += r.removed;
      trial->changed_.push_back(commit_cell);
    }
  }
  if (trial) {
    trial->cursors_[static_cast<std::size_t>(blade)] = next;
    RUB_DEMAND(law_trial != nullptr, "a liner trial needs the blade law's trial state");
    *law_trial = (p_.wipeout_only || b.regime == LinerRegime::open)
                     ? law_committed
                     : law.advance(b.compression, omega, law_committed);
    law_trial->tip_wear = tip_wear;
  }
  return Status::ok;
}

double LinerTrack::step_hint(const LinerTrackState& committed, double omega) const {
  if (p_.frozen || omega == 0.0) return std::numeric_limits<double>::infinity();
  for (const LinerCursor& c : committed.cursors_)
    if (c.cell >= 0 && in_contact(c.regime)) return dphi_ / std::abs(omega);
  return std::numeric_limits<double>::infinity();
}

double LinerTrack::step_hint(const LinerTrackState& committed, int blade, double omega) const {
  const LinerCursor& c = committed.cursors_[static_cast<std::size_t>(blade)];
  if (p_.frozen || omega == 0.0 || c.cell < 0 || !in_contact(c.regime))
    return std::numeric_limits<double>::infinity();
  return dphi_ / std::abs(omega);
}

void LinerTrack::wear_map(const LinerTrackState& state, std::span<double> out) const {
  RUB_DEMAND(out.size() == state.wear_.size());
  std::copy(state.wear_.begin(), state.wear_.end(), out.begin());
  for (const LinerCursor& c : state.cursors_)
    if (c.cell >= 0) {
      double& w = out[static_cast<std::size_t>(c.cell)];
      w = std::min(p_.depth, w + c.pending);
    }
}

double LinerTrack::removed_volume(const LinerTrackState& state) const {
  double v = state.volume_;
  for (const LinerCursor& c : state.cursors_)
    if (c.cell >= 0)
      v += cell_volume(
          std::min(c.pending, p_.depth - state.wear_[static_cast<std::size_t>(c.cell)]));
  return v;
}

}  // namespace rub
