// The paper's twelve-blade rotor swept through a resonance over a casing ramp (Figs 12-14):
// data/paper/paper_rotor12_sweep.toml, the 102-DOF bladed disk, one mid-chord point per
// blade, 50 um clearance, a 0.15 mm ramp; the speed rises at 3.5 %/s of the resonance
// speed (the paper's "sweep rate normalised to the resonance frequency of 3.5 % sec^-1")
// through mode 12 (family 1, 6 nodal diameters, 407.73 Hz) at engine order 6 (the Fig 12
// caption; the text's EO 3 is the other reading: PHYSICS.md section 10 item 1), 67.96
// rev/s. Long: the paper's whole 5 s sweep, 0.9125 .. 1.0875 of it (340 revolutions); the
// default: the middle 5.2 % (66.2 .. 69.7 rev/s, 1.47 s, 100 revolutions), the same rate.
// Both with friction 0.1 and without.
//   - the sweep: summary.json's rate 0.035 of the mode-12 / EO-6 crossing (to 1e-9), the
//     revolutions (theta at the end / 2 pi) within 1e-3 of the schedule's
//     (from + to) / 2 x duration; potential contacts 12 per revolution (printed against
//     the paper's 270 and 3,250: its disk resonates at 54 x 6 = 324 Hz, ours at 408 Hz);
//   - Fig 12 ("a large increase in peak response when friction is present"): the peak of
//     blade 1's tangential tip motion per revolution with friction 0.1 is above 10x that
//     without (measured about 800x: a radial push does not bend a radial blade; friction
//     drags it at the 6-diameter resonance); the peak lies within 1.5 % of the resonance
//     speed (above it: the sweep's lag), and the envelope at both ends of the sweep is
//     below 0.75 of the peak (a resonance, not a drift);
//   - Fig 13 (contacts per revolution above 12 near resonance: "secondary rubs" where the
//     lateral tip motion closes the clearance, u_t^2 / (2 R) for a linear mode shape):
//     every whole revolution has at least the 12 ramp contacts; rub's exact geometry
//     needs u_t >= sqrt(2 R c) = 5 mm for a secondary rub on the uniform casing, and the
//     resonant u_t here is about 0.12 mm (u_t^2 / (2 R) = 0.03 um), so rub finds none:
//     every whole revolution has exactly 12 (the paper's amplitudes must have been in
//     the millimetres; not reproduced, reported);
//   - Fig 14 (the incursion rising at resonance): blade 1's largest incursion per
//     revolution at the peak and at the ends of the sweep, printed.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>

#include "rotor12.hpp"
#include "rub/cases/case.hpp"
#include "rub/model/modal.hpp"

#ifndef RUB_LONG
#define RUB_LONG 0
#endif

namespace fs = std::filesystem;
using namespace rub::validation;
using namespace rub::validation::rotor12;

namespace {
constexpr double kRate = 0.035, kRadius = 0.25, kClearance = 5.0e-5;
constexpr int kBlades = 12;
}  // namespace

TEST_CASE("paper rotor12: sweep through mode 1 at EO 6, with and without friction (Figs 12-14)") {
  const fs::path case_file = paper_case("paper_rotor12_sweep.toml");
  const rub::Case c = rub::load_case(case_file);
  double mode_hz = 0.0;
  const double ref_omega = rub::mode_crossing_speed(*c.model, 12, 6.0, "suite", &mode_hz);
  const double ref_hz = ref_omega / (2.0 * std::numbers::pi);
  const double from_hz = RUB_LONG ? 0.9125 * ref_hz : 66.2, to_hz = RUB_LONG ? 1.0875 * ref_hz : 69.7;
  const double duration = (to_hz - from_hz) / (kRate * ref_hz);
  MESSAGE("paper_rotor12 sweep: mode 12 " << mode_hz << " Hz at EO 6: reference " << ref_hz
          << " rev/s; sweep " << from_hz << " .. " << to_hz << " rev/s over " << duration << " s");

  Envelope env[2];
  fs::path outs[2];
  for (int f = 0; f < 2; ++f) {
    const double mu = f == 0 ? 0.0 : 0.1;
    outs[f] = output_root() / (f == 0 ? "mu0" : "mu0.1");
    REQUIRE(run_rubtm({case_file.string(), "-o", outs[f].string(), "--set",
                       "speed.from_hz=" + num(from_hz), "--set", "speed.to_hz=" + num(to_hz),
                       "--set", "timedomain.duration=" + num(duration), "--set",
                       "element.1.friction=" + num(mu)}) == 0);
    const fs::path summary = outs[f] / "summary.json";
    CHECK(json_number(summary, "sweep_rate") == doctest::Approx(kRate).epsilon(1e-12));
    CHECK(json_number(summary, "sweep_reference_omega") == doctest::Approx(ref_omega).epsilon(1e-9));
    const Table h = read_table(outs[f] / "history.csv");
    env[f] = envelope(h, tip(h, "y"));

    const double revolutions = h["theta"].back() / (2.0 * std::numbers::pi);
    const double predicted = 0.5 * (from_hz + to_hz) * duration;
    MESSAGE("paper_rotor12 sweep (friction " << mu << "): " << revolutions << " revolutions ("
            << predicted << " scheduled), " << kBlades * revolutions
            << " potential contacts (the paper: about 270 and 3,250); "
            << json_number(summary, "steps") << " steps");
    CHECK(std::abs(revolutions - predicted) < 1e-3 * predicted);

    if (f == 1) {
      // Fig 13, 14
      const Table ct = read_table(outs[f] / "contacts.csv");
      const Envelope inc = envelope(h, h["element.1:blade1.MC.incursion"]);
      int secondary = 0, missing = 0;
      const size_t revs = ct.rows();
      for (size_t r = 1; r + 1 < revs; ++r) {  // whole revolutions only
        if (ct["contacts"][r] > kBlades) ++secondary;
        if (ct["contacts"][r] < kBlades) ++missing;
      }
      const size_t pk = env[1].argmax();
      const double ut = env[1].peak[pk];
      MESSAGE("paper_rotor12 Fig 13: " << revs - 2 << " whole revolutions: " << secondary
              << " with more than 12 contacts, " << missing
              << " with fewer; resonant u_t " << ut << " m gives u_t^2/(2R) " << ut * ut / (2 * kRadius)
              << " m against the clearance " << kClearance << " m (a secondary rub needs u_t >= "
              << std::sqrt(2 * kRadius * kClearance) << " m): the paper's secondary rubs not reproduced");
      CHECK(missing == 0);
      CHECK(ut * ut / (2 * kRadius) < 0.1 * kClearance);
      CHECK(secondary == 0);  // consistent with the amplitude: none possible
      MESSAGE("paper_rotor12 Fig 14: blade 1's largest incursion per revolution: "
              << inc.peak.front() << " m at " << inc.hz.front() << " rev/s, "
              << inc.peak[std::min(pk, inc.peak.size() - 1)] << " m at the peak " << env[1].hz[pk]
              << " rev/s, " << inc.peak.back() << " m at " << inc.hz.back()
              << " rev/s (the ramp's 100 um; the dynamic rise u_t^2/(2R) is "
              << ut * ut / (2 * kRadius) << " m)");
    }
  }

  // Fig 12
  const size_t k1 = env[1].argmax(), k0 = env[0].argmax();
  const double p1 = env[1].peak[k1], p0 = env[0].peak[k0];
  const double at = env[1].hz[k1];
  MESSAGE("paper_rotor12 Fig 12: peak tangential tip motion " << p1 << " m at " << at
          << " rev/s (" << (at / ref_hz - 1) * 100 << " % above the resonance speed) with friction 0.1, "
          << p0 << " m without: ratio " << p1 / p0 << "; envelope at the ends "
          << env[1].peak.front() << ", " << env[1].peak.back() << " m");
  CHECK(p1 > 10.0 * p0);
  CHECK(std::abs(at / ref_hz - 1.0) < 0.015);
  CHECK(env[1].peak.front() < 0.75 * p1);
  CHECK(env[1].peak.back() < 0.75 * p1);
  plot("sweep", {(outs[1] / "plots").string(), outs[0].string(), outs[1].string()});
}
