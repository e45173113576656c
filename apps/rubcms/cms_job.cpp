// rubcms's job (cms_job.hpp): read or make the full matrices, pick the
// boundary, reduce, check, write.
#include "cms_job.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <numbers>
#include <set>

#include "ccx_run.hpp"
#include "json_text.hpp"
#include "rub/cases/version.hpp"
#include "rub/model/calculix.hpp"
#include "rub/model/craig_bampton.hpp"
#include "rub/model/error.hpp"
#include "rub/model/model_files.hpp"
#include "rub/model/model_writers.hpp"
#include "rub/model/sparse_cholesky.hpp"
#include "rub/model/sparse_eigen.hpp"
#include "rub/model/stopwatch.hpp"

namespace rub::cms {
namespace {

namespace fs = std::filesystem;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Wall and CPU seconds per phase, in the order the phases ran.
struct Timings {
  struct Row {
    std::string name;
    double wall, cpu;
  };
  std::vector<Row> rows;
  void add(const std::string& name, const Stopwatch& w) { rows.push_back({name, w.wall_s(), w.cpu_s()}); }
  void add(const std::string& name, double wall, double cpu) { rows.push_back({name, wall, cpu}); }
  void add_ccx(const std::string& name, const CcxRun& run) {
    add(name, run.seconds, run.cpu_seconds);
    add(name + "_read", run.read_seconds, run.read_cpu_seconds);
  }
};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

// The full model as read: matrices, DOF map, and where it came from.
struct FullModel {
  SparseMatrix mass, stiffness;
  DofMap dofs;
  std::optional<CalculixDeck> deck;
  std::optional<SparseMatrix> stiffness1;  // at options.speed, about the undeformed mesh
  std::optional<SparseMatrix> stiffness_speed;  // ccx's own at options.speed (about the deformed mesh)
  double max_deflection = 0.0;             // largest static displacement at options.speed (deck units)
  std::optional<SparseMatrix> mass1;       // as ccx wrote it at speed (checked equal to mass)
  std::optional<SparseMatrix> stiffness_check;  // at options.check_speed
  Timings timings;                         // ccx runs and reading
  double ccx_peak_rss_mb = 0.0;
};

void same_dofs(const DofMap& a, const DofMap& b, const std::string& what) {
  if (a.size() != b.size())
    throw std::runtime_error("the " + what + " job has " + std::to_string(b.size()) +
                             " DOFs, the job at rest " + std::to_string(a.size()));
  for (Index i = 0; i < a.size(); ++i)
    if (a.label(i) != b.label(i))
      throw std::runtime_error("the " + what + " job's DOF " + std::to_string(i + 1) + " is " +
                               b.label(i) + ", at rest " + a.label(i));
}

FullModel read_full(const CmsOptions& o) {
  FullModel f;
  const std::string ext = lower(o.input.extension().string());
  const bool from_deck = ext == ".inp";
  if ((o.speed || o.check_speed) && !from_deck)
    throw InputError("--speed and --check-speed need a CalculiX deck (.inp) as INPUT: rubcms runs "
                     "the prestressed ccx steps itself");
  if (o.check_speed && !o.speed) throw InputError("--check-speed needs --speed (the top speed)");
  if (from_deck || !o.deck.empty()) {
    const Stopwatch w;
    f.deck = read_calculix_deck(from_deck ? o.input : o.deck);
    f.timings.add("read_deck", w);
  }
  if (from_deck) {
    CcxJob job;
    job.folder = o.output / "ccx";
    job.ccx = o.ccx;
    CcxRun rest = run_matrix_storage(*f.deck, job);
    f.timings.add_ccx("ccx", rest);
    f.ccx_peak_rss_mb = rest.peak_rss_mb;
    f.mass = std::move(rest.matrices.mass);
    f.stiffness = std::move(rest.matrices.stiffness);
    f.dofs = std::move(rest.matrices.dofs);
    Centrifugal c;
    c.axis = o.axis;
    c.elsets = o.elsets.empty() ? f.deck->section_elsets : o.elsets;
    if ((o.speed || o.check_speed) && c.elsets.empty())
      throw InputError(o.input.string() + ": no *... SECTION with ELSET= in the deck: name the element "
                       "sets of the centrifugal load with --elset");
    if (o.speed) {
      // At speed, ccx's perturbation stiffness is the tangent about the deformed
      // mesh: its elements are rotated by the static deflection, and a rotated
      // stiffness cannot be interpolated entry by entry (the square law then
      // misses by tens of per cent). What changes with speed is the stress part:
      // K1 = K0 + (K_speed - K_moved), K_moved the unstressed stiffness of the
      // mesh moved to the deformed coordinates, both about the same geometry.
      c.omega = *o.speed;
      job.prestress = c;
      job.name = "rubcms_speed";
      CcxRun top = run_matrix_storage(*f.deck, job);
      f.timings.add_ccx("ccx_speed", top);
      f.ccx_peak_rss_mb = std::max(f.ccx_peak_rss_mb, top.peak_rss_mb);
      same_dofs(f.dofs, top.matrices.dofs, "top-speed");
      CcxJob moved = job;
      moved.prestress.reset();
      moved.name = "rubcms_moved";
      for (const auto& [id, x] : f.deck->nodes) {
        const auto u = top.displacements.find(id);
        moved.coordinates[id] = u == top.displacements.end() ? x : Eigen::Vector3d(x + u->second);
        if (u != top.displacements.end()) f.max_deflection = std::max(f.max_deflection, u->second.norm());
      }
      CcxRun unstressed = run_matrix_storage(*f.deck, moved);
      f.timings.add_ccx("ccx_moved", unstressed);
      same_dofs(f.dofs, unstressed.matrices.dofs, "moved-mesh");
      f.stiffness1 = f.stiffness + (top.matrices.stiffness - unstressed.matrices.stiffness);
      f.stiffness1->makeCompressed();
      f.stiffness_speed = std::move(top.matrices.stiffness);
      f.mass1 = std::move(top.matrices.mass);
    }
    if (o.check_speed) {
      c.omega = *o.check_speed;
      job.prestress = c;
      job.name = "rubcms_check";
      CcxRun mid = run_matrix_storage(*f.deck, job);
      f.timings.add_ccx("ccx_check", mid);
      f.ccx_peak_rss_mb = std::max(f.ccx_peak_rss_mb, mid.peak_rss_mb);
      same_dofs(f.dofs, mid.matrices.dofs, "check-speed");
      f.stiffness_check = std::move(mid.matrices.stiffness);
    }
    if (!o.keep_job) fs::remove_all(job.folder);
  } else if (ext == ".sti" || ext == ".mas" || ext == ".dof") {
    const Stopwatch w;
    CalculixMatrices m = read_calculix_matrices(o.input);
    f.timings.add("read", w);
    f.mass = std::move(m.mass);
    f.stiffness = std::move(m.stiffness);
    f.dofs = std::move(m.dofs);
  } else {
    if (o.stiffness.empty())
      throw InputError(o.input.string() + ": a mass matrix file needs --stiffness FILE (and --dofs CSV "
                       "for .mtx and .op4)");
    const Stopwatch w;
    ModelFiles files;
    files.mass = o.input;
    files.stiffness = o.stiffness;
    files.mass_name = o.mass_name;
    files.stiffness_name = o.stiffness_name;
    files.dofs = o.dofs;
    LinearModel model = read_model(files);  // checks symmetry, sizes, the mass diagonal
    f.timings.add("read", w);
    f.mass = model.mass();
    f.stiffness = model.stiffness();
    f.dofs = model.dofs();
  }
  return f;
}

double largest(const SparseMatrix& a) { return a.nonZeros() ? a.coeffs().cwiseAbs().maxCoeff() : 0.0; }

struct BoundaryNode {
  std::string name;        // its label in the reduced model
  std::string id;          // the full model's node id
  std::string partition;   // as written in dofs.csv (empty: the full model's own)
  std::vector<Index> rows; // full rows of its DOFs
};

// The boundary groups "NODES[@PARTITION]" -> nodes and rows; relabels one-node
// sets by the set's name and sets partitions in `dofs`.
std::vector<BoundaryNode> pick_boundary(const CmsOptions& o, FullModel& f) {
  std::vector<BoundaryNode> nodes;
  std::set<std::string> seen;
  for (const std::string& group : o.boundary) {
    std::string list = group, partition;  // empty: keep the DOFs' own partitions
    if (const size_t at = group.rfind('@'); at != std::string::npos) {
      list = group.substr(0, at);
      partition = lower(group.substr(at + 1));
    }
    int blade = -1;
    if (!partition.empty() && !parse_partition(partition, &blade))
      throw InputError("--boundary " + group + ": partition '" + partition +
                       "': expected rotor, casing, other or blade<k>");
    std::vector<std::pair<std::string, std::string>> members;  // (name, id)
    size_t start = 0;
    while (start <= list.size()) {
      size_t comma = list.find(',', start);
      if (comma == std::string::npos) comma = list.size();
      std::string token = list.substr(start, comma - start);
      start = comma + 1;
      token.erase(0, token.find_first_not_of(" \t"));
      token.erase(token.find_last_not_of(" \t") + 1);
      if (token.empty()) continue;
      const std::vector<long long>* set = f.deck ? f.deck->node_set(token) : nullptr;
      if (set && !f.dofs.has_node(token)) {
        if (set->empty()) throw InputError("--boundary: node set '" + token + "' of " + f.deck->path.string() + " is empty");
        if (set->size() == 1)
          members.push_back({token, std::to_string(set->front())});
        else
          for (long long id : *set) members.push_back({std::to_string(id), std::to_string(id)});
      } else if (f.dofs.has_node(token)) {
        members.push_back({token, token});
      } else {
        std::string what = "--boundary: '" + token + "' is not a node of the model (no DOF of it in " +
                           (f.deck ? "the matrices ccx wrote" : o.input.string()) + ")";
        if (f.deck) {
          what += " nor a node set of " + f.deck->path.string();
          if (!f.deck->set_names.empty()) {
            what += " (its node sets:";
            int k = 0;
            for (const auto& [key, name] : f.deck->set_names)
              if (k++ < 12) what += " " + name;
            what += k > 12 ? " ...)" : ")";
          }
        }
        throw InputError(what);
      }
    }
    if (members.empty()) throw InputError("--boundary '" + group + "': no nodes");
    for (auto& [name, id] : members) {
      if (!seen.insert(id).second) throw InputError("--boundary: node " + id + " is given twice");
      BoundaryNode b{name, id, partition, {}};
      for (const char* c : {"x", "y", "z", "rx", "ry", "rz"})
        if (const auto row = f.dofs.find(id, c)) b.rows.push_back(*row);
      if (b.rows.empty())
        throw InputError("--boundary: node " + id + " has no DOF in the model (all fixed, or in no element)");
      nodes.push_back(std::move(b));
    }
  }
  if (nodes.empty()) throw InputError("--boundary: give the boundary nodes (a node list or a node set)");
  // Relabel and set partitions in the full DOF map.
  std::vector<DofInfo> infos = f.dofs.all();
  for (const BoundaryNode& b : nodes)
    for (Index row : b.rows) {
      DofInfo& d = infos[static_cast<size_t>(row)];
      d.node = b.name;
      if (b.partition.empty()) continue;
      int blade = -1;
      d.partition = *parse_partition(b.partition, &blade);
      d.blade = blade;
    }
  for (BoundaryNode& b : nodes)
    if (b.partition.empty()) {
      const DofInfo& d = infos[static_cast<size_t>(b.rows.front())];
      b.partition = std::string(partition_name(d.partition)) +
                    (d.partition == Partition::blade && d.blade >= 0 ? std::to_string(d.blade) : "");
    }
  f.dofs = DofMap(std::move(infos), "--boundary (a node set named like another node?)");
  return nodes;
}

Eigen::VectorXd to_hz(const Eigen::VectorXd& lambda) {
  Eigen::VectorXd hz(lambda.size());
  for (Index i = 0; i < lambda.size(); ++i)
    hz(i) = std::copysign(std::sqrt(std::abs(lambda(i))), lambda(i)) / kTwoPi;
  return hz;
}

struct Dense {
  Eigen::VectorXd lambda;
  Eigen::MatrixXd vectors;
};
Dense dense_modes(const Eigen::MatrixXd& k, const Eigen::MatrixXd& m) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> s(k, m, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  if (s.info() != Eigen::Success) throw std::runtime_error("the reduced mass matrix is not positive definite");
  return {s.eigenvalues(), s.eigenvectors()};
}

// Lowest `count` modes of the full model, reusing a factorisation of K when it is positive definite.
SparseEigenResult full_modes(const SparseMatrix& k, const SparseMatrix& m, int count,
                             const SparseCholesky* factor) {
  SparseEigenOptions eo;
  eo.count = count;
  if (factor && factor->ok()) return lowest_eigenpairs(k, m, *factor, 0.0, eo);
  return lowest_eigenpairs(k, m, eo);
}

double max_relative(const Eigen::VectorXd& a, const Eigen::VectorXd& ref) {
  double worst = 0.0;
  for (Index i = 0; i < std::min(a.size(), ref.size()); ++i)
    if (ref(i) != 0.0) worst = std::max(worst, std::abs(a(i) - ref(i)) / std::abs(ref(i)));
  return worst;
}

Eigen::VectorXd relative_errors(const Eigen::VectorXd& a, const Eigen::VectorXd& ref) {
  const Index n = std::min(a.size(), ref.size());
  Eigen::VectorXd e(n);
  for (Index i = 0; i < n; ++i) e(i) = ref(i) != 0.0 ? (a(i) - ref(i)) / std::abs(ref(i)) : a(i) - ref(i);
  return e;
}

void write_shapes(const fs::path& path, const DofMap& reduced, Index nb, const Eigen::VectorXd& full_hz,
                  const Eigen::MatrixXd& full_b, const Eigen::VectorXd& red_hz, const Eigen::MatrixXd& red_b) {
  std::ofstream out(path);
  out << "model,mode,frequency_hz";
  for (Index i = 0; i < nb; ++i) out << "," << reduced.label(i);
  out << "\n";
  char buf[40];
  auto rows = [&](const char* model, const Eigen::VectorXd& hz, const Eigen::MatrixXd& b) {
    for (Index j = 0; j < hz.size(); ++j) {
      std::snprintf(buf, sizeof buf, "%.12g", hz(j));
      out << model << "," << j + 1 << "," << buf;
      for (Index i = 0; i < nb; ++i) {
        std::snprintf(buf, sizeof buf, "%.10e", b(i, j));
        out << "," << buf;
      }
      out << "\n";
    }
  };
  rows("full", full_hz, full_b);
  rows("reduced", red_hz, red_b);
  if (!out) throw InputError(path.string() + ": cannot be written");
}

}  // namespace

int run_cms(const CmsOptions& o) {
  const Stopwatch total;
  if (o.modes < 0) throw InputError("--modes M is required (M >= 0 fixed-interface modes; 0: Guyan)");
  if (o.output.empty()) throw InputError("-o OUTDIR is required");
  if (o.units != "si" && o.units != "mm")
    throw InputError("--units " + o.units + ": expected si or mm (a deck in mm, t, s, N, written in SI)");
  if (o.compare < 1) throw InputError("--compare must be >= 1");
  if (o.axis.size() != 6) throw InputError("--axis: expected six numbers x0,y0,z0,dx,dy,dz");
  if (o.speed && !(*o.speed > 0.0)) throw InputError("--speed must be > 0 (rad/s)");
  if (o.check_speed && !(*o.check_speed > 0.0 && *o.check_speed < *o.speed))
    throw InputError("--check-speed must lie between 0 and --speed");
  if (!fs::exists(o.input)) throw InputError(o.input.string() + ": file not found");
  int mode_blade = -1;
  const auto mode_partition = parse_partition(lower(o.modes_partition), &mode_blade);
  if (!mode_partition)
    throw InputError("--modes-partition " + o.modes_partition + ": expected rotor, casing, other or blade<k>");
  fs::create_directories(o.output);

  FullModel f = read_full(o);
  // Matrix files were checked (symmetry, sizes) by read_model; ccx's are symmetric by construction.
  for (Index i = 0; i < f.mass.rows(); ++i)
    if (!(f.mass.coeff(i, i) > 0.0))
      throw InputError("the mass matrix of " + o.input.string() + " has a diagonal entry <= 0 at DOF " +
                       f.dofs.label(i));
  const double scale = o.units == "mm" ? 1e3 : 1.0;  // N/mm -> N/m, t -> kg
  if (scale != 1.0) {
    f.mass *= scale;
    f.stiffness *= scale;
    if (f.stiffness1) *f.stiffness1 *= scale;
    if (f.stiffness_speed) *f.stiffness_speed *= scale;
    if (f.mass1) *f.mass1 *= scale;
    if (f.stiffness_check) *f.stiffness_check *= scale;
  }
  const std::vector<BoundaryNode> nodes = pick_boundary(o, f);
  std::vector<Index> boundary;
  for (const BoundaryNode& b : nodes) boundary.insert(boundary.end(), b.rows.begin(), b.rows.end());
  const Index n = f.stiffness.rows();
  const Index nb = static_cast<Index>(boundary.size());

  CraigBamptonOptions co;
  co.modes = o.modes;
  co.degenerate_gap = o.degenerate_gap;
  co.shift = std::copysign(std::pow(kTwoPi * o.shift_hz, 2), o.shift_hz);
  Stopwatch w;
  const CraigBamptonReduction red = craig_bampton(f.mass, f.stiffness, boundary, co);
  f.timings.add("constraint_modes", red.timings.constraint_modes_s, red.timings.constraint_modes_cpu_s);
  f.timings.add("interface_modes", red.timings.interface_modes_s, red.timings.interface_modes_cpu_s);
  f.timings.add("projection", red.timings.projection_s, red.timings.projection_cpu_s);
  f.timings.add("reduction", w);
  const DofMap reduced_dofs = reduced_dof_map(f.dofs, red, *mode_partition, mode_blade);

  // Full and reduced frequencies.
  const int count = static_cast<int>(std::min<Index>({o.compare, n - 2, red.size()}));
  w = Stopwatch();
  const SparseCholesky kfactor(f.stiffness);
  const SparseEigenResult full = full_modes(f.stiffness, f.mass, count, &kfactor);
  f.timings.add("full_modes", w);
  w = Stopwatch();
  const Dense reduced = dense_modes(red.stiffness, red.mass);
  f.timings.add("reduced_modes", w);
  w = Stopwatch();
  const std::optional<double> flex = static_flexibility_error(kfactor, red);
  f.timings.add("flexibility_check", w);
  const Eigen::VectorXd full_hz = to_hz(full.lambda);
  const Eigen::VectorXd red_hz = to_hz(reduced.lambda.head(count));

  // Two speeds: K1 on the basis at rest; the middle speed against ccx there.
  json::Members speed;
  Eigen::MatrixXd k1r;
  if (f.stiffness1) {
    k1r = project(red, *f.stiffness1);
    auto full_hz_of = [&](const SparseMatrix& k) {
      const SparseCholesky factor(k);
      return to_hz(full_modes(k, f.mass, count, &factor).lambda);
    };
    auto reduced_hz_of = [&](const Eigen::MatrixXd& k) { return to_hz(dense_modes(k, red.mass).lambda.head(count)); };
    const Eigen::VectorXd ccx1 = full_hz_of(*f.stiffness_speed);
    const Eigen::VectorXd full1 = full_hz_of(*f.stiffness1);
    const Eigen::VectorXd red1 = reduced_hz_of(k1r);
    const double mass_change = largest(SparseMatrix(*f.mass1 - f.mass)) / largest(f.mass);
    speed = {{"omega0", json::number(0.0)},
             {"omega1", json::number(*o.speed)},
             {"max_static_deflection", json::number(f.max_deflection * (o.units == "mm" ? 1e-3 : 1.0))},
             {"ccx_full_hz_1", json::numbers(ccx1)},
             {"full_hz_1", json::numbers(full1)},
             {"reduced_hz_1", json::numbers(red1)},
             {"full_error_1", json::number(max_relative(full1, ccx1))},
             {"max_relative_error_1", json::number(max_relative(red1, ccx1))},
             {"mass_change_at_speed", json::number(mass_change)}};
    if (f.stiffness_check) {
      const double w = *o.check_speed;
      const double s = w * w / (*o.speed * *o.speed);
      const Eigen::VectorXd ccx_hz = full_hz_of(*f.stiffness_check);
      const Eigen::VectorXd law_hz = full_hz_of(SparseMatrix(f.stiffness + s * (*f.stiffness1 - f.stiffness)));
      const Eigen::VectorXd red_mid = reduced_hz_of(red.stiffness + s * (k1r - red.stiffness));
      speed.push_back({"check", json::object({{"omega", json::number(w)},
                                              {"square_law_weight", json::number(s)},
                                              {"ccx_full_hz", json::numbers(ccx_hz)},
                                              {"square_law_full_hz", json::numbers(law_hz)},
                                              {"square_law_reduced_hz", json::numbers(red_mid)},
                                              {"law_error_full", json::number(max_relative(law_hz, ccx_hz))},
                                              {"max_relative_error", json::number(max_relative(red_mid, ccx_hz))}},
                                             2)});
    }
  }

  // Outputs.
  w = Stopwatch();
  const std::string units = o.units == "mm" ? "SI (m, kg, s, N), converted from the deck's mm, t, s, N"
                                            : "as the input (SI expected)";
  const std::string head = "Craig-Bampton reduced model written by rubcms: " + std::to_string(nb) +
                           " boundary DOFs + " + std::to_string(red.modes()) + " fixed-interface modes of " +
                           std::to_string(n) + " FE DOFs\nsource: " + o.input.string() + "\nunits: " + units;
  write_matrix_market(o.output / "M.mtx", red.mass, head + "\nmass");
  write_matrix_market(o.output / "K.mtx", red.stiffness, head + "\nstiffness at rest (omega0 = 0)");
  if (f.stiffness1)
    write_matrix_market(o.output / "K1.mtx", k1r,
                        head + "\nstiffness at omega1 = " + json::number(*o.speed) +
                            " rad/s (centrifugal prestress), on the basis at rest");
  write_dof_csv(o.output / "dofs.csv", reduced_dofs);
  if (o.shapes) {
    Eigen::MatrixXd full_b(nb, count), red_b(nb, count);
    for (Index i = 0; i < nb; ++i) {
      full_b.row(i) = full.vectors.row(boundary[static_cast<size_t>(i)]).head(count) / std::sqrt(scale);
      red_b.row(i) = reduced.vectors.row(i).head(count);
    }
    write_shapes(o.output / "shapes.csv", reduced_dofs, nb, full_hz, full_b, red_hz, red_b);
  }
  f.timings.add("write", w);
  f.timings.add("total", total);

  std::vector<std::string> bnodes;
  for (const BoundaryNode& b : nodes) {
    json::Members m = {{"name", json::string(b.name)}, {"id", json::string(b.id)},
                       {"partition", json::string(b.partition)},
                       {"dofs", json::integer(static_cast<long long>(b.rows.size()))}};
    if (f.deck) {
      const auto it = f.deck->nodes.find(std::stoll(b.id));
      if (it != f.deck->nodes.end()) {
        const double c = o.units == "mm" ? 1e-3 : 1.0;
        const Eigen::Vector3d x = it->second * c;
        const Eigen::Vector3d p(o.axis[0] * c, o.axis[1] * c, o.axis[2] * c);
        const Eigen::Vector3d a = Eigen::Vector3d(o.axis[3], o.axis[4], o.axis[5]).normalized();
        const double axial = (x - p).dot(a);
        const Eigen::Vector3d radial = x - p - axial * a;
        m.push_back({"x", json::number(x(0))});
        m.push_back({"y", json::number(x(1))});
        m.push_back({"z", json::number(x(2))});
        m.push_back({"radius", json::number(radial.norm())});
        m.push_back({"angle_deg", json::number(std::atan2(radial(1), radial(0)) * 180.0 / std::numbers::pi)});
        m.push_back({"axial", json::number(axial)});
      }
    }
    bnodes.push_back("\n    " + json::inline_object(m));
  }
  json::Members timings, cpu;
  for (const Timings::Row& r : f.timings.rows) {
    timings.push_back({r.name, json::number(r.wall)});
    cpu.push_back({r.name, json::number(r.cpu)});
  }
  Eigen::VectorXd interface_hz = to_hz(red.interface_lambda.head(red.modes()));
  json::Members report = {
      {"tool", json::string("rubcms")},
      {"version", json::string(version_string())},
      {"input", json::string(o.input.string())},
      {"units", json::string(units)},
      {"full_dofs", json::integer(n)},
      {"full_nonzeros", json::integer(f.stiffness.nonZeros())},
      {"boundary_dofs", json::integer(nb)},
      {"modes", json::integer(red.modes())},
      {"reduced_dofs", json::integer(red.size())},
      {"modes_partition", json::string(lower(o.modes_partition))},
      {"boundary_nodes", json::array(bnodes)},
      {"full_hz", json::numbers(full_hz)},
      {"reduced_hz", json::numbers(red_hz)},
      {"relative_error", json::numbers(relative_errors(red_hz, full_hz))},
      {"max_relative_error", json::number(max_relative(red_hz, full_hz))},
      {"interface_hz", json::numbers(interface_hz)},
      {"static_flexibility", flex ? json::object({{"max_relative_error", json::number(*flex)}}, 1)
                                  : json::object({{"max_relative_error", json::null()},
                                                  {"note", json::string("K is singular (free-free): no static flexibility")}}, 1)},
      {"warnings", json::strings(red.warnings)},
      {"timings_s", json::object(timings, 1)},
      {"cpu_s", json::object(cpu, 1)},
      {"peak_rss_mb", json::number(peak_rss_mb())},
      {"ccx_peak_rss_mb", f.ccx_peak_rss_mb > 0.0 ? json::number(f.ccx_peak_rss_mb) : json::null()},
  };
  if (!speed.empty()) report.push_back({"speed", json::object(speed, 1)});
  {
    std::ofstream out(o.output / "report.json");
    out << json::object(report) << "\n";
    if (!out) throw InputError((o.output / "report.json").string() + ": cannot be written");
  }
  for (const std::string& w : red.warnings) std::cerr << "rubcms: warning: " << w << "\n";
  if (!o.quiet) {
    char line[400];
    std::snprintf(line, sizeof line,
                  "rubcms: %ld DOFs -> %ld (%ld boundary + %d modes) in %.2f s (CPU %.2f s); f1 %.7g Hz "
                  "full, %.7g Hz reduced; worst of the lowest %d: %.2e; results in %s\n",
                  static_cast<long>(n), static_cast<long>(red.size()), static_cast<long>(nb), red.modes(),
                  total.wall_s(), total.cpu_s(), full_hz(0), red_hz(0), count, max_relative(red_hz, full_hz),
                  o.output.string().c_str());
    std::cout << line;
  }
  if (o.plot) {
    const fs::path script = o.scripts / "models" / "plot_cms.py";
    const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + o.output.string() + "'" +
                            (o.quiet ? " > /dev/null" : "");
    if (std::system(cmd.c_str()) != 0) std::cerr << "rubcms: warning: the plot failed (" << cmd << ")\n";
  }
  return 0;
}

}  // namespace rub::cms
