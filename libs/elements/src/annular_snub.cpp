#include "rub/elements/annular_snub.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "element_support.hpp"
#include "rub/elements/element_declaration.hpp"

namespace rub {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double wrap_positive(double x) {
  double y = std::fmod(x, kTwoPi);
  if (y < 0.0) y += kTwoPi;
  if (y >= kTwoPi) y = 0.0;
  return y;
}

}  // namespace

AnnularSnub::AnnularSnub(const AnnularSnubParams& p)
    : k_(p.stiffness),
      c0_(p.clearance),
      mu_(p.friction),
      rho_(p.radius.value_or(0.0)),
      v_reg_(p.slip_velocity),
      regularised_(p.radius.has_value()),
      profile_(p.profiles),
      description_(detail::describe_element(p.where, "annular_snub")) {
  const std::string type = "annular_snub";
  const std::string& w = p.where;
  if (p.blades < 1) detail::bad_param(w, type, "blades", p.blades, "must be >= 1");
  detail::require_positive(w, type, "stiffness", p.stiffness);
  detail::require_non_negative(w, type, "clearance", p.clearance);
  detail::require_non_negative(w, type, "friction", p.friction);
  detail::require_finite(w, type, "blade_angle", p.blade_angle);
  if (p.radius) detail::require_positive(w, type, "radius", *p.radius);
  detail::require_positive(w, type, "slip_velocity", p.slip_velocity);
  RUB_DEMAND(p.rotor_x >= 0 && p.rotor_y >= 0 && p.rotor_x != p.rotor_y);

  for (int j = 0; j < p.blades; ++j) {
    const double a = p.blade_angle + kTwoPi * j / p.blades;
    blade_offset_.push_back(a);
    blade_cos_.push_back(std::cos(a));
    blade_sin_.push_back(std::sin(a));
  }

  dofs_ = {p.rotor_x, p.rotor_y};
  const size_t m = p.ring_angles.size();
  if (p.ring_x.size() != m || p.ring_y.size() != m)
    throw InputError((w.empty() ? type : w) + " ring: nodes and angles differ in number");
  if (m == 0) return;
  if (m < 3)
    detail::bad_param(w, type, "ring_nodes", static_cast<double>(m), "a ring needs at least 3 nodes");
  for (size_t i = 0; i < m; ++i) {
    detail::require_finite(w, type, "ring_angles", p.ring_angles[i]);
    dofs_.push_back(p.ring_x[i]);
    dofs_.push_back(p.ring_y[i]);
  }
  // Sort the nodes by angle measured from the first node's angle.
  ring_origin_ = p.ring_angles[0];
  std::vector<double> rel(m);
  for (size_t i = 0; i < m; ++i) rel[i] = wrap_positive(p.ring_angles[i] - ring_origin_);
  ring_order_.resize(m);
  std::iota(ring_order_.begin(), ring_order_.end(), Index{0});
  std::sort(ring_order_.begin(), ring_order_.end(),
            [&rel](Index a, Index b) { return rel[size_t(a)] < rel[size_t(b)]; });
  ring_angle_.resize(m);
  for (size_t i = 0; i < m; ++i) ring_angle_[i] = rel[size_t(ring_order_[i])];
  for (size_t i = 1; i < m; ++i)
    if (!(ring_angle_[i] - ring_angle_[i - 1] > 1e-12))
      detail::bad_param(w, type, "ring_angles", p.ring_angles[size_t(ring_order_[i])],
                        "two ring nodes share an angle");
  if (!(kTwoPi - ring_angle_[m - 1] > 1e-12))
    detail::bad_param(w, type, "ring_angles", p.ring_angles[size_t(ring_order_[m - 1])],
                      "two ring nodes share an angle");
  // Bucket table: bucket b covers [b h, (b + 1) h); it holds the last sorted node
  // at or below its start, so a lookup walks forward over at most the nodes
  // inside one bucket (one step at most for an evenly spaced ring).
  const size_t nb = 4 * m;
  bucket_width_ = kTwoPi / static_cast<double>(nb);
  bucket_.resize(nb);
  size_t node = 0;
  for (size_t b = 0; b < nb; ++b) {
    const double start = b * bucket_width_;
    while (node + 1 < m && ring_angle_[node + 1] <= start) ++node;
    bucket_[b] = static_cast<Index>(node);
  }
}

Traits AnnularSnub::traits() const {
  Traits t;
  t.smooth = false;
  t.uses_velocity = regularised_ && mu_ > 0.0;
  return t;
}

bool AnnularSnub::ring_weights(double phi, Index* a, Index* b, double* wa, double* wb) const {
  const Index m = ring_size();
  if (m == 0) return false;
  const double psi = wrap_positive(phi - ring_origin_);
  size_t bucket = static_cast<size_t>(psi / bucket_width_);
  if (bucket >= bucket_.size()) bucket = bucket_.size() - 1;
  Index i = bucket_[bucket];
  while (i + 1 < m && ring_angle_[size_t(i + 1)] <= psi) ++i;
  const Index next = i + 1 < m ? i + 1 : 0;
  const double lo = ring_angle_[size_t(i)];
  const double hi = next == 0 ? kTwoPi : ring_angle_[size_t(next)];
  const double w = (psi - lo) / (hi - lo);
  *a = ring_order_[size_t(i)];
  *b = ring_order_[size_t(next)];
  *wa = 1.0 - w;
  *wb = w;
  return true;
}

AnnularSnub::Blade AnnularSnub::blade(const Step& step, double ct, double st, int j,
                                      ConstVec q) const {
  // e_r of blade j from the rotor angle's cosine and sine and the blade's offset.
  Blade b;
  b.phi = step.to.theta + blade_offset_[size_t(j)];
  b.cr = ct * blade_cos_[size_t(j)] - st * blade_sin_[size_t(j)];
  b.sr = st * blade_cos_[size_t(j)] + ct * blade_sin_[size_t(j)];
  double ux = q[0], uy = q[1];
  b.a = b.b = -1;
  b.wa = b.wb = 0.0;
  if (ring_weights(b.phi, &b.a, &b.b, &b.wa, &b.wb)) {
    ux -= b.wa * q[2 + 2 * b.a] + b.wb * q[2 + 2 * b.b];
    uy -= b.wa * q[3 + 2 * b.a] + b.wb * q[3 + 2 * b.b];
  }
  const double c = profile_.empty() ? c0_ : c0_ - profile_.reduction(b.phi, step.to.t);
  b.incursion = ux * b.cr + uy * b.sr - c;
  return b;
}

template <class Add>
Status AnnularSnub::accumulate(const Step& step, ConstVec q, ConstVec v, Vec force, bool want_q,
                               bool want_v, Add&& add) const {
  force.setZero();
  const double omega = step.to.omega;
  const double sign = omega > 0.0 ? 1.0 : (omega < 0.0 ? -1.0 : 0.0);
  const int n = blades();
  const double ct = std::cos(step.to.theta), st = std::sin(step.to.theta);
  for (int j = 0; j < n; ++j) {
    const Blade b = blade(step, ct, st, j, q);
    if (!(b.incursion > 0.0)) continue;
    const double er[2] = {b.cr, b.sr};
    const double et[2] = {-b.sr, b.cr};
    // The entities this blade couples: rotor (+1), ring nodes a, b (-wa, -wb).
    const Index row[3] = {0, b.a >= 0 ? 2 + 2 * b.a : -1, b.b >= 0 ? 2 + 2 * b.b : -1};
    const double coef[3] = {1.0, -b.wa, -b.wb};
    const int entities = b.a >= 0 ? 3 : 1;
    double s = sign, ds = 0.0;
    if (regularised_ && mu_ > 0.0) {
      double vx = v[0], vy = v[1];
      if (b.a >= 0) {
        vx -= b.wa * v[row[1]] + b.wb * v[row[2]];
        vy -= b.wa * v[row[1] + 1] + b.wb * v[row[2] + 1];
      }
      const double slip = omega * rho_ + vx * et[0] + vy * et[1];
      s = std::tanh(slip / v_reg_);
      ds = (1.0 - s * s) / v_reg_;
    }
    const double fn = k_ * b.incursion;
    const double ft = mu_ * fn * s;
    const double f[2] = {-fn * er[0] - ft * et[0], -fn * er[1] - ft * et[1]};
    for (int e = 0; e < entities; ++e) {
      force[row[e]] += coef[e] * f[0];
      force[row[e] + 1] += coef[e] * f[1];
    }
    if (want_q) {
      // A = dF/du_rotor = -k (e_r + mu s e_t) e_r^T.
      const double g[2] = {-k_ * (er[0] + mu_ * s * et[0]), -k_ * (er[1] + mu_ * s * et[1])};
      for (int e = 0; e < entities; ++e)
        for (int h = 0; h < entities; ++h) {
          const double cc = coef[e] * coef[h];
          for (int r = 0; r < 2; ++r)
            for (int c = 0; c < 2; ++c) add(0, row[e] + r, row[h] + c, cc * g[r] * er[c]);
        }
    }
    if (want_v && ds != 0.0) {
      // B = dF/dv_rotor = -k d mu s' e_t e_t^T.
      const double gb = -k_ * b.incursion * mu_ * ds;
      for (int e = 0; e < entities; ++e)
        for (int h = 0; h < entities; ++h) {
          const double cc = coef[e] * coef[h] * gb;
          for (int r = 0; r < 2; ++r)
            for (int c = 0; c < 2; ++c) add(1, row[e] + r, row[h] + c, cc * et[r] * et[c]);
        }
    }
  }
  return detail::finite_or_retry(force);
}

Status AnnularSnub::evaluate(const Step& step, ConstVec q, ConstVec v, const History*, Vec force,
                             Mat* dfdq, Mat* dfdv, History*) const {
  if (dfdq) dfdq->setZero();
  if (dfdv) dfdv->setZero();
  Mat* out[2] = {dfdq, dfdv};
  return accumulate(step, q, v, force, dfdq != nullptr, dfdv != nullptr,
                    [&out](int which, Index r, Index c, double x) { (*out[which])(r, c) += x; });
}

Status AnnularSnub::evaluate_sparse(const Step& step, ConstVec q, ConstVec v, const History*,
                                    Vec force, std::vector<Triplet>* dfdq,
                                    std::vector<Triplet>* dfdv, History*) const {
  if (dfdq) dfdq->clear();
  if (dfdv) dfdv->clear();
  std::vector<Triplet>* out[2] = {dfdq, dfdv};
  return accumulate(step, q, v, force, dfdq != nullptr, dfdv != nullptr,
                    [&out](int which, Index r, Index c, double x) {
                      out[which]->emplace_back(r, c, x);
                    });
}

std::vector<std::string> AnnularSnub::probe_names() const {
  std::vector<std::string> names;
  for (int j = 1; j <= blades(); ++j) {
    std::string b = "blade";
    b += std::to_string(j);
    names.push_back(b + ".force");
    names.push_back(b + ".incursion");
    names.push_back(b + ".contact");
  }
  return names;
}

void AnnularSnub::probe(const Step& step, ConstVec q, ConstVec, const History*,
                        Vec values) const {
  const double ct = std::cos(step.to.theta), st = std::sin(step.to.theta);
  for (int j = 0; j < blades(); ++j) {
    const Blade b = blade(step, ct, st, j, q);
    const bool contact = b.incursion > 0.0;
    values[3 * j] = contact ? k_ * b.incursion : 0.0;
    values[3 * j + 1] = b.incursion;
    values[3 * j + 2] = contact ? 1.0 : 0.0;
  }
}

std::unique_ptr<Element> make_annular_snub(const AnnularSnubParams& p) {
  return std::make_unique<AnnularSnub>(p);
}

namespace {

std::unique_ptr<Element> build(const DeclaredParams& p) {
  AnnularSnubParams s;
  const std::string rotor = p.node("rotor");
  s.rotor_x = p.node_row("rotor", rotor, "x");
  s.rotor_y = p.node_row("rotor", rotor, "y");
  s.blades = static_cast<int>(p.integer("blades"));
  s.stiffness = p.number("stiffness");
  s.clearance = p.number("clearance");
  s.friction = p.number("friction");
  s.blade_angle = p.number("blade_angle");
  if (p.has("radius")) {
    s.radius = p.number("radius");
    s.slip_velocity = p.number("slip_velocity");
  }
  if (p.has("profile") && p.has("profiles"))
    throw p.error("profiles", "give either profile or profiles");
  if (p.has("profile")) s.profiles.push_back(read_casing_profile(p.table("profile")));
  if (p.has("profiles"))
    for (const auto& t : p.tables("profiles")) s.profiles.push_back(read_casing_profile(t));
  if (p.has("ring_nodes")) {
    const auto nodes = p.nodes("ring_nodes");
    if (nodes.size() < 3) throw p.error("ring_nodes", "a ring needs at least 3 nodes");
    for (const auto& node : nodes) {
      if (node == rotor) throw p.error("ring_nodes", "the rotor node cannot be a ring node");
      s.ring_x.push_back(p.node_row("ring_nodes", node, "x"));
      s.ring_y.push_back(p.node_row("ring_nodes", node, "y"));
    }
    if (p.has("ring_angles")) {
      if (p.has("ring_start")) throw p.error("ring_start", "give either ring_angles or ring_start");
      s.ring_angles = p.numbers("ring_angles");
      if (s.ring_angles.size() != nodes.size())
        throw p.error("ring_angles", "needs one angle per ring node");
    } else {
      const double start = p.number("ring_start");
      for (size_t i = 0; i < nodes.size(); ++i)
        s.ring_angles.push_back(start + kTwoPi * static_cast<double>(i) / nodes.size());
    }
  }
  if (!s.ring_angles.empty()) {
    std::vector<double> wrapped;
    for (double a : s.ring_angles) {
      if (!std::isfinite(a)) throw p.error("ring_angles", "must be finite");
      wrapped.push_back(std::fmod(std::fmod(a, kTwoPi) + kTwoPi, kTwoPi));
    }
    std::sort(wrapped.begin(), wrapped.end());
    for (size_t i = 0; i < wrapped.size(); ++i) {
      const double next = i + 1 < wrapped.size() ? wrapped[i + 1] : wrapped[0] + kTwoPi;
      if (!(next - wrapped[i] > 1e-9)) throw p.error("ring_angles", "two ring nodes share an angle");
    }
  }
  s.where = p.where();
  return make_annular_snub(s);
}

}  // namespace

const ElementDeclaration& annular_snub_declaration() {
  static const ElementDeclaration d{
      .table = {.name = "annular_snub",
                .summary = "N virtual rotating blades on a rotor node against a rigid profiled "
                           "casing or a flexible ring (the paper's Enhanced Snubbing Model)",
                .header = "annular_snub.hpp",
                .keys = {{.name = "rotor",
                          .kind = KeyKind::node,
                          .constraint = "has x, y DOFs",
                          .meaning = "the rotor centreline node"},
                         {.name = "blades",
                          .kind = KeyKind::integer,
                          .range = decl::at_least(1),
                          .meaning = "number of blades N, evenly spaced"},
                         {.name = "stiffness",
                          .kind = KeyKind::number,
                          .unit = "N/m",
                          .range = decl::positive(),
                          .meaning = "radial contact stiffness k per blade"},
                         {.name = "clearance",
                          .kind = KeyKind::number,
                          .unit = "m",
                          .range = decl::non_negative(),
                          .meaning = "nominal radial clearance c0"},
                         {.name = "friction",
                          .kind = KeyKind::number,
                          .fallback = decl::value(0.0),
                          .range = decl::non_negative(),
                          .meaning = "Coulomb coefficient mu at the blade tips"},
                         {.name = "blade_angle",
                          .kind = KeyKind::number,
                          .fallback = decl::value(0.0),
                          .unit = "rad",
                          .range = decl::finite(),
                          .meaning = "angle of blade 1 relative to theta"},
                         {.name = "radius",
                          .kind = KeyKind::number,
                          .fallback = decl::absent("none: friction sense sign(Omega)"),
                          .unit = "m",
                          .range = decl::positive(),
                          .meaning = "tip radius: regularised Coulomb on Omega radius + whirl"},
                         {.name = "slip_velocity",
                          .kind = KeyKind::number,
                          .fallback = decl::value(1e-3, "1e-3 (with radius)"),
                          .unit = "m/s",
                          .range = decl::positive(),
                          .meaning = "regularisation velocity of the friction law (only with radius)"},
                         {.name = "profile",
                          .kind = KeyKind::table,
                          .fallback = decl::absent("none: uniform clearance"),
                          .meaning = "one casing profile { kind = ..., ... }",
                          .items = &casing_profile_declaration()},
                         {.name = "profiles",
                          .kind = KeyKind::tables,
                          .fallback = decl::absent("none"),
                          .meaning = "several casing profiles, their reductions added",
                          .items = &casing_profile_declaration()},
                         {.name = "ring_nodes",
                          .kind = KeyKind::nodes,
                          .fallback = decl::absent("none: rigid casing"),
                          .constraint = ">= 3 nodes with x, y DOFs, not the rotor",
                          .meaning = "flexible casing ring: the nodes the blades rub"},
                         {.name = "ring_angles",
                          .kind = KeyKind::numbers,
                          .fallback = decl::absent("evenly spaced from ring_start"),
                          .unit = "rad",
                          .range = decl::finite(),
                          .constraint = "one per ring node, distinct",
                          .meaning = "angle of each ring node"},
                         {.name = "ring_start",
                          .kind = KeyKind::number,
                          .fallback = decl::value(0.0, "0 (with ring_nodes)"),
                          .unit = "rad",
                          .range = decl::finite(),
                          .meaning = "angle of the first ring node when the nodes are evenly spaced"}},
                .rules = {"give either profile or profiles",
                          "give either ring_angles or ring_start (with ring_nodes)"},
                .probes = "per blade j: blade<j>.force (N), blade<j>.incursion (m), "
                          "blade<j>.contact (0/1)"},
      .build = build};
  return d;
}

}  // namespace rub
