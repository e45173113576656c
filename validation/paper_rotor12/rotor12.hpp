#pragma once
// Shared measurements of the paper's twelve-blade rotor suites (validation/paper_rotor12):
// the case files in data/paper/paper_rotor12_*.toml, blade 1's mid-chord tip motion in
// blade-local components (blade 1 sits at angle 0 of the model frame, so x is radial,
// y tangential in the rotation sense, z axial downstream; the MC point is the mean of the
// b01le and b01te tip nodes), the envelope per revolution of a sweep, and the plots
// (plot_rotor12.py, python3 + matplotlib; best effort like rubplot.py).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "suite.hpp"

namespace rub::validation::rotor12 {

inline std::filesystem::path paper_case(const std::string& name) {
  return source_dir() / "data" / "paper" / name;
}

// Blade 1's mid-chord tip displacement, component c = "x" (radial), "y" (tangential),
// "z" (axial): the mean of its two tip nodes.
inline std::vector<double> tip(const Table& h, const std::string& c) {
  const auto& le = h["b01le." + c];
  const auto& te = h["b01te." + c];
  std::vector<double> u(le.size());
  for (size_t i = 0; i < u.size(); ++i) u[i] = 0.5 * (le[i] + te[i]);
  return u;
}

// Per whole revolution of the rotor (theta from 2 pi k to 2 pi (k + 1)): the mean speed
// (Hz) and the largest |x| over the revolution.
struct Envelope {
  std::vector<double> hz, peak;
  size_t argmax() const {
    return static_cast<size_t>(std::max_element(peak.begin(), peak.end()) - peak.begin());
  }
};
inline Envelope envelope(const Table& h, const std::vector<double>& x) {
  Envelope e;
  const auto& theta = h["theta"];
  const auto& omega = h["omega"];
  long current = 0;
  double wsum = 0.0, m = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const long k = static_cast<long>(std::floor(theta[i] / (2.0 * std::numbers::pi)));
    if (k != current) {
      if (n > 0) e.hz.push_back(wsum / static_cast<double>(n) / (2.0 * std::numbers::pi)),
          e.peak.push_back(m);
      current = k, wsum = 0.0, m = 0.0, n = 0;
    }
    wsum += omega[i], m = std::max(m, std::abs(x[i])), ++n;
  }
  return e;  // the last, incomplete revolution is left out
}

// Runs validation/paper_rotor12/plot_rotor12.py FIGURE OUT [args]: false (and why) when
// python3 or matplotlib is missing.
inline bool plot(const std::string& figure, const std::vector<std::string>& args) {
  std::string cmd = "/usr/bin/python3 '" +
                    (source_dir() / "validation/paper_rotor12/plot_rotor12.py").string() + "' " +
                    figure;
  for (const std::string& a : args) cmd += " '" + a + "'";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) std::cerr << "paper_rotor12: plotting failed (" << cmd << ")\n";
  return rc == 0;
}

}  // namespace rub::validation::rotor12
