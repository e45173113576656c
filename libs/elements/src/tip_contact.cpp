// TipContact: construction, checks, DOF layout, probes and the ContactPoints
// capability. The per-point kinematics, forces and Jacobians are in
// tip_contact_point.cpp.
#include "rub/elements/tip_contact.hpp"

#include <optional>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "element_support.hpp"
#include "tip_contact_work.hpp"

namespace rub {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMaxAngle = 80.0 * kPi / 180.0;

// Lambda(psi) Q(Phi): model frame -> blade (r, t, a) -> leaned.
Eigen::Matrix3d blade_map(double lean, double frame) {
  auto q = [](double a) {
    Eigen::Matrix3d m;
    m << std::cos(a), std::sin(a), 0.0, -std::sin(a), std::cos(a), 0.0, 0.0, 0.0, 1.0;
    return m;
  };
  return q(lean) * q(frame);
}

}  // namespace

TipContact::TipContact(const TipContactParams& p)
    : blades_(p.blades),
      per_blade_(static_cast<int>(p.points.size())),
      profile_(p.profiles),
      clearance_(p.clearance),
      law_(p.law),
      broad_phase_(p.broad_phase),
      friction_(p.friction),
      description_(detail::describe_element(p.where, p.type)) {
  const std::string& w = p.where;
  const std::string& type = p.type;
  auto bad = [&](const std::string& key, double value, const std::string& what) {
    detail::bad_param(w, type, key, value, what);
  };
  if (p.blades < 1) bad("blades", p.blades, "must be >= 1");
  if (p.points.empty()) bad("points", 0, "needs at least one contact point");
  RUB_DEMAND(p.law != nullptr, "tip_contact needs a normal law");
  detail::require_non_negative(w, type, "clearance", p.clearance);
  detail::require_finite(w, type, "blade_angle", p.blade_angle);
  if (!(std::abs(p.lean) <= kMaxAngle)) bad("lean", p.lean, "must be within +-80 deg (1.396 rad)");
  if (!(std::abs(p.hade) <= kMaxAngle)) bad("hade", p.hade, "must be within +-80 deg (1.396 rad)");
  detail::require_positive(w, type, "slip_velocity", p.friction.slip_velocity);
  tan_hade_ = std::tan(p.hade);
  cos_hade_ = std::cos(p.hade);
  sin_hade_ = std::sin(p.hade);

  // Points.
  bool projection = false;
  for (size_t i = 0; i < p.points.size(); ++i) {
    const TipPointParams& pt = p.points[i];
    const std::string key = "points[" + std::to_string(i) + "].";
    if (!(pt.radius > 0.0)) bad(key + "radius", pt.radius, "must be > 0");
    if (std::isinf(pt.radius)) projection = true;
    detail::require_finite(w, type, key + "angle", pt.angle);
    detail::require_finite(w, type, key + "axial", pt.axial);
    if (pt.name.empty() && p.points.size() > 1)
      throw InputError((w.empty() ? type : w) + " " + key +
                       "name: every point needs a name when a blade has several");
    for (size_t j = 0; j < i; ++j)
      if (p.points[j].name == pt.name)
        throw InputError((w.empty() ? type : w) + " " + key + "name = " + pt.name +
                         ": two points share the name");
  }
  const bool has_tip_nodes = !p.tip_nodes.empty();
  if (projection) {
    // The R -> infinity limit has no tip radius: no tilt arms, no Omega R, no hade.
    const bool tilt = p.rotor && (p.rotor->z >= 0 || p.rotor->rx >= 0 || p.rotor->ry >= 0);
    if (tilt || has_tip_nodes || p.hade != 0.0 || p.casing_node ||
        p.friction.sense != FrictionSense::rotation || p.points.size() != 1)
      bad("radius", p.points[0].radius,
          "a point without a radius (the projection) takes a rotor x, y only, no blades, "
          "no hade, no casing node and the fixed friction sense");
  }

  // DOF layout: rotor, blade tip nodes, casing.
  auto local = [this](Index row) {
    if (row < 0) return Index{-1};
    dofs_.push_back(row);
    return static_cast<Index>(dofs_.size() - 1);
  };
  if (p.rotor) {
    if (p.rotor->x < 0 || p.rotor->y < 0) bad("rotor", 0, "the rotor node needs x and y DOFs");
    has_rotor_ = true;
    rotor_.x = local(p.rotor->x);
    rotor_.y = local(p.rotor->y);
    rotor_.z = local(p.rotor->z);
    rotor_.rx = local(p.rotor->rx);
    rotor_.ry = local(p.rotor->ry);
  }
  if (has_tip_nodes) {
    if (static_cast<int>(p.tip_nodes.size()) != p.blades)
      bad("tip_nodes", static_cast<double>(p.tip_nodes.size()),
          "give tip nodes for every blade or for none (" + std::to_string(p.blades) + " blades)");
    tip_nodes_ = static_cast<int>(p.tip_nodes[0].size());
    if (tip_nodes_ < 1 || tip_nodes_ > kMaxTipNodes)
      bad("tip_nodes", tip_nodes_, "each blade needs 1 to " + std::to_string(kMaxTipNodes) + " tip nodes");
    for (int k = 0; k < p.blades; ++k) {
      if (static_cast<int>(p.tip_nodes[size_t(k)].size()) != tip_nodes_)
        bad("tip_nodes", k + 1, "every blade needs the same number of tip nodes");
      for (const NodeRows& n : p.tip_nodes[size_t(k)]) {
        if (n.x < 0 || n.y < 0) bad("tip_nodes", k + 1, "blade tip nodes need x and y DOFs");
        tip_local_.push_back({local(n.x), local(n.y), local(n.z)});
      }
    }
    for (int i = 0; i < per_blade_; ++i) {
      const TipPointParams& pt = p.points[size_t(i)];
      std::vector<double> wts = pt.weights;
      const std::string key = "points[" + std::to_string(i) + "].weights";
      if (wts.empty() && tip_nodes_ == 1) wts = {1.0};
      if (static_cast<int>(wts.size()) != tip_nodes_)
        bad(key, static_cast<double>(wts.size()),
            "needs one weight per blade tip node (" + std::to_string(tip_nodes_) + ")");
      for (double x : wts) detail::require_finite(w, type, key, x);
      weights_.insert(weights_.end(), wts.begin(), wts.end());
    }
  } else {
    for (size_t i = 0; i < p.points.size(); ++i)
      if (!p.points[i].weights.empty())
        bad("points[" + std::to_string(i) + "].weights", 0.0, "weights need blade tip nodes");
  }
  if (!p.blade_frames.empty() && static_cast<int>(p.blade_frames.size()) != p.blades)
    bad("blade_frames", static_cast<double>(p.blade_frames.size()), "needs one angle per blade");
  for (double a : p.blade_frames) detail::require_finite(w, type, "blade_frames", a);

  if (p.casing_node && !p.ring.empty())
    bad("casing_node", 0, "give either a casing centre node or a ring, not both");
  if (p.casing_node) {
    if (p.casing_node->x < 0 || p.casing_node->y < 0)
      bad("casing_node", 0, "the casing node needs x and y DOFs");
    centre_local_ = NodeRows{local(p.casing_node->x), local(p.casing_node->y), local(p.casing_node->z)};
  }
  if (!p.ring.empty() || !p.ring_angles.empty()) {
    if (p.ring.size() != p.ring_angles.size())
      bad("ring_angles", static_cast<double>(p.ring_angles.size()), "needs one angle per ring node");
    ring_ = CasingRing(p.ring_angles, w, type);
    for (const NodeRows& n : p.ring) {
      if (n.x < 0 || n.y < 0) bad("ring_nodes", 0, "ring nodes need x and y DOFs");
      ring_local_.push_back({local(n.x), local(n.y), local(n.z)});
    }
  }
  if (dofs_.empty()) bad("rotor", 0, "needs a rotor node or blade tip nodes");
  {
    std::vector<Index> sorted = dofs_;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      bad("nodes", 0, "a DOF appears twice (rotor, blade tip and casing nodes must differ)");
  }

  // Per blade and per point constants.
  for (int k = 0; k < blades_; ++k) {
    const double beta = p.blade_angle + 2.0 * kPi * k / blades_;
    beta_cos_.push_back(std::cos(beta));
    beta_sin_.push_back(std::sin(beta));
    const double frame = p.blade_frames.empty() ? beta : p.blade_frames[size_t(k)];
    blade_map_.push_back(blade_map(p.lean, frame));
    for (int i = 0; i < per_blade_; ++i) {
      const TipPointParams& pt = p.points[size_t(i)];
      Point q;
      q.blade = k;
      q.track = i;
      q.offset = beta + pt.angle;
      q.cos_offset = std::cos(q.offset);
      q.sin_offset = std::sin(q.offset);
      q.radius = pt.radius;
      q.axial = pt.axial;
      q.projection = std::isinf(pt.radius);
      points_.push_back(q);
      std::string name = "blade";
      name += std::to_string(k + 1);
      if (!pt.name.empty()) name += "." + pt.name;
      names_.push_back(name);
    }
  }
  const auto count = [](const NodeRows& n) { return (n.x >= 0) + (n.y >= 0) + (n.z >= 0); };
  int columns = has_rotor_ ? (rotor_.x >= 0) + (rotor_.y >= 0) + (rotor_.z >= 0) +
                                 (rotor_.rx >= 0) + (rotor_.ry >= 0)
                           : 0;
  if (tip_nodes_ > 0) columns += 3 * tip_nodes_;
  if (centre_local_) columns += count(*centre_local_);
  if (!ring_local_.empty()) {
    int most = 0;
    for (const auto& n : ring_local_) most = std::max(most, count(n));
    columns += 2 * most;
  }
  min_radius_ = std::numeric_limits<double>::infinity();
  for (int i = 0; i < per_blade_; ++i) {
    const TipPointParams& pt = p.points[size_t(i)];
    max_axial_ = std::max(max_axial_, std::abs(pt.axial));
    min_radius_ = std::min(min_radius_, pt.radius);
    double sum = 0.0;
    for (int n = 0; n < tip_nodes_; ++n) sum += std::abs(weights_[size_t(i * tip_nodes_ + n)]);
    max_weight_sum_ = std::max(max_weight_sum_, sum);
  }
  RUB_DEMAND(columns <= detail::kTipMaxColumns);
  max_columns_ = columns;
  has_history_ = law_->initial_history(blades_, per_blade_) != nullptr;
  law_probes_ = law_->point_probe_names();
  periodic_ = profile_.aperiodic_reason().empty() && law_->aperiodic_reason().empty();
}

Traits TipContact::traits() const {
  Traits t;
  t.periodic = periodic_;
  t.smooth = false;
  t.uses_velocity = friction_.sense == FrictionSense::sliding;
  t.has_history = has_history_;
  return t;
}

void TipContact::discontinuities(std::vector<double>* times,
                                 std::vector<AngleMark>* angles) const {
  std::vector<AngleMark> edges;
  profile_.discontinuities(times, &edges);
  for (const Point& p : points_)
    for (const AngleMark& e : edges) angles->push_back({e.angle - p.offset, e.speed});
}

std::unique_ptr<History> TipContact::initial_history() const {
  return law_->initial_history(blades_, per_blade_);
}

Index TipContact::max_jacobian_entries() const {
  return static_cast<Index>(points_.size()) * max_columns_ * max_columns_;
}

std::string TipContact::contact_point_name(int i) const { return names_[size_t(i)]; }

std::vector<std::string> TipContact::probe_names() const {
  std::vector<std::string> out;
  for (const std::string& n : names_) {
    for (const char* c : {".force", ".incursion", ".contact", ".friction"}) out.push_back(n + c);
    for (const std::string& c : law_probes_) out.push_back(n + "." + c);
  }
  return out;
}

TipContact::PointReport TipContact::report(const Step& step, ConstVec q, ConstVec v,
                                           const History* committed, int i) const {
  detail::TipWork w;
  const detail::TipAngles a(step);
  point(step, a, q, v, committed, nullptr, i, false, &w);
  PointReport r;
  r.kinematics = w.kin;
  r.load = w.load;
  r.friction_force = w.friction_force;
  r.force = w.force;
  return r;
}

void TipContact::probe(const Step& step, ConstVec q, ConstVec v, const History* committed,
                       Vec values) const {
  const size_t per = 4 + law_probes_.size();
  const detail::TipAngles a(step);
  detail::TipWork w;
  for (int i = 0; i < contact_points(); ++i) {
    point(step, a, q, v, committed, nullptr, i, false, &w);
    const Index o = static_cast<Index>(per * size_t(i));
    values[o] = w.load.load;
    values[o + 1] = w.kin.incursion;
    values[o + 2] = w.load.contact ? 1.0 : 0.0;
    values[o + 3] = w.friction_force;
    if (!law_probes_.empty())
      law_->point_probes(step, w.kin, committed,
                         std::span<double>(values.data() + o + 4, law_probes_.size()));
  }
}

void TipContact::contact_states(const Step& step, ConstVec q, ConstVec v,
                                const History* committed,
                                std::span<unsigned char> in_contact) const {
  const detail::TipAngles a(step);
  detail::TipWork w;
  detail::TipScreen s;
  screen(step, q, &s);
  for (int i = 0; i < contact_points(); ++i) {
    if (clear(s, a, q, i)) {
      in_contact[size_t(i)] = 0;
      continue;
    }
    point(step, a, q, v, committed, nullptr, i, false, &w);
    in_contact[size_t(i)] = w.load.contact ? 1 : 0;
  }
}

double TipContact::step_hint(const Step& step, ConstVec q, ConstVec v,
                             const History* committed) const {
  const detail::TipAngles a(step);
  detail::TipWork w;
  double hint = std::numeric_limits<double>::infinity();
  detail::TipScreen s;
  screen(step, q, &s);
  for (int i = 0; i < contact_points(); ++i) {
    if (clear(s, a, q, i)) continue;  // proved open: the law has no wish (open_below())
    point(step, a, q, v, committed, nullptr, i, false, &w);
    hint = std::min(hint, law_->step_hint(step, w.kin, committed));
  }
  return hint;
}

std::unique_ptr<Element> make_tip_contact(const TipContactParams& p) {
  return std::make_unique<TipContact>(p);
}

}  // namespace rub

namespace rub {

std::string TipContact::aperiodic_reason(int revolutions) const {
  (void)revolutions;  // a moving profile or a wearing liner is aperiodic over any period
  std::string r = profile_.aperiodic_reason();
  if (r.empty()) r = law_->aperiodic_reason();
  return r;
}

std::unique_ptr<Element> TipContact::frozen(std::optional<double> t) const {
  auto c = std::make_unique<TipContact>(*this);
  if (!profile_.aperiodic_reason().empty()) {
    if (!t) return nullptr;
    c->profile_ = profile_.frozen_at(*t);
    c->held_note_ = "the casing profiles are held at their state at t = " +
                    detail::format_number(*t) + " s ([harmonic] freeze_time)";
  }
  if (!law_->aperiodic_reason().empty()) {
    c->law_ = law_->frozen();
    if (!c->law_) return nullptr;
  }
  c->periodic_ = true;
  return c;
}

std::string TipContact::frozen_note() const {
  std::string note = held_note_;
  const std::string law = law_->frozen_note();
  if (!law.empty()) note += (note.empty() ? "" : "; ") + law;
  return note.empty() ? note : description_ + ": " + note;
}

}  // namespace rub
