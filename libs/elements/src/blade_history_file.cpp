// The blade-law history file reader (blade_history_file.hpp).
#include "rub/elements/blade_history_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "element_support.hpp"
#include "rub/model/error.hpp"
#include "rub/model/input_file.hpp"
#include "table_file.hpp"

namespace rub {

std::vector<BladeLawState> read_blade_history(const BladeHistoryFileSpec& spec, double* time) {
  const std::string file = spec.file.string();
  check_input_file(spec.file, kMaxTableFileBytes, "blade history file");
  std::ifstream in(spec.file);
  if (!in) throw input_error(file, 0, spec.key + ": cannot open the blade history file");
  const std::size_t n = spec.points.size();
  std::vector<BladeLawState> out(n);
  std::vector<long> where(n, 0);  // the line of each point's row at t_use (0: none yet)
  bool any = false;
  double t_use = 0.0;
  std::string line;
  long no = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      if (line != kBladeHistoryHeader)
        throw input_error(file, no, spec.key + ": expected the header " + kBladeHistoryHeader);
      header = true;
      continue;
    }
    std::vector<std::string> f(1);
    for (char c : line) {
      if (c == ',') f.emplace_back();
      else f.back() += c;
    }
    if (f.size() != 6) throw input_error(file, no, spec.key + ": expected 6 fields");
    double t = 0, el = 0;
    BladeLawState s;
    if (!detail::parse_double(f[0], &t) || !detail::parse_double(f[1], &el) ||
        !detail::parse_double(f[3], &s.plastic) || !detail::parse_double(f[4], &s.peak) ||
        !detail::parse_double(f[5], &s.tip_wear) || !std::isfinite(t))
      throw input_error(file, no, spec.key + ": a field is not a number");
    if (el != static_cast<double>(spec.element)) continue;
    const auto it = std::find(spec.points.begin(), spec.points.end(), f[2]);
    if (it == spec.points.end())
      throw input_error(file, no, spec.key + ": point '" + f[2] + "' is not a contact point of element " +
                                      std::to_string(spec.element) +
                                      (n ? " (" + spec.points.front() + " .. " + spec.points.back() + ")" : ""));
    if (!(std::isfinite(s.plastic) && std::isfinite(s.peak) && std::isfinite(s.tip_wear)) ||
        s.plastic < 0.0 || s.peak < s.plastic || s.tip_wear < 0.0)
      throw input_error(file, no, spec.key + ": not a blade-law state (needs 0 <= plastic_set <= "
                                             "peak and tip_wear >= 0)");
    if (any && t < t_use) continue;  // an earlier state
    if (!any || t > t_use) {         // a later one: start again
      t_use = t;
      std::fill(where.begin(), where.end(), 0L);
      any = true;
    }
    const auto k = std::size_t(it - spec.points.begin());
    if (where[k] != 0)
      throw input_error(file, no, spec.key + ": point " + f[2] + " twice (also on line " +
                                      std::to_string(where[k]) + ")");
    out[k] = s;
    where[k] = no;
  }
  if (!header) throw input_error(file, no, spec.key + ": empty blade history file");
  for (std::size_t k = 0; k < n; ++k)
    if (where[k] == 0)
      throw input_error(file, no, spec.key + ": no state for element " + std::to_string(spec.element) +
                                      " point " + spec.points[k] +
                                      (any ? " at t = " + detail::format_number(t_use) : ""));
  if (time) *time = t_use;
  return out;
}

}  // namespace rub
