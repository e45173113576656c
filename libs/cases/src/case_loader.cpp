// load_case: TOML case file -> checked Case (rub/cases/case.hpp).

#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "harmonic_periodic.hpp"
#include "model_section.hpp"
#include "overrides.hpp"
#include "rub/cases/case.hpp"
#include "rub/cases/output_folder.hpp"
#include "rub/cases/version.hpp"
#include "rub/elements/factory.hpp"
#include "rub/model/input_file.hpp"
#include "settings.hpp"
#include "toml_params.hpp"
#include "toml_writer.hpp"

namespace rub {
namespace detail {
namespace {

// Reads { "disk.x" = 1e-4, ... } (or the nested form disk = { x = 1e-4 }) into out.
void read_dof_values(const TomlParams& t, const std::string& prefix, const LinearModel& model,
                     Eigen::VectorXd* out) {
  for (const std::string& key : t.keys()) {
    const toml::node* n = t.node(key);
    const std::string label = prefix.empty() ? key : prefix + "." + key;
    if (n->is_table()) {
      read_dof_values(t.child(key), label, model, out);
      continue;
    }
    const auto row = model.dofs().find(label);
    if (!row) throw t.error(key, "'" + label + "' is not a DOF of the model");
    const double x = t.number(key);
    if (!std::isfinite(x)) throw t.error(key, "must be finite");
    (*out)(*row) = x;
  }
}

Channel parse_channel(const TomlParams& out, const std::string& label, const Case& c) {
  Channel ch;
  ch.label = label;
  const auto colon = label.find(':');
  if (label.rfind("element.", 0) == 0 && colon != std::string::npos) {
    const std::string number = label.substr(8, colon - 8);
    const std::string probe = label.substr(colon + 1);
    size_t k = 0;
    try {
      k = std::stoul(number);
    } catch (const std::exception&) {
      throw out.error("channels", "channel '" + label + "': expected element.N:probe");
    }
    if (k < 1 || k > c.elements.size())
      throw out.error("channels", "channel '" + label + "': there are " +
                                      std::to_string(c.elements.size()) + " [[element]] tables");
    const auto names = c.elements[k - 1]->probe_names();
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i] == probe) {
        ch.kind = Channel::Kind::probe;
        ch.element = k - 1;
        ch.probe = i;
        return ch;
      }
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw out.error("channels", "channel '" + label + "': element " + std::to_string(k) + " (" +
                                    c.element_types[k - 1] + ") has no probe '" + probe +
                                    "'; its probes: " + (list.empty() ? "none" : list));
  }
  std::string dof = label;
  if (colon != std::string::npos) {
    const std::string what = label.substr(colon + 1);
    dof = label.substr(0, colon);
    if (what == "v") ch.kind = Channel::Kind::velocity;
    else if (what != "q")
      throw out.error("channels", "channel '" + label + "': after ':' expected q or v");
  }
  const auto row = c.model->dofs().find(dof);
  if (!row) throw out.error("channels", "channel '" + label + "': no DOF '" + dof + "' in the model");
  ch.dof = *row;
  return ch;
}

void bind_output(const TomlParams& out, const std::string& stem, Case* c) {
  toml::table& t = *out.raw();
  if (!t.contains("dir")) t.insert("dir", "out/" + stem);
  c->output.dir = out.path("dir");
  c->output.interval = out.number_or("interval", c->timedomain.dt_max);
  if (!(c->output.interval > 0.0) || !std::isfinite(c->output.interval))
    throw out.error("interval", "must be > 0");
  if (!t.contains("channels")) {
    toml::array all;
    for (Index i = 0; i < c->model->size(); ++i) all.push_back(c->model->dofs().label(i));
    t.insert("channels", std::move(all));
  }
  std::vector<std::string> labels = out.strings("channels");
  if (out.boolean_or("probes", false)) {
    for (size_t e = 0; e < c->elements.size(); ++e)
      for (const auto& name : c->elements[e]->probe_names()) {
        const std::string l = "element." + std::to_string(e + 1) + ":" + name;
        if (std::find(labels.begin(), labels.end(), l) == labels.end()) labels.push_back(l);
      }
  }
  for (const auto& l : labels) {
    for (const auto& ch : c->output.channels)
      if (ch.label == l) throw out.error("channels", "channel '" + l + "' is listed twice");
    c->output.channels.push_back(parse_channel(out, l, *c));
  }
  c->output.points = out.boolean_or("points", false);
  if (!t.contains("fft_channels")) t.insert("fft_channels", toml::array{});
  c->output.fft_channels = out.strings("fft_channels");
  for (const auto& f : c->output.fft_channels)
    if (std::find(labels.begin(), labels.end(), f) == labels.end())
      throw out.error("fft_channels", "'" + f + "' is not one of the history channels");
  c->output.fft_start = out.number_or("fft_start", 0.0);
  if (!(c->output.fft_start >= 0.0)) throw out.error("fft_start", "must be >= 0");
  if (c->duration > 0.0 && !c->output.fft_channels.empty() && !(c->output.fft_start < c->duration))
    throw out.error("fft_start", "must be < the duration (" + format_value(toml::value<double>(c->duration)) + " s)");
  c->output.fft_end = out.number_or("fft_end", c->duration);
  if (c->duration > 0.0 && !c->output.fft_channels.empty() &&
      !(c->output.fft_end > c->output.fft_start && c->output.fft_end <= c->duration * (1 + 1e-12)))
    throw out.error("fft_end", "must be in (fft_start, duration]");
  // fft.csv reads its window of history.csv into memory: bound it before the run.
  constexpr double kMaxFftRows = 67108864.0;  // 2^26 samples, 512 MiB per channel
  if (!c->output.fft_channels.empty() && c->output.interval > 0.0 &&
      (c->output.fft_end - c->output.fft_start) / c->output.interval > kMaxFftRows)
    throw out.error("fft_channels", "the fft window [fft_start, fft_end] holds more than 2^26 = "
                                    "67108864 history rows: raise interval or shorten the window");
  c->output.fft_window = out.string_or("fft_window", "hann");
  if (c->output.fft_window != "hann" && c->output.fft_window != "none")
    throw out.error("fft_window", "expected hann or none");
  const double every = c->duration > 0.0 ? c->duration / 10.0 : 1.0;
  c->output.checkpoint_interval = out.number_or("checkpoint_interval", every);
  if (!(c->output.checkpoint_interval > 0.0)) throw out.error("checkpoint_interval", "must be > 0");
  c->output.wear_interval = out.number_or("wear_interval", 0.0);
  if (!(c->output.wear_interval >= 0.0)) throw out.error("wear_interval", "must be >= 0");
  c->output.hdf5 = out.string_or("hdf5", "none");
  if (c->output.hdf5 != "none" && c->output.hdf5 != "both" && c->output.hdf5 != "only")
    throw out.error("hdf5", "expected none, both or only");
}

Case build_case(toml::table& root, CaseContext& ctx, const std::filesystem::path& file,
                const LoadOptions& options) {
  for (const auto& r : options.removals) apply_removal(root, r, ctx);
  for (const auto& o : options.overrides) apply_override(root, o, ctx);
  if (!options.output_dir.empty()) {
    if (!root.contains("output")) root.insert("output", toml::table{});
    toml::table* out = root.get("output")->as_table();
    if (!out) throw InputError(ctx.file + ": [output] must be a table");
    out->insert_or_assign("dir", std::filesystem::absolute(options.output_dir).lexically_normal().string());
    ctx.overrides["output.dir"] = "-o " + options.output_dir.string();
  }

  Case c;
  c.file = file;
  const TomlParams top(&root, "", "", &ctx);
  const std::string stem = file.stem().string();
  c.title = top.string_or("title", stem);

  c.model = build_model(top.child("model"));
  const LinearModel& model = *c.model;
  const Index n = model.size();
  if (model.modulus_coupled())
    c.notes.push_back(
        "[model] modulus: the stiffness couples the " + std::to_string(model.modulus_dof_count()) +
        " DOFs the modulus factor scales to the others; those coupling entries are scaled by "
        "sqrt(E(W)/E0) (K(W) = D K_int(W) D, D = sqrt(E(W)/E0) on the scaled DOFs)");

  if (top.has("damping")) c.damping = make_damping(top.child("damping"), model);

  // [speed] is required: it also sets theta(t) for harmonic forces.
  c.schedule = make_schedule(top.child("speed"), &model);

  c.q0 = Eigen::VectorXd::Zero(n);
  c.v0 = Eigen::VectorXd::Zero(n);
  if (top.has("initial")) {
    const TomlParams init = top.child("initial");
    if (init.has("displacement")) read_dof_values(init.child("displacement"), "", model, &c.q0);
    if (init.has("velocity")) read_dof_values(init.child("velocity"), "", model, &c.v0);
  }

  std::vector<std::string> element_locations;
  if (top.has("element")) {
    for (const TomlParams& e : top.children("element")) {
      element_locations.push_back(e.locate_table());
      c.element_types.push_back(e.string("type"));
      c.elements.push_back(make_element(e, model));
      e.check_unknown();
    }
  }

  for (const char* section : {"timedomain", "harmonic", "output"})
    if (!root.contains(section)) {
      root.insert(section, toml::table{});
      top.allow(section);
    }
  bind_timedomain(top.child("timedomain"), options.purpose, &c.timedomain, &c.duration);
  const TomlParams harmonic = top.child("harmonic");
  bind_harmonic(harmonic, c.schedule->at(0.0).omega, &c.harmonic);
  std::optional<double> freeze_time;
  if (harmonic.has("freeze_time")) {
    freeze_time = harmonic.number("freeze_time");
    if (!std::isfinite(*freeze_time)) throw harmonic.error("freeze_time", "must be finite");
  }
  if (options.purpose == CasePurpose::harmonic)
    make_periodic_for_harmonic(&c, freeze_time, element_locations, top.locate("speed"));
  if (model.speed_dependent() && !c.damping.empty()) {
    std::ostringstream refresh;
    refresh << c.timedomain.omega_refresh;
    const bool current = c.damping[0]->traits().speed == SpeedDependence::refreshed;
    c.notes.push_back(
        current ? "[damping] stiffness = \"current\": C(W) is rebuilt from K(W) at each rubhb "
                  "point; rubtm holds it at the speed of its factorised matrices, rebuilt when W "
                  "moves by more than [timedomain] omega_refresh = " +
                      refresh.str() + " of itself"
                : "[damping]: C is built from K0, the model's stiffness at omega0, and kept at "
                  "every speed while K(W) changes (its ratios drift with the frequencies); "
                  "stiffness = \"current\" rebuilds it from K(W)");
  }
  bind_output(top.child("output"), stem, &c);

  top.check_unknown();
  top.finalize();
  std::ostringstream text;
  text << "# Resolved case (every default filled in, paths absolute), written by "
       << version_string() << "\n# from " << file.string() << "\n";
  text << write_toml(root);
  c.resolved = text.str();
  return c;
}

}  // namespace
}  // namespace detail

std::vector<const Element*> Case::all_elements() const {
  std::vector<const Element*> out;
  for (const auto& d : damping) out.push_back(d.get());
  for (const auto& e : elements) out.push_back(e.get());
  return out;
}

Case load_case_text(const std::string& text, const std::filesystem::path& file,
                    const LoadOptions& options) {
  detail::CaseContext ctx;
  ctx.file = file.string();
  ctx.base = std::filesystem::absolute(file).parent_path();
  toml::table root;
  try {
    root = toml::parse(std::string_view(text), std::string_view(file.string()));
  } catch (const toml::parse_error& e) {
    throw InputError(detail::location(ctx, e.source()) + ": TOML syntax error: " +
                     std::string(e.description()));
  }
  return detail::build_case(root, ctx, file, options);
}

Case load_case(const std::filesystem::path& file, const LoadOptions& options) {
  std::ifstream in(file, std::ios::binary);
  if (!in || std::filesystem::is_directory(file))
    throw InputError(file.string() + ": cannot open the case file");
  check_input_file(file, kMaxCaseFileBytes, "case file");
  std::ostringstream s;
  s << in.rdbuf();
  return load_case_text(s.str(), file, options);
}

std::filesystem::path write_resolved_case(const Case& c, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const std::filesystem::path p = dir / "case.toml";
  write_file_atomically(p, c.resolved);
  return p;
}

}  // namespace rub
