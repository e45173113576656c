// Matrix Market and DOF-map CSV writers (model_writers.hpp).
#include "rub/model/model_writers.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "rub/model/error.hpp"

namespace rub {
namespace {

std::ofstream open_for_writing(const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path.string() + ": cannot be written");
  return out;
}

void close_checked(std::ofstream& out, const std::filesystem::path& path) {
  out.close();
  if (!out) throw InputError(path.string() + ": writing failed (disk full?)");
}

}  // namespace

void write_matrix_market(const std::filesystem::path& path, const Eigen::MatrixXd& a,
                         const std::string& comment) {
  RUB_DEMAND(a.rows() == a.cols(), "write_matrix_market: the matrix must be square");
  std::ofstream out = open_for_writing(path);
  out << "%%MatrixMarket matrix coordinate real symmetric\n";
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "% " << line << "\n";
  Index nnz = 0;
  for (Index j = 0; j < a.cols(); ++j)
    for (Index i = j; i < a.rows(); ++i) nnz += a(i, j) != 0.0;
  out << a.rows() << " " << a.cols() << " " << nnz << "\n";
  char buffer[96];  // two 20-digit longs, a %.17g double (<= 24), spaces, newline
  for (Index j = 0; j < a.cols(); ++j)
    for (Index i = j; i < a.rows(); ++i)
      if (a(i, j) != 0.0) {
        std::snprintf(buffer, sizeof buffer, "%ld %ld %.17g\n", static_cast<long>(i + 1),
                      static_cast<long>(j + 1), a(i, j));
        out << buffer;
      }
  close_checked(out, path);
}

void write_dof_csv(const std::filesystem::path& path, const DofMap& dofs) {
  std::ofstream out = open_for_writing(path);
  out << "index,node,component,partition\n";
  for (Index i = 0; i < dofs.size(); ++i) {
    const DofInfo& d = dofs[i];
    std::string partition(partition_name(d.partition));
    if (d.partition == Partition::blade && d.blade >= 0) partition += std::to_string(d.blade);
    out << i + 1 << "," << d.node << "," << d.component << "," << partition << "\n";
  }
  close_checked(out, path);
}

}  // namespace rub
