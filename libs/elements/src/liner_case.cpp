// The blade_law and liner tables of a stage element: declarations, the builder
// of the stage's normal law, and the wear.csv reader (liner_case.hpp).
#include "rub/elements/liner_case.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include "element_support.hpp"
#include "rub/elements/blade_history_file.hpp"
#include "rub/elements/contact_kernel.hpp"
#include "rub/model/input_file.hpp"
#include "table_file.hpp"

namespace rub {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

KeyDeclaration curve_key(std::string name, std::string what) {
  return {.name = std::move(name),
          .kind = KeyKind::numbers,
          .fallback = decl::absent("none"),
          .range = decl::finite(),
          .constraint = "flat pairs [x0, y0, x1, y1, ...], >= 2 rows",
          .meaning = std::move(what)};
}
KeyDeclaration curve_file_key(std::string name, std::string what) {
  return {.name = std::move(name),
          .kind = KeyKind::path,
          .fallback = decl::absent("none"),
          .constraint = "CSV of two columns, optional header row",
          .meaning = std::move(what)};
}

// A curve from `key` (inline pairs) or `key_file` (CSV); nullopt when neither.
std::optional<CurveTable> read_curve(const DeclaredParams& p, const std::string& key) {
  const std::string file_key = key + "_file";
  const std::string label = p.where() + "." + key;
  if (p.has(key) && p.has(file_key))
    throw p.error(file_key, "give either " + key + " or " + file_key);
  if (p.has(file_key)) return read_curve_table(p.path(file_key), label);
  if (!p.has(key)) return std::nullopt;
  const std::vector<double> flat = p.numbers(key);
  if (flat.size() % 2 != 0 || flat.size() < 4)
    throw p.error(key, "needs flat pairs [x0, y0, x1, y1, ...] of at least 2 rows");
  std::vector<double> x, y;
  for (std::size_t i = 0; i < flat.size(); i += 2) x.push_back(flat[i]), y.push_back(flat[i + 1]);
  return inline_curve_table(std::move(x), std::move(y), label);
}

CurveTable required_curve(const DeclaredParams& p, const std::string& key) {
  auto c = read_curve(p, key);
  if (!c) throw p.error(key, "is required (or " + key + "_file)");
  return *c;
}

std::shared_ptr<const RadialLaw> read_blade_law(const DeclaredParams& p, double stiffness) {
  const std::string kind = p.string("kind");
  if (kind == "linear") {
    const double k = p.has("stiffness") ? p.number("stiffness") : stiffness;
    if (!(k > 0.0)) throw p.error("stiffness", "is required for a linear blade law (> 0)");
    return std::make_shared<LinearPenaltyLaw>(k, p.where());
  }
  PlasticRadialLawParams s;
  s.where = p.where();
  s.loading = required_curve(p, "loading");
  s.unloading = required_curve(p, "unloading");
  s.loading_high = read_curve(p, "loading_high");
  s.unloading_high = read_curve(p, "unloading_high");
  if (s.loading_high.has_value() != s.unloading_high.has_value())
    throw p.error(s.loading_high ? "unloading_high" : "loading_high",
                  "the second speed needs both curves");
  if (s.loading_high) {
    s.omega_0 = p.number("omega_low");
    s.omega_1 = p.number("omega_high");
    if (!(s.omega_1 > s.omega_0)) throw p.error("omega_high", "must be > omega_low");
  }
  return std::make_shared<PlasticRadialLaw>(s);
}

// The element's number from "[element 3]"; 0 when absent.
int element_number(const std::string& where) {
  const auto k = where.find("element ");
  if (k == std::string::npos) return 0;
  return std::atoi(where.c_str() + k + 8);
}

}  // namespace

const TableDeclaration& blade_law_declaration() {
  static const TableDeclaration d{
      .name = "blade law",
      .summary = "the blade's radial load-deflection law at each contact point (paper Fig 3)",
      .header = "blade_law.hpp",
      .keys = {{.name = "kind",
                .kind = KeyKind::string,
                .fallback = decl::value("plastic"),
                .choices = {"linear", "plastic"},
                .meaning = "linear: P = k e+; plastic: loading and unloading curves, the plastic "
                           "set re-datumed through the peak"},
               {.name = "stiffness",
                .kind = KeyKind::number,
                .fallback = decl::absent("the element's stiffness"),
                .unit = "N/m",
                .range = decl::positive(),
                .meaning = "linear: the contact spring k"},
               curve_key("loading", "plastic: loading curve P = L(e), (m, N) pairs from (0, 0)"),
               curve_file_key("loading_file", "plastic: the loading curve from a CSV file"),
               curve_key("unloading", "plastic: unloading curve re-datumed to the origin, P = U(s), "
                                      "increasing, stiffer than L at equal load"),
               curve_file_key("unloading_file", "plastic: the unloading curve from a CSV file"),
               curve_key("loading_high", "plastic: the loading curve at omega_high (square-law "
                                         "blend between the two speeds)"),
               curve_file_key("loading_high_file", "plastic: loading_high from a CSV file"),
               curve_key("unloading_high", "plastic: the unloading curve at omega_high"),
               curve_file_key("unloading_high_file", "plastic: unloading_high from a CSV file"),
               {.name = "omega_low",
                .kind = KeyKind::number,
                .fallback = decl::value(0.0),
                .unit = "rad/s",
                .range = decl::non_negative(),
                .meaning = "the speed of loading/unloading (with the *_high curves)"},
               {.name = "omega_high",
                .kind = KeyKind::number,
                .fallback = decl::absent("required with the *_high curves"),
                .unit = "rad/s",
                .range = decl::positive(),
                .meaning = "the speed of loading_high/unloading_high; outside [omega_low, "
                           "omega_high] the nearest pair"},
               {.name = "history_file",
                .kind = KeyKind::path,
                .fallback = decl::absent("none: a virgin blade"),
                .constraint = "a rubtm blade_history.csv matching this stage",
                .meaning = "plastic: the committed state to start from (plastic set, peak, tip "
                           "wear per point), as rubtm writes it; rubhb marches the plasticity "
                           "from it"},
               {.name = "history_element",
                .kind = KeyKind::integer,
                .fallback = decl::absent("this element's number"),
                .range = decl::at_least(1),
                .meaning = "which element's rows of history_file"}},
      .rules = {"plastic: loading and unloading are required (inline or *_file)",
                "give either a curve or its *_file, not both",
                "the unloading curve reaches the largest load of the loading curve",
                "history_file: kind = plastic only; a row for every point of the stage"}};
  return d;
}

const TableDeclaration& liner_declaration() {
  static const TableDeclaration d{
      .name = "liner",
      .summary = "an abradable liner of wear cells, one track per contact point (paper eq 8, "
                 "Figs 4-7), and the wipeout force (Fig 6)",
      .header = "liner_track.hpp",
      .keys = {{.name = "cells",
                .kind = KeyKind::integer,
                .range = decl::at_least(2),
                .constraint = ">= 2 per blade",
                .meaning = "cells N_c per track"},
               {.name = "depth",
                .kind = KeyKind::number,
                .unit = "m",
                .range = decl::non_negative(),
                .meaning = "liner depth d0 (its surface at R_p + clearance, the casing d0 behind)"},
               curve_key("cut_law", "cut depth against load, (N, m) pairs; the first row (P0, 0) "
                                    "gives the no-wear threshold"),
               curve_file_key("cut_law_file", "the cut law from a CSV file"),
               {.name = "cut_stiffness",
                .kind = KeyKind::number,
                .fallback = decl::absent("none"),
                .unit = "N/m",
                .range = decl::positive(),
                .meaning = "a linear cut law delta = (P - threshold)/cut_stiffness instead"},
               {.name = "threshold",
                .kind = KeyKind::number,
                .fallback = decl::value(0.0),
                .unit = "N",
                .range = decl::non_negative(),
                .meaning = "no-wear threshold P0 of the linear cut law"},
               {.name = "friction_wear",
                .kind = KeyKind::number,
                .fallback = decl::value(0.0),
                .range = decl::non_negative(),
                .meaning = "Coulomb mu_w while the tip cuts the liner"},
               {.name = "friction_casing",
                .kind = KeyKind::number,
                .fallback = decl::absent("friction_wear"),
                .range = decl::non_negative(),
                .meaning = "Coulomb mu_c of the direct casing load where the liner is consumed"},
               {.name = "density",
                .kind = KeyKind::number,
                .fallback = decl::value(0.0),
                .unit = "kg/m^3",
                .range = decl::non_negative(),
                .meaning = "liner density rho_L: removed mass and the wipeout force (0: none)"},
               {.name = "width",
                .kind = KeyKind::number_or_numbers,
                .unit = "m",
                .range = decl::positive(),
                .constraint = "one, or one per point",
                .meaning = "axial track width b_p (volumes, wipeout)"},
               {.name = "smoothing_linear",
                .kind = KeyKind::number,
                .fallback = decl::value(1.0),
                .range = decl::between(0.0, 1.0, true, false, "in (0, 1]"),
                .meaning = "eta_L: fraction of the last cell over which the force ramps to the "
                           "next cell's wear"},
               {.name = "smoothing_cubic",
                .kind = KeyKind::number,
                .fallback = decl::value(0.05),
                .range = decl::between(0.0, 1.0, true, false, "in (0, 1]"),
                .meaning = "eps: fraction of the cell over which the friction turns from mu_w to "
                           "mu_c at a consumed cell (C1 cubic)"},
               {.name = "consumed_depth",
                .kind = KeyKind::number,
                .fallback = decl::absent("1e-9 depth"),
                .unit = "m",
                .range = decl::non_negative(),
                .meaning = "remaining depth below which a cell counts as consumed"},
               {.name = "tip_wear_ratio",
                .kind = KeyKind::number,
                .fallback = decl::value(0.0),
                .range = decl::non_negative(),
                .meaning = "tip wear: while on the casing the tip shortens to this ratio of the "
                           "deepest casing interference (the paper gives no law; 0: off)"},
               {.name = "wipeout_only",
                .kind = KeyKind::boolean,
                .fallback = decl::value(false),
                .meaning = "no penetration or friction forces, only wipeout; the tip cuts freely "
                           "(the paper's full chord example)"},
               {.name = "stagger",
                .kind = KeyKind::number,
                .fallback = decl::absent("from the first and last points, tan(beta) = R dphi/dz "
                                         "(0 for one point)"),
                .unit = "rad",
                .range = decl::between(-0.5 * std::numbers::pi, 0.5 * std::numbers::pi, true,
                                       false, "in (-pi/2, pi/2]"),
                .meaning = "blade stagger beta from the axial direction (wipeout direction)"},
               {.name = "wipeout_table",
                .kind = KeyKind::path,
                .fallback = decl::absent("none: the formula"),
                .constraint = "first row: label, speeds (m/s); rows: depth (m), forces (N)",
                .meaning = "measured wipeout force against cut depth and tip speed"},
               {.name = "frozen",
                .kind = KeyKind::boolean,
                .fallback = decl::value(false),
                .meaning = "nothing is removed, no wipeout: the liner is a surface at the given "
                           "wear (rubhb freezes every liner)"},
               {.name = "wear_file",
                .kind = KeyKind::path,
                .fallback = decl::absent("none: a virgin liner"),
                .constraint = "a rubtm wear.csv matching this liner",
                .meaning = "the wear to start from (the frozen profile of rubhb)"},
               {.name = "wear_time",
                .kind = KeyKind::number,
                .fallback = decl::absent("the last snapshot"),
                .unit = "s",
                .range = decl::finite(),
                .meaning = "which snapshot of wear_file"},
               {.name = "wear_element",
                .kind = KeyKind::integer,
                .fallback = decl::absent("this element's number"),
                .range = decl::at_least(1),
                .meaning = "which element's wear in wear_file"}},
      .rules = {"give at most one of cut_law, cut_law_file, cut_stiffness (none: never cut)",
                "cells >= 2 per blade; a segment taper of at least 2 cells",
                "rubhb freezes a liner at its given wear (wear_file, else virgin) and says so in "
                "its notes"}};
  return d;
}

std::shared_ptr<const TipNormalLaw> read_tip_law(const DeclaredParams& element,
                                                 const StageGeometry& g) {
  const bool has_blade = element.has("blade_law"), has_liner = element.has("liner");
  if (!has_blade && !has_liner) {
    if (!(g.stiffness > 0.0)) throw element.error("stiffness", "is required (> 0)");
    return std::make_shared<PenaltyLaw>(g.stiffness, g.friction, element.where());
  }
  LinerLawParams s;
  s.where = element.where();
  s.blades = g.blades;
  s.points = static_cast<int>(g.names.size());
  s.friction = g.friction;
  if (has_blade) {
    const DeclaredParams b = element.table("blade_law");
    s.blade = read_blade_law(b, g.stiffness);
    if (b.has("history_file")) {
      if (!s.blade->has_history())
        throw b.error("history_file", "needs kind = \"plastic\" (a linear law has no history)");
      BladeHistoryFileSpec f;
      f.file = b.path("history_file");
      f.key = b.where() + ".history_file";
      f.element = b.has("history_element") ? static_cast<int>(b.integer("history_element"))
                                           : (g.element > 0 ? g.element : element_number(b.where()));
      for (int k = 0; k < g.blades; ++k)
        for (const std::string& name : g.names)
          f.points.push_back("blade" + std::to_string(k + 1) + (name.empty() ? "" : "." + name));
      double t = 0.0;
      s.initial_blade = read_blade_history(f, &t);
      s.initial_blade_source = "the blade-law history of " + f.file.string() + " (element " +
                               std::to_string(f.element) + ", t = " + detail::format_number(t) + " s)";
    }
  } else {
    if (!(g.stiffness > 0.0)) throw element.error("stiffness", "is required without a blade_law");
    s.blade = std::make_shared<LinearPenaltyLaw>(g.stiffness, element.where());
  }
  if (!has_liner) return std::make_shared<LinerLaw>(s);

  const DeclaredParams p = element.table("liner");
  const long cells = p.integer("cells");
  if (cells < 2L * g.blades)
    throw p.error("cells", "must be >= 2 per blade (" + std::to_string(2 * g.blades) + ")");
  CutLaw cut;
  const int laws = int(p.has("cut_law")) + int(p.has("cut_law_file")) + int(p.has("cut_stiffness"));
  if (laws > 1) throw p.error("cut_stiffness", "give at most one of cut_law, cut_law_file, cut_stiffness");
  if (p.has("cut_stiffness"))
    cut = CutLaw::linear(p.number("threshold"), p.number("cut_stiffness"), p.where());
  else if (auto table = read_curve(p, "cut_law"))
    cut = CutLaw(*table);
  std::vector<double> widths = p.numbers("width");
  if (widths.size() == 1) widths.assign(g.names.size(), widths[0]);
  if (widths.size() != g.names.size())
    throw p.error("width", "needs one width, or one per point (" + std::to_string(g.names.size()) + ")");
  const double mu_w = p.number("friction_wear");
  const double mu_c = p.has("friction_casing") ? p.number("friction_casing") : mu_w;
  double stagger = 0.0;
  if (p.has("stagger")) {
    stagger = p.number("stagger");
  } else if (g.names.size() > 1) {
    const std::size_t te = g.names.size() - 1;
    stagger = stagger_from_points(g.radius[0], g.angle[0], g.angle[te], g.axial[0], g.axial[te]);
  }
  WipeoutParams w;
  w.density = p.number("density");
  w.stagger = stagger;
  w.where = p.where();
  if (p.has("wipeout_table")) {
    w.use_table = true;
    w.table = read_wipeout_table(p.path("wipeout_table"), p.where() + ".wipeout_table");
  }
  for (std::size_t i = 0; i < g.names.size(); ++i) {
    LinerTrackParams t;
    t.name = g.names[i].empty() ? "track" : g.names[i];
    t.cells = static_cast<int>(cells);
    t.blades = g.blades;
    t.depth = p.number("depth");
    t.radius = g.radius[i] + g.clearance;
    t.width = widths[i];
    t.density = w.density;
    t.friction_wear = mu_w;
    t.friction_casing = mu_c;
    t.smoothing_linear = p.number("smoothing_linear");
    t.smoothing_cubic = p.number("smoothing_cubic");
    t.consumed_depth = p.has("consumed_depth") ? p.number("consumed_depth") : -1.0;
    t.tip_wear_ratio = p.number("tip_wear_ratio");
    t.wipeout_only = p.boolean("wipeout_only");
    t.frozen = p.boolean("frozen");
    t.cut = cut;
    t.where = p.where();
    s.tracks.push_back(t);
    w.width = widths[i];
    s.wipeout.push_back(w);
  }
  if (p.has("wear_file")) {
    WearFileSpec f;
    f.file = p.path("wear_file");
    f.key = p.where() + ".wear_file";
    f.element = p.has("wear_element") ? static_cast<int>(p.integer("wear_element"))
                                      : (g.element > 0 ? g.element : element_number(p.where()));
    if (p.has("wear_time")) f.time = p.number("wear_time");
    for (const auto& t : s.tracks) f.tracks.push_back(t.name);
    f.cells = static_cast<int>(cells);
    f.depth = p.number("depth");
    double t = 0.0;
    s.initial_wear = read_wear_file(f, &t);
    s.initial_wear_source = "the wear of " + f.file.string() + " (element " +
                            std::to_string(f.element) + ", t = " + detail::format_number(t) + " s)";
  }
  return std::make_shared<LinerLaw>(s);
}

std::vector<std::vector<double>> read_wear_file(const WearFileSpec& spec, double* time) {
  const std::string file = spec.file.string();
  check_input_file(spec.file, kMaxTableFileBytes, "wear file");
  std::ifstream in(spec.file);
  if (!in) throw input_error(file, 0, spec.key + ": cannot open the wear file");
  // Only the snapshot in use is kept (the given time, or the latest so far), so
  // memory stays one liner's cells however long the file is.
  const auto same_time = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b)); };
  const auto tracks = spec.tracks.size();
  const auto cells = std::size_t(std::max(spec.cells, 0));
  std::vector<std::vector<double>> out(tracks, std::vector<double>(cells, -1.0));
  std::vector<std::vector<long>> where(tracks, std::vector<long>(cells, 0));
  bool any = false;  // a row of the element at the snapshot's time
  double t_use = spec.time ? *spec.time : 0.0;  // without a time: that of the first row, then the latest
  std::string line;
  long no = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    {
      std::string cur;
      for (char c : line) {
        if (c == ',') f.push_back(cur), cur.clear();
        else cur += c;
      }
      f.push_back(cur);
    }
    if (!header) {
      if (line != "t,element,track,cell,angle,wear")
        throw input_error(file, no, spec.key + ": expected the header t,element,track,cell,angle,wear");
      header = true;
      continue;
    }
    if (f.size() != 6) throw input_error(file, no, spec.key + ": expected 6 fields");
    double t = 0, el = 0, cell = 0, angle = 0, wear = 0;
    if (!detail::parse_double(f[0], &t) || !detail::parse_double(f[1], &el) ||
        !detail::parse_double(f[3], &cell) || !detail::parse_double(f[4], &angle) ||
        !detail::parse_double(f[5], &wear))
      throw input_error(file, no, spec.key + ": a field is not a number");
    if (el != static_cast<double>(spec.element)) continue;
    if (spec.time && !same_time(t, *spec.time)) continue;
    const auto it = std::find(spec.tracks.begin(), spec.tracks.end(), f[2]);
    if (it == spec.tracks.end())
      throw input_error(file, no, spec.key + ": track '" + f[2] + "' is not a contact point of element " +
                                      std::to_string(spec.element));
    if (!(cell >= 0 && cell < spec.cells && cell == std::floor(cell)))
      throw input_error(file, no, spec.key + ": cell " + f[3] + " is not in [0, " +
                                      std::to_string(spec.cells) + ") (the liner has " +
                                      std::to_string(spec.cells) + " cells)");
    const double centre = (cell + 0.5) * kTwoPi / spec.cells;
    if (std::abs(angle - centre) > 1e-6 * kTwoPi / spec.cells)
      throw input_error(file, no, spec.key + ": angle " + f[4] + " is not the centre of cell " + f[3] +
                                      " of " + std::to_string(spec.cells));
    if (!(wear >= 0.0 && wear <= spec.depth * (1.0 + 1e-12)))
      throw input_error(file, no, spec.key + ": wear " + f[5] + " outside [0, depth]");
    if (!spec.time && (!any || !same_time(t, t_use))) {
      if (any && t < t_use) continue;  // an earlier snapshot
      t_use = t;                // a later one: start again
      for (auto& track : out) std::fill(track.begin(), track.end(), -1.0);
    }
    const auto k = std::size_t(it - spec.tracks.begin());
    const auto j = std::size_t(cell);
    if (out[k][j] >= 0.0)
      throw input_error(file, no, spec.key + ": cell " + std::to_string(j) + " twice (also on line " +
                                      std::to_string(where[k][j]) + ")");
    out[k][j] = std::min(wear, spec.depth);
    where[k][j] = no;
    any = true;
  }
  if (!header) throw input_error(file, no, spec.key + ": empty wear file");
  if (time) *time = t_use;
  for (std::size_t k = 0; k < out.size(); ++k)
    for (std::size_t j = 0; j < cells; ++j)
      if (out[k][j] < 0.0)
        throw input_error(file, no, spec.key + ": no wear for element " + std::to_string(spec.element) +
                                        " track " + spec.tracks[k] + " cell " + std::to_string(j) +
                                        (any ? " at t = " + detail::format_number(t_use) : ""));
  return out;
}

}  // namespace rub
