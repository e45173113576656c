// tip_contact: the declaration of its case keys and the builder (the physics is
// in tip_contact.hpp).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "casing_keys.hpp"
#include "rub/elements/contact_kernel.hpp"
#include "rub/elements/element_declaration.hpp"
#include "rub/elements/liner_case.hpp"
#include "rub/elements/tip_contact.hpp"

namespace rub {
namespace {

constexpr double kMaxAngle = 80.0 * std::numbers::pi / 180.0;

const TableDeclaration& point_declaration() {
  static const TableDeclaration d{
      .name = "tip contact point",
      .summary = "one contact point on every blade's tip (leading edge, mid-chord, ...)",
      .header = "tip_contact.hpp",
      .keys = {{.name = "name",
                .kind = KeyKind::string,
                .fallback = decl::absent("none: allowed for a single point (probes blade<k>.force)"),
                .constraint = "distinct; required when there are several points",
                .meaning = "the point's name in probes and outputs (blade3.TE) and its liner track"},
               {.name = "angle",
                .kind = KeyKind::number,
                .fallback = decl::value(0.0),
                .unit = "rad",
                .range = decl::finite(),
                .meaning = "angular offset dphi_p in the rotation sense (a trailing edge trails: < LE's)"},
               {.name = "axial",
                .kind = KeyKind::number,
                .fallback = decl::value(0.0),
                .unit = "m",
                .range = decl::finite(),
                .meaning = "axial offset h_p from the rotor node's plane (+z downstream)"},
               {.name = "radius",
                .kind = KeyKind::number,
                .unit = "m",
                .range = decl::positive(),
                .meaning = "tip radius R_p of the point"},
               {.name = "weights",
                .kind = KeyKind::numbers,
                .fallback = decl::absent("1 for a single tip node per blade"),
                .range = decl::finite(),
                .constraint = "one per tip node of a blade (with tip_nodes)",
                .meaning = "interpolation W_pn of the point's motion from its blade's tip nodes"}}};
  return d;
}

// Rows of a node's translations; x and y required, z when the model has it.
NodeRows node_rows(const DeclaredParams& p, const std::string& key, const std::string& node) {
  NodeRows r;
  r.x = p.node_row(key, node, "x");
  r.y = p.node_row(key, node, "y");
  if (auto z = p.model().dofs().find(node, "z")) r.z = *z;
  return r;
}

std::unique_ptr<Element> build(const DeclaredParams& p) {
  TipContactParams s;
  s.where = p.where();
  s.blades = static_cast<int>(p.integer("blades"));
  s.blade_angle = p.number("blade_angle");
  s.clearance = p.number("clearance");
  s.lean = p.number("lean");
  s.hade = p.number("hade");
  const std::vector<DeclaredParams> points = p.tables("points");
  if (points.empty()) throw p.error("points", "needs at least one contact point");
  for (const DeclaredParams& t : points) {
    TipPointParams pt;
    if (t.has("name")) pt.name = t.string("name");
    else if (points.size() > 1) throw t.error("name", "every point needs a name when there are several");
    for (const auto& other : s.points)
      if (other.name == pt.name) throw t.error("name", "two points share the name");
    pt.angle = t.number("angle");
    pt.axial = t.number("axial");
    pt.radius = t.number("radius");
    if (t.has("weights")) pt.weights = t.numbers("weights");
    s.points.push_back(pt);
  }
  std::vector<std::string> used;
  if (p.has("rotor")) {
    const std::string rotor = p.node("rotor");
    used.push_back(rotor);
    RotorRows r;
    r.x = p.node_row("rotor", rotor, "x");
    r.y = p.node_row("rotor", rotor, "y");
    const DofMap& dofs = p.model().dofs();
    if (auto z = dofs.find(rotor, "z")) r.z = *z;
    if (auto rx = dofs.find(rotor, "rx")) r.rx = *rx;
    if (auto ry = dofs.find(rotor, "ry")) r.ry = *ry;
    s.rotor = r;
  }
  if (p.has("tip_nodes")) {
    const auto nodes = p.nodes("tip_nodes");
    if (nodes.empty() || nodes.size() % size_t(s.blades) != 0)
      throw p.error("tip_nodes", "give the same number of tip nodes for every blade (" +
                                     std::to_string(s.blades) + " blades), blade by blade");
    const size_t per = nodes.size() / size_t(s.blades);
    if (per > size_t(TipContact::kMaxTipNodes))
      throw p.error("tip_nodes", "at most " + std::to_string(TipContact::kMaxTipNodes) +
                                     " tip nodes per blade");
    for (size_t i = 0; i < points.size(); ++i) {
      const size_t given = s.points[i].weights.size();
      if (given != per && !(given == 0 && per == 1))
        throw points[i].error("weights", "needs one weight per tip node of a blade (" +
                                             std::to_string(per) + ")");
    }
    for (int k = 0; k < s.blades; ++k) {
      std::vector<NodeRows> blade;
      for (size_t n = 0; n < per; ++n) {
        const std::string& node = nodes[size_t(k) * per + n];
        used.push_back(node);
        blade.push_back(node_rows(p, "tip_nodes", node));
      }
      s.tip_nodes.push_back(blade);
    }
    if (p.string("blade_frame") == "local") s.blade_frames.assign(size_t(s.blades), 0.0);
  } else {
    for (size_t i = 0; i < points.size(); ++i)
      if (points[i].has("weights")) throw points[i].error("weights", "weights need tip_nodes");
  }
  if (!p.has("rotor") && !p.has("tip_nodes"))
    throw p.error("rotor", "needs a rotor node or tip_nodes (or both)");
  detail::CasingKeys casing = detail::read_casing_keys(p);
  s.profiles = std::move(casing.profiles);
  if (p.has("casing_node") && p.has("ring_nodes"))
    throw p.error("casing_node", "give either a casing centre node or ring_nodes");
  if (p.has("casing_node")) {
    const std::string node = p.node("casing_node");
    used.push_back(node);
    s.casing_node = node_rows(p, "casing_node", node);
  }
  for (const auto& node : casing.ring_nodes) {
    used.push_back(node);
    s.ring.push_back(node_rows(p, "ring_nodes", node));
  }
  s.ring_angles = std::move(casing.ring_angles);
  {
    std::vector<std::string> sorted = used;
    std::sort(sorted.begin(), sorted.end());
    const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
    if (twice != sorted.end())
      throw p.error("tip_nodes", "node '" + *twice +
                                     "' appears twice (rotor, blade tip and casing nodes must differ)");
  }
  // The normal law: the penalty k E+, or a blade_law and/or a liner (liner_case.hpp).
  StageGeometry g;
  g.blades = s.blades;
  for (const TipPointParams& pt : s.points) {
    g.names.push_back(pt.name);
    g.radius.push_back(pt.radius);
    g.angle.push_back(pt.angle);
    g.axial.push_back(pt.axial);
  }
  g.clearance = s.clearance;
  g.stiffness = p.has("stiffness") ? p.number("stiffness") : 0.0;
  g.friction = p.number("friction");
  s.law = read_tip_law(p, g);
  s.friction.sense =
      p.string("friction_sense") == "rotation" ? FrictionSense::rotation : FrictionSense::sliding;
  s.friction.slip_velocity = p.number("slip_velocity");
  s.type = "tip_contact";
  return make_tip_contact(s);
}

}  // namespace

const ElementDeclaration& tip_contact_declaration() {
  static const ElementDeclaration d{
      .table = {.name = "tip_contact",
                .summary = "a stage of N blades with contact points on their tips (rigid virtual "
                           "or dynamic reduced blades, lean, hade) against a profiled rigid casing, "
                           "a flexible ring or a casing centre node, with the exact tip geometry",
                .header = "tip_contact.hpp",
                .keys = detail::with_casing_keys(
                    {{.name = "blades",
                          .kind = KeyKind::integer,
                          .range = decl::at_least(1),
                          .meaning = "number of blades N, evenly spaced"},
                         {.name = "blade_angle",
                          .kind = KeyKind::number,
                          .fallback = decl::value(0.0),
                          .unit = "rad",
                          .range = decl::finite(),
                          .meaning = "angle of blade 1 relative to theta"},
                         {.name = "points",
                          .kind = KeyKind::tables,
                          .constraint = ">= 1",
                          .meaning = "the contact points of every blade's tip, [{ name, angle, "
                                     "axial, radius, weights }, ...]",
                          .items = &point_declaration()},
                         {.name = "clearance",
                          .kind = KeyKind::number,
                          .unit = "m",
                          .range = decl::non_negative(),
                          .meaning = "nominal radial clearance c0 at each point's station"},
                         {.name = "stiffness",
                          .kind = KeyKind::number,
                          .fallback = decl::absent("required unless blade_law gives it"),
                          .unit = "N/m",
                          .range = decl::positive(),
                          .meaning = "contact stiffness k per point (penalty P = k E+; with dynamic "
                                     "blades the tip's contact spring, not the blade's radial stiffness)"},
                         {.name = "blade_law",
                          .kind = KeyKind::table,
                          .fallback = decl::absent("none: the penalty k E+"),
                          .meaning = "the blade radial law (Fig 3: loading/unloading curves, "
                                     "plasticity), liner_case.hpp",
                          .items = &blade_law_declaration()},
                         {.name = "liner",
                          .kind = KeyKind::table,
                          .fallback = decl::absent("none: the bare casing"),
                          .meaning = "an abradable liner, one track per point (eq 8, wear cells, "
                                     "wipeout), liner_case.hpp",
                          .items = &liner_declaration()},
                         {.name = "friction",
                          .kind = KeyKind::number,
                          .fallback = decl::value(0.0),
                          .range = decl::non_negative(),
                          .meaning = "Coulomb coefficient mu at the tips"},
                         {.name = "friction_sense",
                          .kind = KeyKind::string,
                          .fallback = decl::value("sliding"),
                          .choices = {"sliding", "rotation"},
                          .meaning = "sliding: regularised Coulomb on the tip's sliding velocity "
                                     "(Omega R + relative tip motion, in-plane and axial); rotation: "
                                     "fixed sense sign(Omega)"},
                         {.name = "slip_velocity",
                          .kind = KeyKind::number,
                          .fallback = decl::value(1e-3),
                          .unit = "m/s",
                          .range = decl::positive(),
                          .meaning = "regularisation velocity of the sliding law"},
                         {.name = "lean",
                          .kind = KeyKind::number,
                          .fallback = decl::value(0.0),
                          .unit = "rad",
                          .range = decl::between(-kMaxAngle, kMaxAngle, false, false,
                                                 "within +-80 deg (+-1.396 rad)"),
                          .meaning = "blade lean psi, set at the start and carried with the blade "
                                     "(> 0: the tip digs in as it moves forward)"},
                         {.name = "hade",
                          .kind = KeyKind::number,
                          .fallback = decl::value(0.0),
                          .unit = "rad",
                          .range = decl::between(-kMaxAngle, kMaxAngle, false, false,
                                                 "within +-80 deg (+-1.396 rad)"),
                          .meaning = "casing hade alpha (> 0: the radius grows downstream, +z)"},
                         {.name = "rotor",
                          .kind = KeyKind::node,
                          .fallback = decl::absent("none: blades on a rigid shaft"),
                          .constraint = "has x, y DOFs; z, rx, ry used when present",
                          .meaning = "the rotor centreline node"},
                         {.name = "tip_nodes",
                          .kind = KeyKind::nodes,
                          .fallback = decl::absent("none: rigid virtual blades"),
                          .constraint = "blade by blade, the same count for every blade (<= 8), "
                                        "each with x, y DOFs (z used when present)",
                          .meaning = "the reduced blades' tip nodes (blade partitions in M and K)"},
                         {.name = "blade_frame",
                          .kind = KeyKind::string,
                          .fallback = decl::value("assembly"),
                          .choices = {"assembly", "local"},
                          .meaning = "the tip nodes' model frame: assembly (blade k modelled at its "
                                     "angle in the disk) or local (every blade with x radial, y "
                                     "tangential, z axial)"}},
                    ">= 3 nodes with x, y DOFs (z used when present)",
                    {{.name = "casing_node",
                          .kind = KeyKind::node,
                          .fallback = decl::absent("none"),
                          .constraint = "has x, y DOFs (z used when present)",
                          .meaning = "a casing centre node (instead of a ring): the casing moves "
                                     "rigidly with it"}}),
                .rules = {"give either profile or profiles",
                          "give either ring_nodes or casing_node",
                          "give either ring_angles or ring_start (with ring_nodes)",
                          "a rotor node or tip nodes (or both)",
                          "rotor, tip and casing nodes all differ"},
                .probes = "per blade k and point P: blade<k>.P.force (N), blade<k>.P.incursion (m), "
                          "blade<k>.P.contact (0/1), blade<k>.P.friction (N); with a blade_law or "
                          "liner also blade<k>.P.plastic_set (m), and with a liner "
                          "blade<k>.P.cut (m, the liner cut depth) and blade<k>.P.track_volume "
                          "(m^3, removed from the point's track)",
                .examples = {
                    // Dynamic blades: two tip nodes per blade, LE/MC/TE, lean, hade, a casing node.
                    "blades = 2\nrotor = \"disk\"\ntip_nodes = [\"c1\", \"c2\", \"c3\", \"c4\"]\n"
                    "blade_frame = \"local\"\npoints = [\n"
                    "  { name = \"LE\", angle = 0.0506, axial = -0.015, radius = 0.3, "
                    "weights = [1.0, 0.0] },\n"
                    "  { name = \"MC\", angle = 0.0, axial = 0.0, radius = 0.3, weights = [0.5, 0.5] },\n"
                    "  { name = \"TE\", angle = -0.0506, axial = 0.015, radius = 0.3, "
                    "weights = [0.0, 1.0] },\n]\n"
                    "clearance = 2.0e-5\nstiffness = 5.0e5\nfriction = 0.3\nslip_velocity = 0.01\n"
                    "lean = 0.1\nhade = 0.05\ncasing_node = \"casing\"\n"
                    "profile = { kind = \"ramp\", angle = 0.0, width = 0.35, height = 6.0e-4, "
                    "fall = 0.05 }",
                    // Virtual blades on a flexible ring, fixed friction sense, every profile kind.
                    "blades = 12\nblade_angle = 0.1\nrotor = \"disk\"\npoints = [{ radius = 0.3 }]\n"
                    "clearance = 2.0e-4\nstiffness = 1.0e6\nfriction = 0.15\n"
                    "friction_sense = \"rotation\"\n"
                    "ring_nodes = [\"c1\", \"c2\", \"c3\", \"c4\"]\nring_start = 0.785\n"
                    "profiles = [\n"
                    "  { kind = \"high_spot\", angle = 1.0, width = 0.5, height = 1.0e-4, "
                    "angular_speed = 2.0 },\n"
                    "  { kind = \"segment\", width = 1.0, taper = 0.1, rate = 1.0e-3, start = 0.1, "
                    "height = 1.0e-4 },\n"
                    "  { kind = \"ovality\", lobes = 3, amplitude = 5.0e-5 },\n"
                    "  { kind = \"offset\", dx = 1.0e-5, dy = 0.0, vx = 0.0, vy = 1.0e-4 },\n"
                    "]",
                    "blades = 3\nrotor = \"disk\"\npoints = [{ radius = 0.3, axial = 0.01 }]\n"
                    "clearance = 2.0e-4\nstiffness = 1.0e6\n"
                    "ring_nodes = [\"c1\", \"c2\", \"c3\"]\nring_angles = [0.0, 2.0, 4.0]",
                    // A Fig 3 blade law blended between two speeds, a two-track liner.
                    "blades = 4\nrotor = \"disk\"\npoints = [\n"
                    "  { name = \"LE\", angle = 0.05, axial = -0.01, radius = 0.3 },\n"
                    "  { name = \"TE\", angle = -0.05, axial = 0.01, radius = 0.3 },\n]\n"
                    "clearance = 2.0e-5\nfriction = 0.1\n"
                    "blade_law = { kind = \"plastic\", loading = [0.0, 0.0, 1.0e-4, 1.0e3, 3.0e-4, "
                    "1.5e3], unloading = [0.0, 0.0, 1.0e-4, 1.6e3], loading_high = [0.0, 0.0, "
                    "1.0e-4, 1.2e3, 3.0e-4, 1.8e3], unloading_high = [0.0, 0.0, 1.0e-4, 1.9e3], "
                    "omega_low = 50.0, omega_high = 200.0 }\n"
                    "liner = { cells = 360, depth = 2.0e-3, cut_law = [50.0, 0.0, 450.0, 4.0e-5], "
                    "friction_wear = 0.15, friction_casing = 0.3, density = 1500.0, width = [0.01, "
                    "0.012], smoothing_linear = 0.5, smoothing_cubic = 0.1, consumed_depth = "
                    "1.0e-8, tip_wear_ratio = 0.1 }",
                    // Curves and the wipeout force from files (relative to the case file), the
                    // blade law started from a rubtm blade_history.csv.
                    "blades = 3\nrotor = \"disk\"\npoints = [{ radius = 0.3 }]\nclearance = 2.0e-5\n"
                    "blade_law = { loading_file = \"blade_loading.csv\", unloading_file = "
                    "\"blade_unloading.csv\", loading_high_file = \"blade_loading.csv\", "
                    "unloading_high_file = \"blade_unloading.csv\", omega_high = 300.0, "
                    "history_file = \"blade_history.csv\", history_element = 1 }\n"
                    "liner = { cells = 72, depth = 1.0e-3, cut_law_file = \"liner_cut.csv\", "
                    "width = 0.01, density = 1500.0, stagger = 0.3, wipeout_table = "
                    "\"wipeout.csv\" }",
                    // A linear blade on a frozen liner read from a rubtm wear.csv (rubhb).
                    "blades = 3\nrotor = \"disk\"\npoints = [{ radius = 0.3 }]\nclearance = 2.0e-5\n"
                    "blade_law = { kind = \"linear\", stiffness = 1.0e6 }\n"
                    "liner = { cells = 72, depth = 1.0e-3, cut_stiffness = 1.0e7, threshold = 20.0, "
                    "width = 0.01, wipeout_only = true, frozen = true, wear_file = \"wear.csv\", "
                    "wear_time = 0.5, wear_element = 1 }"}},
      .build = build};
  return d;
}

}  // namespace rub
