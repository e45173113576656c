// [model]: the reduced linear model, inline or from files (private to libs/cases).
//
// Inline:  mass = [[...], ...], stiffness = [[...], ...], dofs = ["disk.x", ...],
//          optional partitions = ["rotor", ...] (one per DOF).
// Files:   mass = "M.mtx", stiffness = "K.mtx", dofs = "dofs.csv" (.mtx, .op4), or
//          mass = "model.pch" with mass_name = "MAAX" (DMIG; dofs from the cards,
//          or a CSV); op4 files take an optional mass_name / stiffness_name.
//          Assembled by rub::read_model (rub/model/model_files.hpp).
// Speed-dependent stiffness: stiffness1 (as mass and stiffness, stiffness1_name),
//          omega0 (rad/s, default 0), omega1 (rad/s); optional
//          modulus = { omega = [...], factor = [...], partitions = ["blade"] } (E(W)/E0 on
//          the named partitions, default every blade partition), also without stiffness1.
// Inline and file matrices are not mixed in one model.

#include "model_section.hpp"

#include <Eigen/SparseCore>
#include <cmath>

#include "rub/model/model_files.hpp"

namespace rub::detail {
namespace {

std::string lower_extension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

SparseMatrix inline_matrix(const TomlParams& m, const std::string& key) {
  const toml::array* rows = m.node(key)->as_array();
  const auto n = static_cast<Index>(rows->size());
  if (n == 0) throw m.error(key, "the matrix is empty");
  std::vector<Eigen::Triplet<double>> entries;
  for (Index i = 0; i < n; ++i) {
    const toml::array* row = rows->get(static_cast<size_t>(i))->as_array();
    if (!row)
      throw m.error(key, "row " + std::to_string(i + 1) +
                             " is not an array: expected an array of rows [[...], [...]]");
    if (static_cast<Index>(row->size()) != n)
      throw m.error(key, "row " + std::to_string(i + 1) + " has " + std::to_string(row->size()) +
                             " entries; expected " + std::to_string(n) + " (a square matrix)");
    for (Index j = 0; j < n; ++j) {
      const toml::node& e = *row->get(static_cast<size_t>(j));
      double x = 0.0;
      if (auto f = e.as_floating_point()) x = f->get();
      else if (auto k = e.as_integer()) x = static_cast<double>(k->get());
      else
        throw m.error(key, "entry (" + std::to_string(i + 1) + ", " + std::to_string(j + 1) +
                               ") is " + type_name(e) + ": expected a number");
      if (!std::isfinite(x))
        throw m.error(key, "entry (" + std::to_string(i + 1) + ", " + std::to_string(j + 1) +
                               ") is not finite");
      if (x != 0.0) entries.emplace_back(i, j, x);
    }
  }
  SparseMatrix a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  return a;
}

std::filesystem::path existing_file(const TomlParams& m, const std::string& key) {
  const std::filesystem::path p = m.path(key);
  if (!std::filesystem::exists(p)) throw m.error(key, "file not found: " + p.string());
  const std::string ext = lower_extension(p);
  if (ext != ".mtx" && ext != ".pch" && ext != ".dmig" && ext != ".op4")
    throw m.error(key, "unknown matrix file type '" + ext + "': expected .mtx, .op4 or .pch");
  return p;
}

void read_modulus(const TomlParams& m, std::vector<double>* omega, std::vector<double>* factor,
                  std::vector<std::string>* partitions) {
  if (!m.has("modulus")) return;
  const TomlParams mod = m.child("modulus");
  *omega = mod.numbers("omega");
  *factor = mod.numbers("factor");
  if (!mod.has("partitions")) mod.raw()->insert("partitions", toml::array{"blade"});
  *partitions = mod.strings("partitions");
  if (partitions->empty()) throw mod.error("partitions", "must name at least one partition");
  for (const std::string& name : *partitions) {
    int blade = -1;
    if (name != "all" && (name.empty() || !parse_partition(name, &blade)))
      throw mod.error("partitions", "'" + name +
                                        "': expected all, blade (every blade), blade<k>, rotor, "
                                        "casing or other");
  }
  if (omega->size() != factor->size() || omega->empty())
    throw mod.error("factor", "must have one entry per speed in omega");
  for (size_t i = 0; i < factor->size(); ++i) {
    if (!((*factor)[i] > 0.0)) throw mod.error("factor", "entries must be > 0");
    if (i > 0 && !((*omega)[i] > (*omega)[i - 1])) throw mod.error("omega", "must be strictly increasing");
  }
}

void read_speeds(const TomlParams& m, double* omega0, double* omega1) {
  *omega0 = m.number_or("omega0", 0.0);
  *omega1 = m.number("omega1");
  if (!(*omega0 >= 0.0) || !std::isfinite(*omega0)) throw m.error("omega0", "must be >= 0");
  if (!(*omega1 >= 0.0) || !std::isfinite(*omega1)) throw m.error("omega1", "must be >= 0");
  if (*omega1 == *omega0) throw m.error("omega1", "must differ from omega0");
}

// Every matrix a file: read_model places and checks them.
std::unique_ptr<LinearModel> file_model(const TomlParams& m) {
  ModelFiles f;
  f.mass = existing_file(m, "mass");
  f.stiffness = existing_file(m, "stiffness");
  f.mass_name = m.string_or("mass_name", "");
  f.stiffness_name = m.string_or("stiffness_name", "");
  if (m.has("dofs")) {
    if (!m.node("dofs")->is_string())
      throw m.error("dofs", "with matrix files, dofs is a DOF-map CSV file name");
    f.dofs = m.path("dofs");
    if (!std::filesystem::exists(f.dofs)) throw m.error("dofs", "file not found: " + f.dofs.string());
  }
  if (m.has("stiffness1")) {
    if (!m.node("stiffness1")->is_string())
      throw m.error("stiffness1", "must be a file like mass and stiffness");
    f.stiffness1 = existing_file(m, "stiffness1");
    f.stiffness1_name = m.string_or("stiffness1_name", "");
    read_speeds(m, &f.omega0, &f.omega1);
  } else {
    for (const char* key : {"omega0", "omega1", "stiffness1_name"})
      if (m.has(key)) throw m.error(key, "only meaningful with stiffness1 (a second stiffness)");
  }
  read_modulus(m, &f.modulus_omega, &f.modulus_factor, &f.modulus_partitions);
  f.source = m.locate_table() + ": [model]";
  try {
    return std::make_unique<LinearModel>(read_model(f));
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.rfind(f.source, 0) == 0) throw;
    throw InputError(f.source + ": " + what);
  }
}

SparseMatrix matrix(const TomlParams& m, const std::string& key) {
  const toml::node* n = m.node(key);
  if (!n) throw m.error(key, "missing (required here)");
  if (n->is_array()) return inline_matrix(m, key);
  if (n->is_string())
    throw m.error(key, "inline and file matrices cannot be mixed in one model");
  throw m.error(key, "expected an inline matrix [[...], ...] or a file name, got " + type_name(*n));
}

DofMap dof_map(const TomlParams& m, Index n) {
  const toml::node* d = m.node("dofs");
  if (!d) throw m.error("dofs", "missing: a list of DOF labels, one per matrix row");
  DofMap map;
  {
    const std::vector<std::string> labels = m.strings("dofs");
    std::vector<std::string> partitions;
    if (m.has("partitions")) {
      partitions = m.strings("partitions");
      if (partitions.size() != labels.size())
        throw m.error("partitions", "has " + std::to_string(partitions.size()) +
                                        " entries; expected one per DOF (" +
                                        std::to_string(labels.size()) + ")");
    }
    std::vector<DofInfo> infos;
    for (size_t i = 0; i < labels.size(); ++i) {
      auto info = parse_dof_label(labels[i]);
      if (!info)
        throw m.error("dofs", "entry " + std::to_string(i + 1) + " '" + labels[i] +
                                  "' is not a DOF label (node.component with component one of "
                                  "x y z rx ry rz, or q1, q2, ...)");
      if (!partitions.empty()) {
        auto p = parse_partition(partitions[i], &info->blade);
        if (!p)
          throw m.error("partitions", "entry " + std::to_string(i + 1) + " '" + partitions[i] +
                                          "': expected rotor, casing, blade<k> or other");
        info->partition = *p;
      }
      infos.push_back(*info);
    }
    map = DofMap(std::move(infos), m.locate("dofs") + ": [model] dofs");
  }
  if (map.size() != n)
    throw m.error("dofs", "names " + std::to_string(map.size()) + " DOFs but the matrices have " +
                              std::to_string(n) + " rows");
  return map;
}

}  // namespace

std::unique_ptr<LinearModel> build_model(const TomlParams& m) {
  const toml::node* mass_node = m.node("mass");
  if (mass_node && mass_node->is_string()) return file_model(m);
  SparseMatrix mass = matrix(m, "mass");
  SparseMatrix stiffness = matrix(m, "stiffness");
  if (stiffness.rows() != mass.rows())
    throw m.error("stiffness", "is " + std::to_string(stiffness.rows()) + " x " +
                                   std::to_string(stiffness.cols()) + " but mass is " +
                                   std::to_string(mass.rows()) + " x " + std::to_string(mass.cols()));
  DofMap dofs = dof_map(m, mass.rows());

  std::optional<SpeedStiffness> speed;
  SpeedStiffness s;
  read_modulus(m, &s.modulus_omega, &s.modulus_factor, &s.modulus_partitions);
  if (m.has("stiffness1")) {
    s.k1 = matrix(m, "stiffness1");
    if (s.k1.rows() != mass.rows())
      throw m.error("stiffness1", "is " + std::to_string(s.k1.rows()) + " x " +
                                      std::to_string(s.k1.cols()) + " but mass is " +
                                      std::to_string(mass.rows()) + " x " +
                                      std::to_string(mass.cols()));
    read_speeds(m, &s.omega0, &s.omega1);
    speed = std::move(s);
  } else {
    for (const char* key : {"omega0", "omega1"})
      if (m.has(key)) throw m.error(key, "only meaningful with stiffness1 (a second stiffness)");
    if (!s.modulus_omega.empty()) {
      s.k1 = stiffness;  // modulus factor only: K(W) = f_E(W) K0
      s.omega0 = 0.0;
      s.omega1 = 1.0;
      speed = std::move(s);
    }
  }
  const std::string source = m.locate_table() + ": [model]";
  return std::make_unique<LinearModel>(std::move(mass), std::move(stiffness), std::move(dofs),
                                       std::move(speed), source);
}

}  // namespace rub::detail
