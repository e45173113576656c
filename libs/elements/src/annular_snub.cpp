#include "rub/elements/annular_snub.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "element_support.hpp"
#include "casing_keys.hpp"
#include "rub/elements/element_declaration.hpp"

namespace rub {

using detail::CasingKeys;
using detail::read_casing_keys;
using detail::with_casing_keys;

TipContactParams tip_contact_params(const AnnularSnubParams& p) {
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
  if (p.ring_x.size() != p.ring_angles.size() || p.ring_y.size() != p.ring_angles.size())
    throw InputError((w.empty() ? type : w) + " ring: nodes and angles differ in number");

  TipContactParams t;
  t.type = type;
  t.where = w;
  t.blades = p.blades;
  t.blade_angle = p.blade_angle;
  TipPointParams point;
  point.radius = p.radius.value_or(std::numeric_limits<double>::infinity());
  t.points = {point};
  t.clearance = p.clearance;
  t.rotor = RotorRows{.x = p.rotor_x, .y = p.rotor_y};
  t.profiles = p.profiles;
  for (size_t i = 0; i < p.ring_x.size(); ++i) t.ring.push_back({p.ring_x[i], p.ring_y[i], -1});
  t.ring_angles = p.ring_angles;
  t.law = std::make_shared<PenaltyLaw>(p.stiffness, p.friction, w);
  t.friction.sense = p.radius ? FrictionSense::sliding : FrictionSense::rotation;
  t.friction.slip_velocity = p.slip_velocity;
  return t;
}

AnnularSnub::AnnularSnub(const AnnularSnubParams& p) : TipContact(tip_contact_params(p)) {}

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
  CasingKeys casing = read_casing_keys(p);
  s.profiles = std::move(casing.profiles);
  for (const auto& node : casing.ring_nodes) {
    if (node == rotor) throw p.error("ring_nodes", "the rotor node cannot be a ring node");
    s.ring_x.push_back(p.node_row("ring_nodes", node, "x"));
    s.ring_y.push_back(p.node_row("ring_nodes", node, "y"));
  }
  s.ring_angles = std::move(casing.ring_angles);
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
                .keys = with_casing_keys(
                    {{.name = "rotor",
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
                          .meaning = "tip radius: the exact tip geometry and regularised Coulomb "
                                     "on Omega radius + whirl (absent: the projection, R -> infinity)"},
                         {.name = "slip_velocity",
                          .kind = KeyKind::number,
                          .fallback = decl::value(1e-3, "1e-3 (with radius)"),
                          .unit = "m/s",
                          .range = decl::positive(),
                          .meaning = "regularisation velocity of the friction law (only with radius)"}},
                    ">= 3 nodes with x, y DOFs, not the rotor"),
                .rules = {"give either profile or profiles",
                          "give either ring_angles or ring_start (with ring_nodes)"},
                .probes = "per blade j: blade<j>.force (N), blade<j>.incursion (m), "
                          "blade<j>.contact (0/1), blade<j>.friction (N)",
                .examples = {
                    "rotor = \"disk\"\nblades = 12\nstiffness = 2.0e6\nclearance = 5.0e-4\n"
                    "friction = 0.15\nblade_angle = 0.1\nradius = 0.3\nslip_velocity = 1.0e-3\n"
                    "profile = { kind = \"ramp\", angle = 0.0, width = 0.35, height = 6.0e-4, "
                    "fall = 0.05 }",
                    "rotor = \"disk\"\nblades = 3\nstiffness = 1.0e6\nclearance = 2.0e-4\n"
                    "ring_nodes = [\"c1\", \"c2\", \"c3\", \"c4\"]\nring_start = 0.785\n"
                    "profiles = [\n"
                    "  { kind = \"high_spot\", angle = 1.0, width = 0.5, height = 1.0e-4, "
                    "angular_speed = 2.0 },\n"
                    "  { kind = \"segment\", width = 1.0, taper = 0.1, rate = 1.0e-3, start = 0.1, "
                    "height = 1.0e-4 },\n"
                    "  { kind = \"ovality\", lobes = 3, amplitude = 5.0e-5 },\n"
                    "  { kind = \"offset\", dx = 1.0e-5, dy = 0.0, vx = 0.0, vy = 1.0e-4 },\n"
                    "]",
                    "rotor = \"disk\"\nblades = 1\nstiffness = 1.0e6\nclearance = 2.0e-4\n"
                    "ring_nodes = [\"c1\", \"c2\", \"c3\"]\nring_angles = [0.0, 2.0, 4.0]"}},
      .build = build};
  return d;
}

}  // namespace rub
