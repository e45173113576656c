#include "contacts_writer.hpp"

#include <cmath>
#include <fstream>
#include <numbers>

#include "rub/model/error.hpp"

namespace rub::detail {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

void gather(const Element& e, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
            Eigen::VectorXd* ql, Eigen::VectorXd* vl) {
  const auto dofs = e.dofs();
  for (size_t i = 0; i < dofs.size(); ++i) {
    (*ql)[static_cast<Index>(i)] = q[dofs[i]];
    (*vl)[static_cast<Index>(i)] = v[dofs[i]];
  }
}

}  // namespace

ContactsWriter::ContactsWriter(const Case& c, std::filesystem::path file)
    : case_(c), file_(std::move(file)) {
  for (size_t i = 0; i < c.elements.size(); ++i) {
    const auto* points = dynamic_cast<const ContactPoints*>(c.elements[i].get());
    if (!points || points->contact_points() < 1) continue;
    Group g;
    g.element = i;
    g.marcher_index = c.damping.size() + i;
    g.points = points;
    const Index n = static_cast<Index>(c.elements[i]->dofs().size());
    g.q.resize(n);
    g.v.resize(n);
    const size_t m = static_cast<size_t>(points->contact_points());
    g.now.assign(m, 0);
    g.before.assign(m, 0);
    g.touched.assign(m, 0);
    groups_.push_back(std::move(g));
  }
}

void ContactsWriter::sample(const Step& step, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                            const Marcher& marcher, bool count) {
  for (Group& g : groups_) {
    gather(*case_.elements[g.element], q, v, &g.q, &g.v);
    g.points->contact_states(step, g.q, g.v, marcher.history(g.marcher_index), g.now);
    for (size_t i = 0; i < g.now.size(); ++i) {
      if (count && g.now[i] && !g.before[i]) ++g.contacts;
      if (g.now[i]) g.touched[i] = 1;
      g.before[i] = g.now[i];
    }
  }
}

void ContactsWriter::start(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0,
                           const Marcher& marcher) {
  if (!active()) return;
  out_.create(file_, "element,revolution,t_start,t_end,contacts,points");
  previous_.clear();
  const Instant i0 = case_.schedule->at(0.0);
  theta0_ = i0.theta;
  t_start_ = t_last_ = 0.0;
  revolution_ = 0;
  sample(Step{i0, i0}, q0, v0, marcher, false);
}

void ContactsWriter::write_revolution(double t_end) {
  for (Group& g : groups_) {
    long points = 0;
    for (size_t i = 0; i < g.touched.size(); ++i) {
      points += g.touched[i];
      g.touched[i] = g.before[i];  // in contact across the boundary: touches the next one too
    }
    char buf[160];
    std::snprintf(buf, sizeof(buf), "%zu,%ld,%.17g,%.17g,%ld,%ld", g.element + 1, revolution_,
                  t_start_, t_end, g.contacts, points);
    out_.add_row(buf);
    g.contacts = 0;
  }
}

void ContactsWriter::on_step(const MarchPoint& from, const MarchPoint& to,
                             const Marcher& marcher) {
  if (!active()) return;
  // Revolution boundaries passed in this step, at the interpolated times.
  const double a0 = std::abs(from.instant.theta - theta0_), a1 = std::abs(to.instant.theta - theta0_);
  while (a1 >= kTwoPi * static_cast<double>(revolution_ + 1)) {
    const double boundary = kTwoPi * static_cast<double>(revolution_ + 1);
    const double s = a1 > a0 ? (boundary - a0) / (a1 - a0) : 1.0;
    const double t = from.instant.t + std::min(1.0, std::max(0.0, s)) * (to.instant.t - from.instant.t);
    write_revolution(t);
    t_start_ = t;
    ++revolution_;
  }
  sample(Step{from.instant, to.instant}, *to.q, *to.v, marcher, true);
  t_last_ = to.instant.t;
}

void ContactsWriter::finish() {
  if (!out_.is_open()) return;
  if (t_last_ > t_start_) write_revolution(t_last_);
  out_.flush();
}

void ContactsWriter::checkpoint(const std::filesystem::path& state_file, double t) {
  if (!out_.is_open()) return;
  std::vector<double> s = {t, static_cast<double>(out_.flush()), theta0_, t_start_, t_last_,
                           static_cast<double>(revolution_)};
  for (const Group& g : groups_) {
    s.push_back(static_cast<double>(g.contacts));
    for (size_t i = 0; i < g.now.size(); ++i) s.push_back(g.before[i] + 2.0 * g.touched[i]);
  }
  // The previous record first (the checkpoint.bin on disk until the caller
  // replaces it), then this one.
  std::vector<double> both = previous_;
  if (both.empty()) both = s;
  both.insert(both.end(), s.begin(), s.end());
  write_file_atomically(state_file,
                        std::string_view(reinterpret_cast<const char*>(both.data()),
                                         both.size() * sizeof(double)),
                        true);
  previous_ = std::move(s);
}

void ContactsWriter::resume(const std::filesystem::path& state_file, double t) {
  if (!active()) return;
  size_t n = 6;
  for (const Group& g : groups_) n += 1 + g.now.size();
  std::vector<double> both(2 * n);
  std::ifstream in(state_file, std::ios::binary);
  in.read(reinterpret_cast<char*>(both.data()),
          static_cast<std::streamsize>(both.size() * sizeof(double)));
  if (!in || in.peek() != std::char_traits<char>::eof())
    throw InputError(state_file.string() + ": does not match the checkpoint: cannot restart");
  // The record of the checkpoint's time: the last one, or the one before when the
  // run stopped between writing this file and checkpoint.bin.
  const double* s = both[n] == t ? both.data() + n : both[0] == t ? both.data() : nullptr;
  if (!s || !(s[1] >= 0.0 && s[1] < 1e15) || !(s[5] >= 0.0 && s[5] < 1e15))
    throw InputError(state_file.string() + ": does not match the checkpoint: cannot restart");
  out_.resume(file_, static_cast<std::uintmax_t>(s[1]));
  previous_.assign(s, s + n);
  theta0_ = s[2];
  t_start_ = s[3];
  t_last_ = s[4];
  revolution_ = static_cast<long>(s[5]);
  size_t k = 6;
  for (Group& g : groups_) {
    g.contacts = static_cast<long>(s[k++]);
    for (size_t i = 0; i < g.now.size(); ++i) {
      const int bits = static_cast<int>(s[k++]);
      g.before[i] = g.now[i] = static_cast<unsigned char>(bits & 1);
      g.touched[i] = static_cast<unsigned char>((bits >> 1) & 1);
    }
  }
}

}  // namespace rub::detail
