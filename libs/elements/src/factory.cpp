// make_element / make_damping: case-file tables -> elements. Every key is read
// and checked here, so errors carry the file, line, table position and key.

#include "rub/elements/factory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "factory_support.hpp"
#include "rub/elements/annular_snub.hpp"
#include "rub/elements/centreline_snub.hpp"
#include "rub/elements/damping.hpp"
#include "rub/elements/gyroscopic.hpp"
#include "rub/elements/loads.hpp"
#include "rub/elements/textbook.hpp"

namespace rub {
namespace {

using namespace rub::detail;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

std::unique_ptr<Element> build_cubic_spring(const Params& p, const LinearModel& m) {
  CubicSpringParams s;
  std::tie(s.dof_a, s.dof_b) = dof_pair(p, m);
  s.k3 = finite_number(p, "k3");
  s.where = p.where();
  return make_cubic_spring(s);
}

std::unique_ptr<Element> build_gap_spring(const Params& p, const LinearModel& m) {
  GapSpringParams s;
  std::tie(s.dof_a, s.dof_b) = dof_pair(p, m);
  s.gap = finite_number(p, "gap");
  s.stiffness = positive_number(p, "stiffness");
  s.where = p.where();
  return make_gap_spring(s);
}

std::unique_ptr<Element> build_dashpot(const Params& p, const LinearModel& m) {
  DashpotParams s;
  std::tie(s.dof_a, s.dof_b) = dof_pair(p, m);
  s.c = non_negative_number(p, "c");
  s.where = p.where();
  return make_dashpot(s);
}

std::unique_ptr<Element> build_harmonic_force(const Params& p, const LinearModel& m) {
  HarmonicForceParams s;
  s.dof = label_row(p, m, "dof", p.string("dof"));
  s.amplitude = finite_number(p, "amplitude");
  s.order = finite_number_or(p, "order", 1.0);
  s.phase = finite_number_or(p, "phase", 0.0);
  s.where = p.where();
  return make_harmonic_force(s);
}

std::unique_ptr<Element> build_table_force(const Params& p, const LinearModel& m) {
  const Index dof = label_row(p, m, "dof", p.string("dof"));
  TableForceParams s = read_force_table(p.path("file"));
  s.dof = dof;
  s.scale = finite_number_or(p, "scale", 1.0);
  s.where = p.where();
  return make_table_force(s);
}

std::unique_ptr<Element> build_unbalance(const Params& p, const LinearModel& m) {
  UnbalanceParams s;
  const std::string node = node_id(p, "node");
  s.dof_x = node_row(p, m, "node", node, "x");
  s.dof_y = node_row(p, m, "node", node, "y");
  s.me = non_negative_number(p, "me");
  s.phase = finite_number_or(p, "phase", 0.0);
  s.where = p.where();
  return make_unbalance(s);
}

std::unique_ptr<Element> build_gyroscopic(const Params& p, const LinearModel& m) {
  GyroscopicParams s;
  const std::string node = node_id(p, "node");
  s.dof_rx = node_row(p, m, "node", node, "rx");
  s.dof_ry = node_row(p, m, "node", node, "ry");
  const bool a = p.has("polar_inertia"), b = p.has("ip");
  if (a == b) throw p.error(a ? "ip" : "polar_inertia", "give either polar_inertia or ip (kg m^2)");
  s.polar_inertia = non_negative_number(p, a ? "polar_inertia" : "ip");
  s.where = p.where();
  return make_gyroscopic(s);
}

std::unique_ptr<Element> build_centreline_snub(const Params& p, const LinearModel& m) {
  CentrelineSnubParams s;
  const std::string rotor = node_id(p, "rotor");
  s.rotor_x = node_row(p, m, "rotor", rotor, "x");
  s.rotor_y = node_row(p, m, "rotor", rotor, "y");
  const std::string stator = p.has("stator") ? node_id(p, "stator") : p.string_or("stator", "ground");
  if (stator != "ground") {
    if (stator == rotor) throw p.error("stator", "must differ from the rotor node");
    s.stator_x = node_row(p, m, "stator", stator, "x");
    s.stator_y = node_row(p, m, "stator", stator, "y");
  }
  s.clearance = non_negative_number(p, "clearance");
  s.stiffness = positive_number(p, "stiffness");
  s.friction = non_negative_or(p, "friction", 0.0);
  if (p.has("radius")) {
    s.radius = positive_number(p, "radius");
    s.slip_velocity = p.has("slip_velocity") ? positive_number(p, "slip_velocity")
                                             : p.number_or("slip_velocity", 1e-3);
  }
  s.where = p.where();
  return make_centreline_snub(s);
}

CasingProfileParams read_profile(const Params& p) {
  CasingProfileParams s;
  const std::string kind = p.string("kind");
  if (!parse_profile_kind(kind, &s.kind))
    throw p.error("kind", "must be high_spot, ramp, segment, ovality or offset");
  s.where = p.where();
  if (s.kind == ProfileKind::offset) {
    s.dx = finite_number_or(p, "dx", 0.0);
    s.dy = finite_number_or(p, "dy", 0.0);
    s.vx = finite_number_or(p, "vx", 0.0);
    s.vy = finite_number_or(p, "vy", 0.0);
    return s;
  }
  s.angle = finite_number_or(p, "angle", 0.0);
  s.angular_speed = finite_number_or(p, "angular_speed", 0.0);
  s.has_rate = p.has("rate");
  if (s.has_rate) {
    s.rate = finite_number(p, "rate");
    s.start = finite_number_or(p, "start", 0.0);
  }
  const std::string height_key = s.kind == ProfileKind::ovality ? "amplitude" : "height";
  if (p.has(height_key)) s.height = finite_number(p, height_key);
  else if (!s.has_rate) throw p.error(height_key, "is required (or a rate)");
  if (s.kind == ProfileKind::ovality) {
    const long lobes = p.integer_or("lobes", 2);
    if (lobes < 1) throw p.error("lobes", "must be >= 1");
    s.lobes = static_cast<int>(lobes);
  } else {
    s.width = p.number("width");
    if (!(s.width > 0.0 && s.width <= kTwoPi)) throw p.error("width", "must be in (0, 2 pi] rad");
    if (s.kind == ProfileKind::ramp) {
      s.fall = non_negative_or(p, "fall", 0.0);
      if (s.width + s.fall > kTwoPi) throw p.error("fall", "width + fall must be <= 2 pi");
    }
  }
  return s;
}

std::unique_ptr<Element> build_annular_snub(const Params& p, const LinearModel& m) {
  AnnularSnubParams s;
  const std::string rotor = node_id(p, "rotor");
  s.rotor_x = node_row(p, m, "rotor", rotor, "x");
  s.rotor_y = node_row(p, m, "rotor", rotor, "y");
  const long blades = p.integer("blades");
  if (blades < 1) throw p.error("blades", "must be >= 1");
  s.blades = static_cast<int>(blades);
  s.stiffness = positive_number(p, "stiffness");
  s.clearance = non_negative_number(p, "clearance");
  s.friction = non_negative_or(p, "friction", 0.0);
  s.blade_angle = finite_number_or(p, "blade_angle", 0.0);
  if (p.has("radius")) {
    s.radius = positive_number(p, "radius");
    s.slip_velocity = p.has("slip_velocity") ? positive_number(p, "slip_velocity")
                                             : p.number_or("slip_velocity", 1e-3);
  }
  if (p.has("profile") && p.has("profiles"))
    throw p.error("profiles", "give either profile or profiles");
  if (p.has("profile")) s.profiles.push_back(read_profile(*p.table("profile")));
  if (p.has("profiles"))
    for (const auto& t : p.tables("profiles")) s.profiles.push_back(read_profile(*t));
  if (p.has("ring_nodes")) {
    const auto nodes = node_ids(p, "ring_nodes");
    if (nodes.size() < 3) throw p.error("ring_nodes", "a ring needs at least 3 nodes");
    for (const auto& node : nodes) {
      if (node == rotor) throw p.error("ring_nodes", "the rotor node cannot be a ring node");
      s.ring_x.push_back(node_row(p, m, "ring_nodes", node, "x"));
      s.ring_y.push_back(node_row(p, m, "ring_nodes", node, "y"));
    }
    if (p.has("ring_angles")) {
      if (p.has("ring_start")) throw p.error("ring_start", "give either ring_angles or ring_start");
      s.ring_angles = p.numbers("ring_angles");
      if (s.ring_angles.size() != nodes.size())
        throw p.error("ring_angles", "needs one angle per ring node");
    } else {
      const double start = finite_number_or(p, "ring_start", 0.0);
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

struct Builder {
  const char* type;
  std::unique_ptr<Element> (*build)(const Params&, const LinearModel&);
};

constexpr Builder kBuilders[] = {
    {"annular_snub", build_annular_snub},     {"centreline_snub", build_centreline_snub},
    {"cubic_spring", build_cubic_spring},     {"dashpot", build_dashpot},
    {"gap_spring", build_gap_spring},         {"gyroscopic", build_gyroscopic},
    {"harmonic_force", build_harmonic_force}, {"table_force", build_table_force},
    {"unbalance", build_unbalance},
};

}  // namespace

std::unique_ptr<Element> make_element(const Params& params, const LinearModel& model) {
  const std::string type = params.string("type");
  for (const auto& b : kBuilders)
    if (type == b.type) return b.build(params, model);
  std::string known;
  for (const auto& b : kBuilders) known += (known.empty() ? "" : ", ") + std::string(b.type);
  throw params.error("type", "unknown element type (known: " + known + ")");
}

std::vector<std::unique_ptr<Element>> make_damping(const Params& damping,
                                                   const LinearModel& model) {
  std::vector<std::unique_ptr<Element>> out;
  if (damping.has("rayleigh")) {
    const auto r = damping.table("rayleigh");
    RayleighParams s;
    s.alpha = non_negative_or(*r, "alpha", 0.0);
    s.beta = non_negative_or(*r, "beta", 0.0);
    s.where = damping.where();
    out.push_back(make_rayleigh_damping(s, model));
  }
  if (damping.has("modal")) {
    ModalDampingParams s;
    try {
      s.ratios = {damping.number("modal")};
    } catch (const InputError&) {
      try {
        s.ratios = damping.numbers("modal");
      } catch (const InputError&) {
        throw damping.error("modal", "must be a damping ratio or a list of ratios");
      }
    }
    if (s.ratios.empty()) throw damping.error("modal", "needs at least one ratio");
    for (double z : s.ratios)
      if (!(z >= 0.0) || !std::isfinite(z)) throw damping.error("modal", "ratios must be >= 0");
    if (model.size() > kModalDenseLimit)
      throw damping.error("modal", "modal damping is dense and limited to " +
                                       std::to_string(kModalDenseLimit) +
                                       " DOFs; use rayleigh for this model");
    s.where = damping.where();
    out.push_back(make_modal_damping(s, model));
  }
  return out;
}

std::vector<std::string> element_types() {
  std::vector<std::string> out;
  for (const auto& b : kBuilders) out.push_back(b.type);
  return out;
}

}  // namespace rub
