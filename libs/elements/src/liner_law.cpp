#include "rub/elements/liner_law.hpp"

#include <algorithm>
#include <cmath>

#include "element_support.hpp"

namespace rub {

std::unique_ptr<History> LinerLawHistory::clone() const {
  return std::make_unique<LinerLawHistory>(*this);
}

void LinerLawHistory::assign(const History& other) {
  const auto& o = dynamic_cast<const LinerLawHistory&>(other);
  RUB_DEMAND(o.points.size() == points.size() && o.tracks.size() == tracks.size());
  std::copy(o.points.begin(), o.points.end(), points.begin());
  for (std::size_t i = 0; i < tracks.size(); ++i) tracks[i] = o.tracks[i];
}

void LinerLawHistory::save(std::vector<double>* out) const {
  for (const BladeLawState& s : points) {
    out->push_back(s.plastic);
    out->push_back(s.peak);
    out->push_back(s.tip_wear);
  }
  for (const LinerTrackState& t : tracks) t.save(out);
}

void LinerLawHistory::load(std::span<const double> in) {
  std::size_t k = 0;
  RUB_DEMAND(in.size() >= 3 * points.size(), "a liner law checkpoint of the wrong size");
  for (BladeLawState& s : points) {
    s.plastic = in[k++];
    s.peak = in[k++];
    s.tip_wear = in[k++];
  }
  for (LinerTrackState& t : tracks) {
    std::size_t used = 0;
    t.load(in.subspan(k), &used);
    k += used;
  }
  RUB_DEMAND(k == in.size(), "a liner law checkpoint of the wrong size");
}

LinerLaw::LinerLaw(LinerLawParams p) : p_(std::move(p)), blade_(p_.blade) {
  const std::string type = "liner law";
  RUB_DEMAND(blade_ != nullptr, "a liner law needs a blade law");
  detail::require_non_negative(p_.where, type, "friction", p_.friction);
  if (!p_.tracks.empty() && p_.tracks.size() != static_cast<std::size_t>(p_.points))
    throw InputError(detail::describe_element(p_.where, type) +
                     ": needs one liner track per "
                     "contact point (" +
                     std::to_string(p_.points) + ")");
  for (LinerTrackParams t : p_.tracks) {
    t.blades = p_.blades;
    tracks_.emplace_back(std::move(t));
    require_unique_balance(*blade_, tracks_.back().params().cut, p_.where);
  }
  for (const WipeoutParams& w : p_.wipeout) wipeout_.emplace_back(w);
  RUB_DEMAND(wipeout_.empty() || wipeout_.size() == tracks_.size(), "one wipeout per liner track");
  for (std::size_t i = 0; i < p_.initial_wear.size(); ++i) {
    const auto& w = p_.initial_wear[i];
    if (w.empty()) continue;
    RUB_DEMAND(i < tracks_.size() && w.size() == static_cast<std::size_t>(tracks_[i].cells()),
               "an initial wear map of the wrong size");
  }
  RUB_DEMAND(p_.initial_blade.empty() ||
                 p_.initial_blade.size() == static_cast<std::size_t>(p_.blades * p_.points),
             "an initial blade-law history of the wrong size");
}

std::unique_ptr<History> LinerLaw::initial_history(int blades, int points) const {
  if (blades != p_.blades || points != p_.points)
    throw InputError(detail::describe_element(p_.where, "liner law") + ": built for " +
                     std::to_string(p_.blades) + " blades x " + std::to_string(p_.points) +
                     " points, used on " + std::to_string(blades) + " x " + std::to_string(points));
  auto h = std::make_unique<LinerLawHistory>();
  h->points.assign(static_cast<std::size_t>(blades * points), BladeLawState{});
  if (p_.initial_blade.size() == h->points.size()) h->points = p_.initial_blade;
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    h->tracks.push_back(tracks_[i].initial_state());
    if (i < p_.initial_wear.size() && !p_.initial_wear[i].empty())
      h->tracks.back().set_wear(p_.initial_wear[i]);
  }
  return h;
}

void LinerLaw::begin_trial(const History& committed, History* trial) const {
  const auto& c = static_cast<const LinerLawHistory&>(committed);
  auto& t = static_cast<LinerLawHistory&>(*trial);
  std::copy(c.points.begin(), c.points.end(), t.points.begin());
  for (std::size_t i = 0; i < tracks_.size(); ++i)
    tracks_[i].begin_trial(c.tracks[i], &t.tracks[i]);
}

Status LinerLaw::evaluate(const Step& step, const TipKinematics& in, const History* committed,
                          History* trial, TipLoad* out) const {
  RUB_DEMAND(committed != nullptr, "the liner law needs its committed history");
  const auto& c = static_cast<const LinerLawHistory&>(*committed);
  auto* t = static_cast<LinerLawHistory*>(trial);
  const std::size_t i = static_cast<std::size_t>(in.point);
  const BladeLawState& state = c.points[i];
  const double omega = step.to.omega;
  TipLoad& o = *out;
  o = TipLoad{};
  if (tracks_.empty()) {
    double k = 0.0;
    const double e = in.incursion - state.tip_wear;
    o.load = blade_->load(e, omega, state, &k);
    o.dload_dE = k;
    o.friction = p_.friction * o.load;
    o.dfriction_dE = p_.friction * k;
    o.contact = o.load > 0.0;
    if (t) t->points[i] = o.load > 0.0 ? blade_->advance(e, omega, state) : state;
    return std::isfinite(o.load) ? Status::ok : Status::retry;
  }
  const std::size_t p = static_cast<std::size_t>(in.track);
  LinerPointResult r;
  const Status st = tracks_[p].evaluate_point(in.blade, in.incursion, in.angle, omega, *blade_,
                                              state, c.tracks[p], &r, t ? &t->tracks[p] : nullptr,
                                              t ? &t->points[i] : nullptr);
  if (st != Status::ok) return st;
  o.load = r.load;
  o.friction = r.friction_load;
  o.cut = r.cut;
  o.dload_dE = r.load_e, o.dload_dphi = r.load_phi;
  o.dfriction_dE = r.friction_e, o.dfriction_dphi = r.friction_phi;
  o.dcut_dE = r.cut_e, o.dcut_dphi = r.cut_phi;
  o.contact = r.load > 0.0 || r.cut > 0.0;
  // A frozen liner removes nothing, so it has no wipeout (PHYSICS.md 11(g)).
  if (!wipeout_.empty() && wipeout_[p].active() && r.cut > 0.0 && !tracks_[p].params().frozen) {
    WipeoutForce f;
    const Status ws = wipeout_[p].force(r.cut, omega * in.radius, &f);
    if (ws != Status::ok) return ws;
    o.wipeout_t = f.t, o.wipeout_a = f.a;
    o.dwipeout_t_dE = f.t_delta * r.cut_e, o.dwipeout_t_dphi = f.t_delta * r.cut_phi;
    o.dwipeout_a_dE = f.a_delta * r.cut_e, o.dwipeout_a_dphi = f.a_delta * r.cut_phi;
  }
  return Status::ok;
}

double LinerLaw::step_hint(const Step& step, const TipKinematics& in,
                           const History* committed) const {
  if (tracks_.empty() || !committed) return TipNormalLaw::step_hint(step, in, committed);
  const auto& c = static_cast<const LinerLawHistory&>(*committed);
  const std::size_t p = static_cast<std::size_t>(in.track);
  return tracks_[p].step_hint(c.tracks[p], in.blade, step.to.omega);
}

double LinerLaw::open_below() const {
  return tracks_.empty() ? 0.0 : TipNormalLaw::open_below();
}

std::vector<std::string> LinerLaw::point_probe_names() const {
  if (tracks_.empty()) return {"plastic_set"};
  return {"plastic_set", "cut", "track_volume"};
}

void LinerLaw::point_probes(const Step& step, const TipKinematics& in, const History* committed,
                            std::span<double> values) const {
  const auto& c = static_cast<const LinerLawHistory&>(*committed);
  values[0] = c.points[static_cast<std::size_t>(in.point)].plastic;
  if (tracks_.empty()) return;
  TipLoad load;
  values[1] = evaluate(step, in, committed, nullptr, &load) == Status::ok ? load.cut : 0.0;
  const std::size_t p = static_cast<std::size_t>(in.track);
  values[2] = tracks_[p].removed_volume(c.tracks[p]);
}

std::string LinerLaw::describe() const {
  return tracks_.empty() ? "blade law"
                         : (tracks_.front().params().wipeout_only ? "wipeout liner" : "liner");
}

void LinerLaw::wear_map(const History& committed, int track, std::span<double> out) const {
  const auto& c = static_cast<const LinerLawHistory&>(committed);
  tracks_[size_t(track)].wear_map(c.tracks[size_t(track)], out);
}

double LinerLaw::removed_volume(const History& committed, int track) const {
  const auto& c = static_cast<const LinerLawHistory&>(committed);
  return tracks_[size_t(track)].removed_volume(c.tracks[size_t(track)]);
}

}  // namespace rub

namespace rub {

std::string LinerLaw::aperiodic_reason() const {
  for (const LinerTrack& t : tracks_)
    if (!t.params().frozen)
      return (p_.where.empty() ? std::string("liner") : p_.where + " liner") +
             ".frozen = false: the liner wears in time (removal, wipeout" +
             (t.params().tip_wear_ratio > 0.0 ? ", tip wear" : "") + ")";
  return {};
}

std::shared_ptr<const TipNormalLaw> LinerLaw::frozen() const {
  LinerLawParams p = p_;
  for (LinerTrackParams& t : p.tracks) t.frozen = true;
  return std::make_shared<LinerLaw>(std::move(p));
}

std::string LinerLaw::frozen_note() const {
  if (tracks_.empty() || !aperiodic_reason().empty()) return {};
  const bool plastic = blade_->has_history();
  return "the liner is frozen at " +
         (p_.initial_wear_source.empty() ? std::string("its virgin surface")
                                         : p_.initial_wear_source) +
         ": harmonic balance removes nothing and has no wipeout" +
         (p_.tracks.front().tip_wear_ratio > 0.0 ? " and no tip wear" : "") +
         "; the blade law is the contact law against that surface" +
         (plastic ? ", its plasticity marched over the samples (two periods from " +
                        (p_.initial_blade_source.empty() ? std::string("a virgin blade")
                                                         : p_.initial_blade_source) +
                        ", the second kept)"
                  : "");
}

}  // namespace rub
