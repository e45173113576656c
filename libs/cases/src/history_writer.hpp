#pragma once
// history.csv writer of the transient job (private to libs/cases).
//
// Rows at t_k = k * interval, k = 0, 1, ..., up to the duration. Within an
// accepted step [t0, t1] the state is the cubic Hermite interpolant of q and v
// at the step ends (exact for cubic motion, third order otherwise), so the
// rows do not depend on the steps taken. Probe channels are evaluated at the
// interpolated state, on the step from t0 to t_k, with the element's
// committed history as the marcher holds it after the step.

#include <filesystem>
#include <string>
#include <vector>

#include "rub/cases/case.hpp"
#include "rub/cases/output_folder.hpp"
#include "rub/timedomain/marcher.hpp"

namespace rub::detail {

// Cubic Hermite interpolation on [t0, t1] at t: q and v.
void hermite(double t0, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0, double t1,
             const Eigen::VectorXd& q1, const Eigen::VectorXd& v1, double t, Eigen::VectorXd* q,
             Eigen::VectorXd* v);

class HistoryWriter {
 public:
  HistoryWriter(const Case& c, std::filesystem::path file);
  HistoryWriter(const HistoryWriter&) = delete;
  HistoryWriter& operator=(const HistoryWriter&) = delete;

  // A fresh file: the header and the row at t = 0.
  void start(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0, const Marcher& marcher);
  // Continues a file written up to `bytes` (later rows are dropped) with row `next_row`.
  void resume(long next_row, long bytes);
  // Writes the rows inside (from.t, to.t].
  void on_step(const MarchPoint& from, const MarchPoint& to, const Marcher& marcher);
  // Hands the rows to the OS (whole rows only, as they go too); returns the file size
  // (for checkpoints).
  long flush();
  long next_row() const { return next_row_; }
  long rows_written() const { return next_row_; }

 private:
  void write_row(double t, const Instant& from, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                 const Marcher& marcher);

  const Case& case_;
  std::filesystem::path file_;
  RowFile out_;
  long next_row_ = 0;
  long last_row_ = 0;  // index of the last row (t <= duration)
  std::string line_;
  Eigen::VectorXd q_, v_;
  // Probe channels grouped per element: marcher index, local scratch, values.
  struct ProbeGroup {
    size_t element = 0;  // index into Case::elements
    size_t marcher_index = 0;
    std::vector<size_t> columns;  // channel index per probe value used
    std::vector<size_t> probes;
    Eigen::VectorXd q, v, values;
  };
  std::vector<ProbeGroup> groups_;
  std::vector<double> row_;
};

}  // namespace rub::detail
