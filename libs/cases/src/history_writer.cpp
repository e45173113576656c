#include "history_writer.hpp"

#include <charconv>
#include <cmath>

#include "rub/model/error.hpp"

namespace rub::detail {
namespace {

void append_number(std::string* line, double x) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof(buf), x);
  line->append(buf, r.ptr);
}

}  // namespace

void hermite(double t0, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0, double t1,
             const Eigen::VectorXd& q1, const Eigen::VectorXd& v1, double t, Eigen::VectorXd* q,
             Eigen::VectorXd* v) {
  const double h = t1 - t0;
  if (!(h > 0.0)) {
    *q = q1;
    *v = v1;
    return;
  }
  double s = (t - t0) / h;
  s = std::min(1.0, std::max(0.0, s));
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2,
               h11 = s3 - s2;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s,
               d11 = 3 * s2 - 2 * s;
  *q = h00 * q0 + (h10 * h) * v0 + h01 * q1 + (h11 * h) * v1;
  *v = (d00 / h) * q0 + d10 * v0 + (d01 / h) * q1 + d11 * v1;
}

HistoryWriter::HistoryWriter(const Case& c, std::filesystem::path file)
    : case_(c), file_(std::move(file)) {
  const double interval = c.output.interval;
  last_row_ = static_cast<long>(std::floor(c.duration / interval * (1.0 + 1e-12) + 1e-9));
  const size_t n_damping = c.damping.size();
  for (size_t k = 0; k < c.output.channels.size(); ++k) {
    const Channel& ch = c.output.channels[k];
    if (ch.kind != Channel::Kind::probe) continue;
    ProbeGroup* g = nullptr;
    for (auto& existing : groups_)
      if (existing.element == ch.element) g = &existing;
    if (!g) {
      groups_.emplace_back();
      g = &groups_.back();
      g->element = ch.element;
      g->marcher_index = n_damping + ch.element;
      const Element& e = *c.elements[ch.element];
      g->q.resize(static_cast<Index>(e.dofs().size()));
      g->v.resize(static_cast<Index>(e.dofs().size()));
      g->values.resize(static_cast<Index>(e.probe_names().size()));
    }
    g->columns.push_back(k);
    g->probes.push_back(ch.probe);
  }
  row_.resize(c.output.channels.size());
}

void HistoryWriter::start(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0,
                          const Marcher& marcher) {
  std::string header = "t,theta,omega";
  for (const auto& ch : case_.output.channels) header += "," + ch.label;
  out_.create(file_, header);
  const Instant i0 = case_.schedule->at(0.0);
  write_row(0.0, i0, q0, v0, marcher);
  next_row_ = 1;
  flush();
}

void HistoryWriter::resume(long next_row, long bytes) {
  if (bytes < 0) throw InputError(file_.string() + ": the checkpoint's position is negative");
  out_.resume(file_, static_cast<std::uintmax_t>(bytes));
  next_row_ = next_row;
}

void HistoryWriter::write_row(double t, const Instant& from, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& v, const Marcher& marcher) {
  const Instant at = case_.schedule->at(t);
  for (size_t k = 0; k < case_.output.channels.size(); ++k) {
    const Channel& ch = case_.output.channels[k];
    if (ch.kind == Channel::Kind::displacement) row_[k] = q(ch.dof);
    else if (ch.kind == Channel::Kind::velocity) row_[k] = v(ch.dof);
  }
  for (auto& g : groups_) {
    const Element& e = *case_.elements[g.element];
    const auto dofs = e.dofs();
    for (size_t i = 0; i < dofs.size(); ++i) {
      g.q(static_cast<Index>(i)) = q(dofs[i]);
      g.v(static_cast<Index>(i)) = v(dofs[i]);
    }
    g.values.setZero();
    e.probe(Step{from, at}, g.q, g.v, marcher.history(g.marcher_index), g.values);
    for (size_t j = 0; j < g.columns.size(); ++j)
      row_[g.columns[j]] = g.values(static_cast<Index>(g.probes[j]));
  }
  line_.clear();
  append_number(&line_, t);
  line_ += ',';
  append_number(&line_, at.theta);
  line_ += ',';
  append_number(&line_, at.omega);
  for (double x : row_) {
    line_ += ',';
    append_number(&line_, x);
  }
  out_.add_row(line_);
}

void HistoryWriter::on_step(const MarchPoint& from, const MarchPoint& to, const Marcher& marcher) {
  const double interval = case_.output.interval;
  const double t0 = from.instant.t, t1 = to.instant.t;
  const double slack = 1e-12 * std::max(1.0, std::abs(t1));
  while (next_row_ <= last_row_) {
    const double t = static_cast<double>(next_row_) * interval;
    if (t > t1 + slack) break;
    hermite(t0, *from.q, *from.v, t1, *to.q, *to.v, t, &q_, &v_);
    write_row(t, from.instant, q_, v_, marcher);
    ++next_row_;
  }
}

long HistoryWriter::flush() { return static_cast<long>(out_.flush()); }

}  // namespace rub::detail
