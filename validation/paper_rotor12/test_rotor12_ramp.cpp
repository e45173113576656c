// The paper's idealised twelve-blade rotor on a casing ramp at low speed (Figs 10, 11):
// data/paper/paper_rotor12_ramp.toml, the 102-DOF bladed disk turning at 0.25 rad/s,
// one mid-chord contact point per blade, friction 0.2, a ramp of 0.15 mm over 0.1 rad
// that ends in a step, against 50 um of clearance. Blade 1 meets the ramp at
// t_on = (0.1 + 0.1 c / h) / Omega = 0.5333 s and rides it quasi-statically.
//
// Fig 10 (the paper: the radial displacement shows the ramp's shape, "much larger static
// deflection in the lateral and axial directions due to friction (drag displacement)",
// released past the ramp):
//   - during contact u_r follows the ramp: u_r against the ramp's interference h - c is a
//     straight line (correlation above 0.999) of negative slope (pushed inwards);
//   - max|u_t| and max|u_a| exceed 10 max|u_r| (friction drag against the 30 deg
//     staggered blade's bending stiffness: measured 45x and 25x), and u_t < 0 (dragged
//     back against the rotation: a friction of the wrong sign pushes it forward);
//   - released at the step: the contact ends at t_off = (0.2 + |u_t| / R) / Omega
//     within 0.3 ms (the dragged-back tip reaches the step |u_t| / (R Omega) = 1.7 ms
//     late: the exact geometry), and the free response has zero mean (within 1 % of
//     the drag).
// Fig 11 (the FFT of the free response after the ramp shows the family 1 (edgewise) and
// family 2 (flap) modes of the reduced model): every spectral peak of the free window
// [0.85, 1.9] s (blade 1's LE, tangential and axial; local maxima above 2 % of the
// largest in their band: family 1 below 500 Hz, family 2 in 600-2000 Hz), refined by
// the two-bin Hann interpolation, lies within 0.5 % of a natural frequency of the
// loaded model (rub::modal_analysis; the first 12 modes are family 1, the next 12
// family 2), and at least 3 distinct family 1 and 3 family 2 frequencies are found.
// The step dt_max = 1e-5 s keeps the scheme's period error, (w dt)^2 / 12, at 2e-4
// at 776 Hz (5e-5 gave peaks 0.5-0.8 % low: measured).
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "rotor12.hpp"
#include "rub/cases/case.hpp"
#include "rub/model/modal.hpp"

namespace fs = std::filesystem;
using namespace rub::validation;
using namespace rub::validation::rotor12;

namespace {

constexpr double kOmega = 0.25, kRampAngle = 0.1, kRampWidth = 0.1, kRampHeight = 1.5e-4,
                 kClearance = 5.0e-5, kRadius = 0.25;

struct Peak {
  double hz, amplitude;
};

// Local maxima of the spectrum in [lo, hi] above `fraction` of the band's largest value,
// refined by the two-bin Hann interpolation.
std::vector<Peak> peaks(const Table& fft, const std::string& ch, double lo, double hi,
                        double fraction) {
  const auto& hz = fft["frequency_hz"];
  const auto& a = fft[ch];
  const double df = hz[1] - hz[0];
  double top = 0.0;
  for (size_t i = 0; i < hz.size(); ++i)
    if (hz[i] >= lo && hz[i] <= hi) top = std::max(top, a[i]);
  std::vector<Peak> out;
  for (size_t i = 1; i + 1 < hz.size(); ++i) {
    if (hz[i] < lo || hz[i] > hi || a[i] <= a[i - 1] || a[i] < a[i + 1] ||
        a[i] < fraction * top)
      continue;
    const bool right = a[i + 1] > a[i - 1];
    const double rho = (right ? a[i + 1] : a[i - 1]) / a[i];
    const double offset = (2.0 * rho - 1.0) / (1.0 + rho);
    out.push_back({hz[i] + (right ? offset : -offset) * df, a[i]});
  }
  return out;
}

}  // namespace

TEST_CASE("paper rotor12: one blade over a casing ramp (Figs 10, 11)") {
  const fs::path case_file = paper_case("paper_rotor12_ramp.toml");
  const fs::path out = output_root() / "ramp";
  REQUIRE(run_rubtm({case_file.string(), "-o", out.string()}) == 0);
  const Table h = read_table(out / "history.csv");
  const auto& t = h["t"];
  const auto& theta = h["theta"];
  const auto& contact = h["element.1:blade1.MC.contact"];
  const std::vector<double> ur = tip(h, "x"), ut = tip(h, "y"), ua = tip(h, "z");

  // --- Fig 10 ---
  double t_on = -1.0, t_off = -1.0, max_r = 0.0, max_t = 0.0, max_a = 0.0, ut_release = 0.0;
  int intervals = 0;
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0, sum_ut = 0;
  size_t n = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    const bool on = contact[i] > 0.5;
    const bool was = i > 0 && contact[i - 1] > 0.5;
    if (on && !was) ++intervals, t_on = t[i];
    if (!on && was) t_off = t[i - 1], ut_release = ut[i - 1];
    if (!on) continue;
    max_r = std::max(max_r, std::abs(ur[i]));
    max_t = std::max(max_t, std::abs(ut[i]));
    max_a = std::max(max_a, std::abs(ua[i]));
    const double ramp =
        kRampHeight * std::clamp((theta[i] - kRampAngle) / kRampWidth, 0.0, 1.0) - kClearance;
    sx += ramp, sy += ur[i], sxx += ramp * ramp, syy += ur[i] * ur[i], sxy += ramp * ur[i];
    sum_ut += ut[i], ++n;
  }
  REQUIRE(n > 100);
  const double dn = static_cast<double>(n);
  const double cov = sxy / dn - sx / dn * sy / dn;
  const double corr =
      cov / std::sqrt((sxx / dn - sx * sx / dn / dn) * (syy / dn - sy * sy / dn / dn));
  const double slope = cov / (sxx / dn - sx * sx / dn / dn);
  const double on_predicted = (kRampAngle + kRampWidth * kClearance / kRampHeight) / kOmega;
  const double off_predicted = (kRampAngle + kRampWidth + std::abs(ut_release) / kRadius) / kOmega;
  double free_mean = 0.0;
  size_t free_n = 0;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] >= 0.85) free_mean += ut[i], ++free_n;
  free_mean /= static_cast<double>(free_n);
  MESSAGE("paper_rotor12 Fig 10: contact " << t_on << " .. " << t_off << " s (predicted "
          << on_predicted << " .. " << off_predicted << "), " << intervals << " interval(s)");
  MESSAGE("paper_rotor12 Fig 10: during contact max|u_r| " << max_r << " m, max|u_t| " << max_t
          << " m (" << max_t / max_r << "x), max|u_a| " << max_a << " m (" << max_a / max_r
          << "x); mean u_t " << sum_ut / dn << " m; u_r against the ramp: correlation " << corr
          << ", slope " << slope << "; free-response mean u_t " << free_mean << " m");
  CHECK(intervals == 1);
  CHECK(std::abs(t_on - on_predicted) < 3e-4);
  CHECK(std::abs(t_off - off_predicted) < 3e-4);
  CHECK(corr < -0.999);  // u_r falls as the ramp's interference rises: negative correlation
  CHECK(slope < 0.0);
  CHECK(max_t > 10.0 * max_r);
  CHECK(max_a > 10.0 * max_r);
  CHECK(sum_ut / dn < 0.0);
  CHECK(std::abs(free_mean) < 0.01 * max_t);

  // --- Fig 11 ---
  const rub::Case c = rub::load_case(case_file);
  const rub::Modes modes = rub::modal_analysis(*c.model);
  REQUIRE(modes.frequency_hz.size() >= 24);
  const Table fft = read_table(out / "fft.csv");
  for (const std::string ch : {"b01le.y", "b01le.z"}) {
    for (int family : {1, 2}) {
      const double lo = family == 1 ? 300.0 : 600.0, hi = family == 1 ? 500.0 : 2000.0;
      std::set<int> found;
      const std::vector<Peak> ps = peaks(fft, ch, lo, hi, 0.02);
      for (const Peak& p : ps) {
        int best = 0;
        for (int k = 0; k < modes.frequency_hz.size(); ++k)
          if (std::abs(modes.frequency_hz(k) - p.hz) < std::abs(modes.frequency_hz(best) - p.hz))
            best = k;
        const double f = modes.frequency_hz(best);
        const double err = std::abs(p.hz - f) / f;
        const int mode_family = best < 12 ? 1 : best < 24 ? 2 : 3;
        MESSAGE("paper_rotor12 Fig 11: " << ch << " peak " << p.hz << " Hz (amplitude "
                << p.amplitude << ") vs mode " << best + 1 << " " << f << " Hz (family "
                << mode_family << "): rel err " << err << " (tol 5e-3)");
        CHECK(err < 5e-3);
        CHECK(mode_family == family);
        // distinct frequencies (a degenerate pair counts once)
        int first = best;
        while (first > 0 && std::abs(modes.frequency_hz(first - 1) - f) < 1e-6 * f) --first;
        found.insert(first);
      }
      MESSAGE("paper_rotor12 Fig 11: " << ch << " family " << family << ": " << found.size()
              << " distinct frequencies identified");
      CHECK(found.size() >= 3);
    }
  }
  plot("ramp", {out.string(), (out / "plots").string()});
}
