// read_matrix_file (dispatch by extension) and read_model (matrices + DOF map
// -> LinearModel).
#include "rub/model/model_files.hpp"

#include <algorithm>
#include <map>
#include <optional>

#include "rub/model/error.hpp"
#include "rub/model/readers.hpp"
#include "text_input.hpp"

namespace rub {
namespace {

enum class Format { mtx, pch, op4 };

Format format_of(const std::filesystem::path& path) {
  const std::string ext = detail::to_lower(path.extension().string());
  if (ext == ".mtx") return Format::mtx;
  if (ext == ".op4") return Format::op4;
  if (ext == ".pch" || ext == ".dmig" || ext == ".bdf" || ext == ".dat") return Format::pch;
  throw InputError(path.string() + ": unknown matrix file type " + detail::quote_token(ext) +
                   ": expected .mtx (Matrix Market), .pch (NASTRAN DMIG) or .op4 (OUTPUT4)");
}

// A matrix as read, with its DOF map when the file carries one (DMIG).
struct MatrixRead {
  std::string what;  // "mass (M.mtx)"
  SparseMatrix matrix;
  std::optional<DofMap> dofs;
};

MatrixRead read_one(const char* what, const std::filesystem::path& path, const std::string& name) {
  MatrixRead out;
  out.what = std::string(what) + " (" + path.string() + ")";
  if (format_of(path) == Format::pch) {
    if (detail::trim(name).empty())
      throw InputError(path.string() + ": the " + what +
                       " is a DMIG file: the matrix name is required (e.g. KAAX)");
    DmigMatrix d = read_dmig(path, name);
    out.matrix = std::move(d.matrix);
    out.dofs = std::move(d.dofs);
  } else {
    out.matrix = read_matrix_file(path, name);
  }
  return out;
}

// (grid, component) order of a DMIG label: "q12" -> (12, 0), "12.y" -> (12, 2).
std::pair<long long, int> dmig_order(const DofInfo& d) {
  static constexpr const char* kComponents[] = {"", "x", "y", "z", "rx", "ry", "rz"};
  if (d.component.empty()) {
    const auto g = detail::parse_integer(std::string_view(d.node).substr(1));
    return {g.value_or(0), 0};
  }
  int c = 0;
  for (int k = 1; k <= 6; ++k)
    if (d.component == kComponents[k]) c = k;
  return {detail::parse_integer(d.node).value_or(0), c};
}

DofMap union_of_dmig(const std::vector<const MatrixRead*>& reads, const std::string& source) {
  std::map<std::pair<long long, int>, DofInfo> all;
  for (const MatrixRead* r : reads)
    for (const DofInfo& d : r->dofs->all()) all.emplace(dmig_order(d), d);
  std::vector<DofInfo> dofs;
  for (auto& [key, d] : all) dofs.push_back(d);
  return DofMap(std::move(dofs), source);
}

// The matrix with rows/columns moved from its own DOF map into `target`.
SparseMatrix place(const MatrixRead& r, const DofMap& target, const std::string& target_name) {
  const Index n = target.size();
  if (!r.dofs) {
    if (r.matrix.rows() != n || r.matrix.cols() != n)
      throw InputError(r.what + ": a " + std::to_string(r.matrix.rows()) + " x " +
                       std::to_string(r.matrix.cols()) + " matrix, but the DOF map " + target_name +
                       " has " + std::to_string(n) + " rows");
    return r.matrix;
  }
  std::vector<Index> to(static_cast<size_t>(r.dofs->size()));
  for (Index i = 0; i < r.dofs->size(); ++i) {
    const auto j = target.find(r.dofs->label(i));
    if (!j)
      throw InputError(r.what + ": DOF '" + r.dofs->label(i) + "' of the DMIG cards is not in " +
                       "the DOF map " + target_name);
    to[static_cast<size_t>(i)] = *j;
  }
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<size_t>(r.matrix.nonZeros()));
  for (Index k = 0; k < r.matrix.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(r.matrix, k); it; ++it)
      t.emplace_back(to[static_cast<size_t>(it.row())], to[static_cast<size_t>(it.col())],
                     it.value());
  SparseMatrix a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  a.makeCompressed();
  return a;
}

}  // namespace

SparseMatrix read_matrix_file(const std::filesystem::path& path, const std::string& name) {
  switch (format_of(path)) {
    case Format::mtx:
      return read_matrix_market(path);
    case Format::op4:
      return read_op4(path, name);
    case Format::pch:
      if (detail::trim(name).empty())
        throw InputError(path.string() + ": a DMIG file needs the name of the matrix to read");
      return read_dmig(path, name).matrix;
  }
  return {};
}

LinearModel read_model(const ModelFiles& files) {
  if (files.mass.empty())
    throw InputError((files.source.empty() ? "model" : files.source) +
                     ": the mass matrix file is not given");
  if (files.stiffness.empty())
    throw InputError((files.source.empty() ? "model" : files.source) +
                     ": the stiffness matrix file is not given");
  const std::string source =
      files.source.empty() ? "model (" + files.mass.string() + ", " + files.stiffness.string() + ")"
                           : files.source;
  std::vector<MatrixRead> reads;
  reads.push_back(read_one("mass", files.mass, files.mass_name));
  reads.push_back(read_one("stiffness", files.stiffness, files.stiffness_name));
  if (!files.stiffness1.empty())
    reads.push_back(read_one("second-speed stiffness", files.stiffness1, files.stiffness1_name));

  std::vector<const MatrixRead*> dmig;
  bool needs_csv = false;
  for (const auto& r : reads) {
    if (r.dofs)
      dmig.push_back(&r);
    else
      needs_csv = true;
  }
  DofMap dofs;
  std::string dofs_name;
  if (!files.dofs.empty()) {
    dofs = read_dof_csv(files.dofs);
    dofs_name = files.dofs.string();
    if (!needs_csv) {
      // All DMIG: the CSV must agree with the cards row by row.
      const DofMap cards = union_of_dmig(dmig, source);
      if (cards.size() != dofs.size())
        throw InputError(files.dofs.string() + ": " + std::to_string(dofs.size()) +
                         " DOF rows, but the DMIG cards give " + std::to_string(cards.size()) +
                         " DOFs");
      for (Index i = 0; i < dofs.size(); ++i)
        if (dofs.label(i) != cards.label(i))
          throw InputError(files.dofs.string() + ": row " + std::to_string(i + 1) + " is DOF '" +
                           dofs.label(i) +
                           "' but the DMIG cards, ordered by grid and "
                           "component, give '" +
                           cards.label(i) + "' there");
    }
  } else if (needs_csv) {
    for (const auto& r : reads)
      if (!r.dofs)
        throw InputError(r.what +
                         ": a .mtx or .op4 matrix needs a DOF-map CSV (dofs = "
                         "\"dofs.csv\", header index,node,component,partition)");
  } else {
    dofs = union_of_dmig(dmig, source);
    dofs_name = "of the DMIG cards";
  }

  SparseMatrix mass = place(reads[0], dofs, dofs_name);
  SparseMatrix stiffness = place(reads[1], dofs, dofs_name);
  std::optional<SpeedStiffness> speed;
  if (reads.size() == 3) {
    speed = SpeedStiffness{place(reads[2], dofs, dofs_name), files.omega0, files.omega1,
                           files.modulus_omega, files.modulus_factor, files.modulus_partitions};
  } else if (!files.modulus_omega.empty() || !files.modulus_factor.empty()) {
    // Modulus factor only: K1 = K0 makes the square law inert, K(W) = f_E(W) K0.
    speed = SpeedStiffness{stiffness, 0.0, 1.0, files.modulus_omega, files.modulus_factor,
                           files.modulus_partitions};
  }
  return LinearModel(std::move(mass), std::move(stiffness), std::move(dofs), std::move(speed),
                     source);
}

}  // namespace rub
