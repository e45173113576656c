// [model]: the reduced linear model, inline or from files (private to libs/cases).
//
// Inline:  mass = [[...], ...], stiffness = [[...], ...], dofs = ["disk.x", ...],
//          optional partitions = ["rotor", ...] (one per DOF).
// Files:   mass = "M.mtx", stiffness = "K.mtx", dofs = "dofs.csv" (.mtx, .op4), or
//          mass = "model.pch" with mass_name = "MAAX" (DMIG; dofs from the cards,
//          or a CSV); op4 files take an optional mass_name / stiffness_name.
// Speed-dependent stiffness: stiffness1 (inline or file, stiffness1_name),
//          omega0 (rad/s, default 0), omega1 (rad/s), optional
//          modulus = { omega = [...], factor = [...] }.

#include "model_section.hpp"

#include <Eigen/SparseCore>
#include <cmath>

#include "rub/model/readers.hpp"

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

struct FileMatrix {
  SparseMatrix matrix;
  std::optional<DofMap> dofs;  // DMIG only
};

FileMatrix file_matrix(const TomlParams& m, const std::string& key) {
  const std::filesystem::path p = m.path(key);
  const std::string name_key = key + "_name";
  if (!std::filesystem::exists(p)) throw m.error(key, "file not found: " + p.string());
  const std::string ext = lower_extension(p);
  FileMatrix out;
  try {
    if (ext == ".pch" || ext == ".dmig" || ext == ".op4") {
      // TODO(cases): call read_dmig / read_op4 once the model library provides them.
      throw m.error(key, "NASTRAN " + ext + " model files are not readable by the case loader yet");
    } else if (ext == ".mtx") {
      m.allow(name_key);
      out.matrix = read_matrix_market(p);
    } else {
      throw m.error(key, "unknown matrix file type '" + ext + "': expected .mtx, .op4 or .pch");
    }
  } catch (const InputError& e) {
    const std::string what = e.what();
    // Errors about our own keys already carry the case location.
    if (what.rfind(m.locate(key), 0) == 0 || what.rfind(m.locate(name_key), 0) == 0) throw;
    throw InputError(m.locate(key) + ": [model] " + key + ": " + what);
  }
  return out;
}

FileMatrix matrix(const TomlParams& m, const std::string& key) {
  const toml::node* n = m.node(key);
  if (!n) throw m.error(key, "missing (required here)");
  if (n->is_array()) return {inline_matrix(m, key), std::nullopt};
  if (n->is_string()) return file_matrix(m, key);
  throw m.error(key, "expected an inline matrix [[...], ...] or a file name, got " + type_name(*n));
}

DofMap dof_map(const TomlParams& m, Index n, const std::optional<DofMap>& from_cards) {
  const toml::node* d = m.node("dofs");
  if (!d) {
    if (from_cards) return *from_cards;
    throw m.error("dofs", "missing: a DOF list (inline) or a DOF-map CSV file is required");
  }
  DofMap map;
  if (d->is_string()) {
    const std::filesystem::path p = m.path("dofs");
    if (!std::filesystem::exists(p)) throw m.error("dofs", "file not found: " + p.string());
    try {
      map = read_dof_csv(p);
    } catch (const InputError& e) {
      throw InputError(m.locate("dofs") + ": [model] dofs: " + std::string(e.what()));
    }
  } else {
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
  FileMatrix mass = matrix(m, "mass");
  FileMatrix stiffness = matrix(m, "stiffness");
  if (stiffness.matrix.rows() != mass.matrix.rows() || stiffness.matrix.cols() != mass.matrix.cols())
    throw m.error("stiffness", "is " + std::to_string(stiffness.matrix.rows()) + " x " +
                                   std::to_string(stiffness.matrix.cols()) + " but mass is " +
                                   std::to_string(mass.matrix.rows()) + " x " +
                                   std::to_string(mass.matrix.cols()));
  if (mass.matrix.rows() != mass.matrix.cols())
    throw m.error("mass", "is " + std::to_string(mass.matrix.rows()) + " x " +
                              std::to_string(mass.matrix.cols()) + ": must be square");
  DofMap dofs = dof_map(m, mass.matrix.rows(), mass.dofs);
  if (mass.dofs && stiffness.dofs && !m.has("dofs")) {
    for (Index i = 0; i < dofs.size(); ++i)
      if (stiffness.dofs->size() != dofs.size() || stiffness.dofs->label(i) != dofs.label(i))
        throw m.error("stiffness", "its DMIG DOFs differ from the mass matrix's (row " +
                                       std::to_string(i + 1) + ")");
  }

  std::optional<SpeedStiffness> speed;
  if (m.has("stiffness1")) {
    SpeedStiffness s;
    FileMatrix k1 = matrix(m, "stiffness1");
    if (k1.matrix.rows() != mass.matrix.rows() || k1.matrix.cols() != mass.matrix.cols())
      throw m.error("stiffness1", "is " + std::to_string(k1.matrix.rows()) + " x " +
                                      std::to_string(k1.matrix.cols()) + " but mass is " +
                                      std::to_string(mass.matrix.rows()) + " x " +
                                      std::to_string(mass.matrix.cols()));
    s.k1 = std::move(k1.matrix);
    s.omega0 = m.number_or("omega0", 0.0);
    s.omega1 = m.number("omega1");
    if (!(s.omega0 >= 0.0)) throw m.error("omega0", "must be >= 0");
    if (!(s.omega1 >= 0.0)) throw m.error("omega1", "must be >= 0");
    if (s.omega1 == s.omega0) throw m.error("omega1", "must differ from omega0");
    if (m.has("modulus")) {
      const TomlParams mod = m.child("modulus");
      s.modulus_omega = mod.numbers("omega");
      s.modulus_factor = mod.numbers("factor");
      if (s.modulus_omega.size() != s.modulus_factor.size() || s.modulus_omega.empty())
        throw mod.error("factor", "must have one entry per speed in omega");
      for (size_t i = 0; i < s.modulus_factor.size(); ++i) {
        if (!(s.modulus_factor[i] > 0.0)) throw mod.error("factor", "entries must be > 0");
        if (i > 0 && !(s.modulus_omega[i] > s.modulus_omega[i - 1]))
          throw mod.error("omega", "must be strictly increasing");
      }
    }
    speed = std::move(s);
  } else {
    for (const char* key : {"omega0", "omega1", "modulus"})
      if (m.has(key)) throw m.error(key, "only meaningful with stiffness1 (a second stiffness)");
  }
  const std::string source = m.locate_table() + ": [model]";
  return std::make_unique<LinearModel>(std::move(mass.matrix), std::move(stiffness.matrix),
                                       std::move(dofs), std::move(speed), source);
}

}  // namespace rub::detail
