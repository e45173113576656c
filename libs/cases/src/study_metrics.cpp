// Study metrics from a run folder (rub/cases/study_metrics.hpp).

#include "rub/cases/study_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "json.hpp"
#include "rub/model/error.hpp"

namespace rub {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

double to_number(const std::string& s) {
  if (s.empty()) return kNaN;
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  return end == s.c_str() ? kNaN : x;
}

// A numeric CSV table (history.csv, frf.csv, wear.csv), only the columns asked for.
struct Table {
  std::vector<std::vector<double>> columns;  // one per name asked for
  size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
};

// Reads the named columns; false when the file is missing or has no header.
// Throws InputError when a column is not in the header. Rows cut short (a run
// killed while writing) are skipped.
bool read_table(const std::filesystem::path& file, const std::vector<std::string>& names, Table* t) {
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line)) return false;
  const std::vector<std::string> header = split(line);
  std::vector<size_t> index;
  for (const auto& n : names) {
    const auto it = std::find(header.begin(), header.end(), n);
    if (it == header.end()) {
      std::string list;
      for (const auto& h : header) list += (list.empty() ? "" : ", ") + h;
      throw InputError(file.string() + ": no column '" + n + "' (columns: " + list + ")");
    }
    index.push_back(static_cast<size_t>(it - header.begin()));
  }
  t->columns.assign(names.size(), {});
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    if (cells.size() != header.size()) continue;
    for (size_t k = 0; k < index.size(); ++k) t->columns[k].push_back(to_number(cells[index[k]]));
  }
  return true;
}

// The number (or true/false) at a dotted path of summary.json.
double json_value(const std::filesystem::path& file, const std::string& key) {
  std::ifstream in(file);
  if (!in) return kNaN;
  std::ostringstream s;
  s << in.rdbuf();
  return detail::json_number_at(s.str(), key).value_or(kNaN);
}

// The last snapshot of wear.csv: (element, track) -> wear by cell.
std::map<std::pair<long, std::string>, std::vector<double>> last_wear_maps(
    const std::filesystem::path& file, long element) {
  std::map<std::pair<long, std::string>, std::vector<double>> maps;
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line)) return maps;
  const std::vector<std::string> header = split(line);
  const std::vector<std::string> want = {"t", "element", "track", "cell", "wear"};
  std::vector<size_t> ix;
  for (const auto& w : want) {
    const auto it = std::find(header.begin(), header.end(), w);
    if (it == header.end())
      throw InputError(file.string() + ": no column '" + w + "' (expected t,element,track,cell,angle,wear)");
    ix.push_back(static_cast<size_t>(it - header.begin()));
  }
  double t_last = -std::numeric_limits<double>::infinity();
  while (std::getline(in, line)) {
    const auto c = split(line);
    if (c.size() != header.size()) continue;
    const double t = to_number(c[ix[0]]);
    const long e = std::lround(to_number(c[ix[1]]));
    const double w = to_number(c[ix[4]]);
    const long cell = std::lround(to_number(c[ix[3]]));
    if (!std::isfinite(t) || cell < 0 || (element > 0 && e != element)) continue;
    if (t > t_last) {
      t_last = t;
      maps.clear();
    }
    if (t < t_last) continue;
    auto& m = maps[{e, c[ix[2]]}];
    if (m.size() <= static_cast<size_t>(cell)) m.resize(static_cast<size_t>(cell) + 1, 0.0);
    m[static_cast<size_t>(cell)] = w;
  }
  return maps;
}

// The dominant harmonic k >= 1 of a map over its cells (0 for a map without wear).
int dominant_lobes(const std::vector<double>& wear) {
  const size_t n = wear.size();
  double best = 0.0;
  int lobes = 0;
  for (size_t k = 1; k <= n / 2; ++k) {
    std::complex<double> sum = 0.0;
    for (size_t j = 0; j < n; ++j)
      sum += wear[j] * std::polar(1.0, -2.0 * M_PI * double(k * j) / double(n));
    const double amp = std::abs(sum);
    if (amp > best * (1.0 + 1e-12)) best = amp, lobes = static_cast<int>(k);
  }
  return best > 0.0 ? lobes : 0;
}

double evaluate(const MetricSpec& m, const std::filesystem::path& dir, bool transient,
                const std::string& status) {
  if (m.kind == "failed") return status == "ok" ? 0.0 : 1.0;
  if (m.kind == "summary") return json_value(dir / "summary.json", m.key);
  if (m.kind == "max_wear" || m.kind == "lobes") {
    const auto maps = last_wear_maps(dir / "wear.csv", m.element);
    if (maps.empty()) return kNaN;
    double peak = 0.0;
    const std::vector<double>* worst = nullptr;
    for (const auto& [key, map] : maps)
      for (double w : map)
        if (!worst || w > peak) peak = w, worst = &map;
    return m.kind == "max_wear" ? peak : dominant_lobes(*worst);
  }
  const std::filesystem::path file = dir / (transient ? "history.csv" : "frf.csv");
  Table t;
  if (m.kind == "stable") {
    if (!read_table(file, {"stable"}, &t) || t.rows() == 0) return kNaN;
    for (double s : t.columns[0])
      if (s != 1.0) return 0.0;
    return 1.0;
  }
  const std::string x = transient ? "t" : "omega";
  if (!read_table(file, {x, m.channel}, &t) || t.rows() == 0) return kNaN;
  const auto& xs = t.columns[0];
  const auto& ys = t.columns[1];
  if (m.kind == "final") {
    for (size_t i = ys.size(); i-- > 0;)
      if (!std::isnan(ys[i])) return ys[i];
    return kNaN;
  }
  double best = kNaN, at = kNaN;
  for (size_t i = 0; i < ys.size(); ++i) {
    if (m.kind == "max" && transient && xs[i] < m.after) continue;
    const double y = m.kind == "max" && m.abs ? std::abs(ys[i]) : ys[i];
    if (std::isnan(y)) continue;
    if (std::isnan(best) || y > best) best = y, at = xs[i];
  }
  return m.kind == "hb_peak_speed" ? at : best;
}

}  // namespace

const std::vector<std::string>& metric_kinds() {
  static const std::vector<std::string> kinds = {"max",      "final", "summary", "failed",
                                                 "max_wear", "lobes", "hb_peak", "hb_peak_speed",
                                                 "stable"};
  return kinds;
}

std::vector<double> evaluate_metrics(const std::vector<MetricSpec>& metrics,
                                     const std::filesystem::path& dir, bool transient,
                                     const std::string& status) {
  std::vector<double> out;
  for (const auto& m : metrics) out.push_back(evaluate(m, dir, transient, status));
  return out;
}

}  // namespace rub
