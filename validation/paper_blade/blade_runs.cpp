// Measurements of the full-chord blade suites (blade_runs.hpp).

#include "blade_runs.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace rub::validation::blade {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

// claims.csv holds one run of the suite: cleared when the suite starts.
const bool kClaimsCleared = [] {
  std::error_code ec;
  fs::remove(output_root() / "claims.csv", ec);
  return true;
}();

Revolutions revolutions(const Table& h, const std::string& channel) {
  const auto &t = h["t"], &theta = h["theta"], &omega = h["omega"], &y = h[channel];
  Revolutions r;
  long current = -1;
  double t0 = 0.0, wsum = 0.0, amp = 0.0;
  size_t n = 0;
  for (size_t j = 0; j < t.size(); ++j) {
    const long k = static_cast<long>(std::floor(theta[j] / (2.0 * kPi)));
    if (k != current) {
      if (current >= 0 && n > 0) {
        r.t.push_back(0.5 * (t0 + t[j - 1]));
        r.omega.push_back(wsum / double(n));
        r.amp.push_back(amp);
      }
      current = k, t0 = t[j], wsum = 0.0, amp = 0.0, n = 0;
    }
    wsum += omega[j];
    amp = std::max(amp, std::abs(y[j]));
    ++n;
  }
  return r;  // the last, partial revolution is left out
}

Peak peak(const Revolutions& r) {
  if (r.size() < 3) throw std::runtime_error("peak: fewer than 3 revolutions");
  Peak p;
  p.index = size_t(std::max_element(r.amp.begin(), r.amp.end()) - r.amp.begin());
  p.amp = r.amp[p.index];
  p.omega = r.omega[p.index];
  p.t = r.t[p.index];
  if (p.index > 0 && p.index + 1 < r.size()) {
    const double y0 = r.amp[p.index - 1], y1 = r.amp[p.index], y2 = r.amp[p.index + 1];
    const double den = y0 - 2.0 * y1 + y2;
    if (den < 0.0) {
      const double s = std::clamp(0.5 * (y0 - y2) / den, -1.0, 1.0);  // in revolutions
      const double dw = 0.5 * (r.omega[p.index + 1] - r.omega[p.index - 1]);
      p.omega += s * dw;
    }
  }
  return p;
}

Line fit_line(const std::vector<double>& x, const std::vector<double>& y, double x0, double x1) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  Line l;
  for (size_t j = 0; j < x.size(); ++j) {
    if (x[j] < x0 || x[j] > x1) continue;
    sx += x[j], sy += y[j], sxx += x[j] * x[j], sxy += x[j] * y[j], syy += y[j] * y[j];
    ++l.points;
  }
  const double n = double(l.points);
  if (l.points < 3) return l;
  const double vx = sxx - sx * sx / n, vy = syy - sy * sy / n, cxy = sxy - sx * sy / n;
  l.slope = cxy / vx;
  l.intercept = (sy - l.slope * sx) / n;
  l.r2 = vy > 0.0 ? cxy * cxy / (vx * vy) : 1.0;
  return l;
}

std::vector<WearMap> read_wear(const fs::path& csv, int element) {
  std::ifstream in(csv);
  if (!in) throw std::runtime_error(csv.string() + ": cannot open");
  std::string line;
  std::getline(in, line);  // t,element,track,cell,angle,wear
  std::vector<WearMap> maps;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string f[6];
    for (auto& x : f) std::getline(s, x, ',');
    if (std::stoi(f[1]) != element) continue;
    const double t = std::stod(f[0]);
    if (maps.empty() || maps.back().t != t) maps.push_back({t, {}, {}});
    maps.back().angle.push_back(std::stod(f[4]));
    maps.back().wear.push_back(std::stod(f[5]));
  }
  std::stable_sort(maps.begin(), maps.end(), [](const WearMap& a, const WearMap& b) { return a.t < b.t; });
  return maps;
}

std::complex<double> wear_harmonic(const WearMap& m, int k) {
  std::complex<double> c = 0.0;
  for (size_t j = 0; j < m.wear.size(); ++j) c += m.wear[j] * std::polar(1.0, -k * m.angle[j]);
  return c * (2.0 / double(m.wear.size()));
}

int dominant_lobes(const WearMap& m) {
  int best = 0;
  double amp = 0.0;
  for (int k = 1; k <= int(m.wear.size() / 2); ++k)
    if (const double a = std::abs(wear_harmonic(m, k)); a > amp) amp = a, best = k;
  return best;
}

double raggedness(const WearMap& m, int above) {
  double lo = 0.0, hi = 0.0;
  for (int k = 1; k <= int(m.wear.size() / 2); ++k) (k <= above ? lo : hi) += std::norm(wear_harmonic(m, k));
  return lo > 0.0 ? std::sqrt(hi / lo) : 0.0;
}

double max_wear(const WearMap& m) { return *std::max_element(m.wear.begin(), m.wear.end()); }

double first_contact_outside(const Table& h, const std::string& contact, double angle, double spot,
                             double half_width, double t0) {
  const auto &t = h["t"], &theta = h["theta"], &c = h[contact];
  for (size_t j = 0; j < t.size(); ++j) {
    if (t[j] < t0 || c[j] < 0.5) continue;
    const double d = std::remainder(theta[j] + angle - spot, 2.0 * kPi);
    if (std::abs(d) > half_width) return t[j];
  }
  return -1.0;
}

double first_contact(const Table& h, const std::string& contact) {
  const auto &t = h["t"], &c = h[contact];
  for (size_t j = 0; j < t.size(); ++j)
    if (c[j] > 0.5) return t[j];
  return -1.0;
}

std::vector<std::string> sets(const std::vector<std::string>& key_values) {
  std::vector<std::string> out;
  for (const auto& kv : key_values) out.insert(out.end(), {"--set", kv});
  return out;
}

fs::path rubtm(const std::string& case_name, const std::string& name, const std::vector<std::string>& args) {
  const fs::path out = output_root() / name;
  std::vector<std::string> all = {(source_dir() / "data" / "paper" / case_name).string(), "-o", out.string()};
  all.insert(all.end(), args.begin(), args.end());
  INFO("rubtm ", case_name, " -> ", name);
  REQUIRE(run_rubtm(all) == 0);
  return out;
}

void claim(const std::string& id, const std::string& paper, const std::string& measured, bool holds) {
  std::cout << "paper_blade [" << id << "] paper: " << paper << " | rub: " << measured
            << " | holds: " << (holds ? "yes" : "no") << "\n";
  const fs::path csv = output_root() / "claims.csv";
  const bool fresh = !fs::exists(csv);
  std::ofstream out(csv, std::ios::app);
  if (fresh) out << "id|paper|rub|holds\n";
  out << id << "|" << paper << "|" << measured << "|" << (holds ? "yes" : "no") << "\n";
}

}  // namespace rub::validation::blade
