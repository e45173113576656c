#include "rub/elements/wipeout.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include "element_support.hpp"
#include "table_file.hpp"

namespace rub {
namespace {

bool number_of(const std::string& s, double* x) {
  return detail::parse_double(s, x) && std::isfinite(*x);
}

// i with v[i] <= x <= v[i + 1]; false when x is outside [v.front(), v.back()].
bool bracket(const std::vector<double>& v, double x, std::size_t* i) {
  if (!(x >= v.front() && x <= v.back())) return false;
  const auto it = std::upper_bound(v.begin(), v.end(), x);
  *i = std::min<std::size_t>(static_cast<std::size_t>(it - v.begin()), v.size() - 1) - 1;
  return true;
}

}  // namespace

WipeoutTable read_wipeout_table(const std::filesystem::path& path, const std::string& key) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw input_error(file, 0, key + ": cannot open the wipeout table");
  WipeoutTable t;
  std::string line;
  long no = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++no;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    const auto f = detail::split_fields(line);
    if (f.empty()) continue;
    if (!header) {
      if (f.size() < 3)
        throw input_error(file, no, key + ": the first row needs a label and >= 2 speeds");
      for (std::size_t k = 1; k < f.size(); ++k) {
        double v = 0.0;
        if (!number_of(f[k], &v))
          throw input_error(file, no, key + ": speed '" + f[k] + "' is not a number");
        if (v < 0.0) throw input_error(file, no, key + ": speeds must be >= 0");
        if (!t.speeds.empty() && !(v > t.speeds.back()))
          throw input_error(file, no, key + ": speeds must increase strictly");
        t.speeds.push_back(v);
      }
      header = true;
      continue;
    }
    if (f.size() != t.speeds.size() + 1)
      throw input_error(file, no,
                        key + ": expected a depth and " + std::to_string(t.speeds.size()) +
                            " forces, found " + std::to_string(f.size()) + " fields");
    double depth = 0.0;
    if (!number_of(f[0], &depth))
      throw input_error(file, no, key + ": depth '" + f[0] + "' is not a number");
    if (t.depths.empty() ? depth != 0.0 : !(depth > t.depths.back()))
      throw input_error(file, no, key + ": depths must start at 0 and increase strictly");
    t.depths.push_back(depth);
    for (std::size_t k = 1; k < f.size(); ++k) {
      double v = 0.0;
      if (!number_of(f[k], &v))
        throw input_error(file, no, key + ": force '" + f[k] + "' is not a number");
      if (v < 0.0) throw input_error(file, no, key + ": forces must be >= 0");
      if (t.depths.size() == 1 && v != 0.0)
        throw input_error(file, no, key + ": the force at depth 0 must be 0");
      t.forces.push_back(v);
    }
  }
  if (t.depths.size() < 2) throw input_error(file, no, key + ": the table needs >= 2 depth rows");
  return t;
}

Wipeout::Wipeout(WipeoutParams p) : p_(std::move(p)) {
  const std::string type = "wipeout";
  detail::require_non_negative(p_.where, type, "density", p_.density);
  detail::require_non_negative(p_.where, type, "width", p_.width);
  const double half_pi = 0.5 * std::numbers::pi;
  if (!(p_.stagger > -half_pi && p_.stagger <= half_pi))
    detail::bad_param(p_.where, type, "stagger", p_.stagger, "must be in (-pi/2, pi/2]");
  cos_ = std::cos(p_.stagger);
  sin_ = std::sin(p_.stagger);
  if (p_.use_table) {
    const WipeoutTable& t = p_.table;
    const std::string prefix = p_.where.empty() ? type : p_.where;
    if (t.depths.size() < 2 || t.speeds.size() < 2 ||
        t.forces.size() != t.depths.size() * t.speeds.size())
      throw InputError(prefix + " table: needs >= 2 depths, >= 2 speeds and a force for each pair");
    for (std::size_t i = 1; i < t.depths.size(); ++i)
      if (!(t.depths[i] > t.depths[i - 1]) || t.depths[0] != 0.0)
        throw InputError(prefix + " table: depths must start at 0 and increase strictly");
    for (std::size_t k = 1; k < t.speeds.size(); ++k)
      if (!(t.speeds[k] > t.speeds[k - 1]) || t.speeds[0] < 0.0)
        throw InputError(prefix + " table: speeds must be >= 0 and increase strictly");
    for (std::size_t k = 0; k < t.speeds.size(); ++k)
      if (t.forces[k] != 0.0) throw InputError(prefix + " table: the force at depth 0 must be 0");
    for (double f : t.forces)
      if (!(f >= 0.0) || !std::isfinite(f))
        throw InputError(prefix + " table: forces must be >= 0");
  }
}

Status Wipeout::force(double delta, double v, WipeoutForce* out) const {
  WipeoutForce& f = *out;
  f = WipeoutForce{};
  if (!(delta > 0.0)) return std::isfinite(delta) && std::isfinite(v) ? Status::ok : Status::retry;
  const double s = v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
  if (!p_.use_table) {
    // F = -rho delta b |v| v cos(beta) (cos(beta) e_t - sin(beta) e_a)
    const double c = p_.density * p_.width;
    const double m = c * delta * std::abs(v) * v;  // rho delta b |v| v
    const double m_delta = c * std::abs(v) * v, m_speed = 2.0 * c * delta * std::abs(v);
    f.t = -m * cos_ * cos_, f.a = m * cos_ * sin_;
    f.t_delta = -m_delta * cos_ * cos_, f.a_delta = m_delta * cos_ * sin_;
    f.t_speed = -m_speed * cos_ * cos_, f.a_speed = m_speed * cos_ * sin_;
    return Status::ok;
  }
  const WipeoutTable& t = p_.table;
  const double speed = std::abs(v);
  std::size_t i = 0, k = 0;
  if (!bracket(t.depths, delta, &i) || !bracket(t.speeds, speed, &k)) return Status::retry;
  const std::size_t ns = t.speeds.size();
  const double hd = t.depths[i + 1] - t.depths[i], hv = t.speeds[k + 1] - t.speeds[k];
  const double x = (delta - t.depths[i]) / hd, y = (speed - t.speeds[k]) / hv;
  const double f00 = t.forces[i * ns + k], f01 = t.forces[i * ns + k + 1];
  const double f10 = t.forces[(i + 1) * ns + k], f11 = t.forces[(i + 1) * ns + k + 1];
  const double F = (1 - x) * (1 - y) * f00 + (1 - x) * y * f01 + x * (1 - y) * f10 + x * y * f11;
  const double F_delta = ((1 - y) * (f10 - f00) + y * (f11 - f01)) / hd;
  const double F_speed = ((1 - x) * (f01 - f00) + x * (f11 - f10)) / hv * s;  // d|v|/dv = s
  // Direction -n = -s (cos(beta) e_t - sin(beta) e_a).
  f.t = -s * F * cos_, f.a = s * F * sin_;
  f.t_delta = -s * F_delta * cos_, f.a_delta = s * F_delta * sin_;
  f.t_speed = -s * F_speed * cos_, f.a_speed = s * F_speed * sin_;
  return Status::ok;
}

double stagger_from_points(double radius, double dphi_le, double dphi_te, double z_le,
                           double z_te) {
  const double dz = z_te - z_le;
  const double dt = radius * (dphi_te - dphi_le);
  if (dz == 0.0) return dt == 0.0 ? 0.0 : 0.5 * std::numbers::pi;
  return std::atan(dt / dz);
}

}  // namespace rub
