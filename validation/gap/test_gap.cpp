// Validation suite 3 (issue 6): the unilateral gap oscillator m q'' + k q + ks max(q - g, 0)
// (m = k = 1, ks = 4, g = 1).
// (a) Free response (gap_free.toml, undamped, rho_inf = 1): rubtm from q(0) = -A at several
//     amplitudes; the period, from the upward zero crossings of history.csv averaged over
//     about 10 periods, against the exact piecewise-linear period gap_oscillator_period(A)
//     (derived in validation/common/closed_forms.hpp and checked there against RK4), A taken
//     from the measured open-side minimum. Tolerance 1e-4 relative. Below contact it is
//     2 pi; above, it falls with amplitude towards the bilinear limit pi (1 + 1/sqrt(5)). The
//     contact-side peak against gap_oscillator_peak(A), same tolerance.
// (b) Forced response (gap_forced.toml, q'' + 0.1 q' + q + 4 max(q - 1, 0) = 0.4 cos(w t)):
//     rubhb (H = 24, 256 samples) continuation over 0.6..1.6 rad/s against the rubtm steady
//     state from rest at the speeds of HB points outside the bistable range, two of them with
//     contact; first harmonic (DFT over the last 10 periods) and max |q| (largest row over
//     the last 10 periods, parabola-refined) within 1e-3 relative. What limits it: HB's
//     truncation (H, AFT samples) at the kinked contact force, amplified near the fold: on
//     the upper branch at 1.2598 rad/s (long variant) HB's h1 is 4.3e-4 above the rubtm value
//     at H = 24, 1.0e-4 at H = 48, 1.5e-5 below at H = 96 (rubtm converged to 3e-7 in dt);
//     away from the fold the agreement is 1e-6..3e-5.
// A factor of two in ks or g changes the contact period and the resonant amplitude by
// several per cent; a lost contact (wrong sign of the gap) gives the linear answer.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "closed_forms.hpp"
#include "fourier.hpp"
#include "suite.hpp"

using namespace rub::validation;
namespace fs = std::filesystem;

#ifndef RUB_VALIDATION_LONG
#define RUB_VALIDATION_LONG 0
#endif

namespace {

// The long variant (validation_gap_long, label `long`): eleven free amplitudes; the HB
// continuation at max_step 0.01 (about 850 points); rubtm at seven speeds outside the bistable
// range and, inside it, on both stable branches from seeds (points/NNNN.toml); gap_long/.
constexpr bool kLong = RUB_VALIDATION_LONG;
const std::string kSuite = kLong ? "gap_long" : "gap";
const std::vector<double> kAmplitudes =
    kLong ? std::vector<double>{0.5, 0.9, 1.0, 1.05, 1.2, 1.5, 2.0, 3.0, 5.0, 10.0, 30.0}
          : std::vector<double>{0.5, 1.0, 1.2, 1.5, 3.0, 10.0};
enum class Start { rest, upper_seed, lower_seed };
struct Target {
  double omega;
  Start start;
};
const std::vector<Target> kTargets =
    kLong ? std::vector<Target>{{0.7, Start::rest},        {0.9, Start::rest},
                                {1.0, Start::rest},        {1.1, Start::rest},
                                {1.15, Start::rest},       {1.22, Start::upper_seed},
                                {1.22, Start::lower_seed}, {1.26, Start::upper_seed},
                                {1.26, Start::lower_seed}, {1.4, Start::rest},
                                {1.6, Start::rest}}
          : std::vector<Target>{{0.7, Start::rest}, {1.0, Start::rest}, {1.15, Start::rest},
                                {1.4, Start::rest}};
const std::string kMaxStep = kLong ? "0.01" : "0.04";

constexpr double kM = 1.0, kK = 1.0, kKs = 4.0, kGap = 1.0;
constexpr double kPeriodTolerance = 1e-4;  // free period and peak vs closed form, relative
constexpr double kForcedTolerance = 1e-3;  // TM vs HB, h1 and max, relative
constexpr int kPerPeriod = 512;            // forced runs: dt_max and output rows at T / 512

struct FreeResult {
  double amplitude, period, reference, peak, peak_reference;
};

FreeResult free_period(double A) {
  const double T_ref = gap_oscillator_period(kM, kK, kKs, kGap, A);
  const fs::path out = output_root() / kSuite / ("free_A" + num(A));
  REQUIRE(run_rubtm({case_path("gap", "gap_free.toml").string(), "-o", out.string(), "--set",
                     "initial.displacement.q1=" + num(-A), "--set",
                     "timedomain.duration=" + num(10.5 * T_ref)}) == 0);
  const Table h = read_table(out / "history.csv");
  const auto up = upward_crossings(h["t"], h["q1"], 0.0);
  REQUIRE(up.size() >= 8);
  FreeResult r{};
  double qmin = 0.0;
  for (double q : h["q1"]) qmin = std::min(qmin, q);
  r.amplitude = -qmin;
  r.period = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
  r.reference = gap_oscillator_period(kM, kK, kKs, kGap, r.amplitude);
  r.peak = window_peak(h["t"], h["q1"], 0.0);  // the contact side
  r.peak_reference = gap_oscillator_peak(kM, kK, kKs, kGap, r.amplitude);
  return r;
}

}  // namespace

TEST_CASE("gap oscillator: free period against amplitude, rubtm vs the exact period") {
  std::vector<std::vector<double>> measured, exact;
  double previous = 1e300;
  for (double A : kAmplitudes) {
    const FreeResult r = free_period(A);
    const double err = std::abs(r.period - r.reference) / r.reference;
    const double peak_err = std::abs(r.peak - r.peak_reference) / r.peak_reference;
    std::cout << "gap: free period at A " << r.amplitude << ": rubtm " << r.period
              << " vs exact " << r.reference << ", rel err " << err << " (tol "
              << kPeriodTolerance << "); peak " << r.peak << " vs " << r.peak_reference
              << ", rel err " << peak_err << "\n";
    CHECK(r.amplitude == doctest::Approx(A).epsilon(1e-5));  // no numerical dissipation
    CHECK(err <= kPeriodTolerance);
    CHECK(peak_err <= kPeriodTolerance);
    if (A <= kGap) CHECK(r.period == doctest::Approx(2 * M_PI).epsilon(kPeriodTolerance));
    if (A > kGap) CHECK(r.period < previous);  // falls with amplitude once in contact
    previous = r.period;
    measured.push_back({2 * M_PI * r.amplitude, r.period});
  }
  // The closed-form curve, drawn by rubplot's FRF overlay: "omega" holds 2 pi A so that its
  // "speed [Hz]" axis reads the amplitude A; "period:T" the period.
  const fs::path curve = output_root() / kSuite / "period_curve";
  for (int j = 0; j <= 200; ++j) {
    const double A = 0.4 * std::pow(10.0 / 0.4, j / 200.0);
    exact.push_back({2 * M_PI * A, 1.0, gap_oscillator_period(kM, kK, kKs, kGap, A)});
  }
  write_table(curve / "frf.csv", {"omega", "stable", "period:T"}, exact);
  write_table(output_root() / kSuite / "rubtm_free_period.csv", {"omega", "period:T"}, measured);
  plot({"--overlay-frf", curve.string(), "--points",
        (output_root() / kSuite / "rubtm_free_period.csv").string(), "--channel", "period",
        "--column", "T", "--title",
        "gap oscillator free period: exact (line), rubtm (markers); x axis = amplitude A",
        "--out", (output_root() / kSuite / "gap_free_period.png").string()});
}

TEST_CASE("gap oscillator: forced response, rubhb H=24 vs rubtm steady state") {
  const fs::path forced = case_path("gap", "gap_forced.toml");
  const fs::path hb = output_root() / kSuite / "hb";
  REQUIRE(run_rubhb({forced.string(), "-o", hb.string(), "--set", "harmonic.from_omega=0.6",
                     "--set", "harmonic.to_omega=1.6", "--set", "harmonic.max_step=" + kMaxStep,
                     "--set", std::string("output.points=") + (kLong ? "true" : "false")}) == 0);
  const Table frf = read_table(hb / "frf.csv");
  double fold_lo = 1e300, fold_hi = -1e300;  // the speeds of the unstable (middle) branch
  size_t first_unstable = frf.rows(), last_unstable = 0;
  for (size_t r = 0; r < frf.rows(); ++r)
    if (frf["stable"][r] < 0.5) {
      fold_lo = std::min(fold_lo, frf["omega"][r]), fold_hi = std::max(fold_hi, frf["omega"][r]);
      first_unstable = std::min(first_unstable, r), last_unstable = r;
    }
  REQUIRE(fold_lo < fold_hi);
  std::cout << "gap: rubhb " << frf.rows() << " points, bistable range " << fold_lo << " .. "
            << fold_hi << " rad/s\n";

  std::vector<std::vector<double>> tm_h1, tm_max;
  int in_contact = 0;
  for (const Target& target : kTargets) {
    // The HB row nearest the speed: on the resonant (upper) branch before the unstable rows,
    // on the lower one after them, or anywhere for a start from rest.
    size_t lo = 0, hi = frf.rows();
    if (target.start == Start::upper_seed) hi = first_unstable;
    if (target.start == Start::lower_seed) lo = last_unstable + 1;
    size_t row = lo;
    for (size_t r = lo; r < hi; ++r)
      if (std::abs(frf["omega"][r] - target.omega) < std::abs(frf["omega"][row] - target.omega))
        row = r;
    const double w = frf["omega"][row];
    const bool seeded = target.start != Start::rest;
    if (seeded) REQUIRE(frf["stable"][row] == 1.0);
    if (!seeded) REQUIRE((w < fold_lo || w > fold_hi));  // a unique steady state
    const double T = 2 * M_PI / w;
    const char* tag = target.start == Start::rest         ? "rest"
                      : target.start == Start::upper_seed ? "upper"
                                                          : "lower";
    const fs::path out = output_root() / kSuite / ("tm_w" + num(target.omega) + "_" + tag);
    std::vector<std::string> args = {forced.string(), "-o", out.string(),
                                     "--set", "speed.omega=" + num(w),
                                     "--set", "timedomain.duration=" + num((seeded ? 40 : 80) * T),
                                     "--set", "timedomain.dt_max=" + num(T / kPerPeriod),
                                     "--set", "output.interval=" + num(T / kPerPeriod)};
    if (seeded) {
      char file[32];
      std::snprintf(file, sizeof(file), "%04zu.toml", row + 1);
      args.push_back("--seed");
      args.push_back((hb / "points" / file).string());
    }
    REQUIRE(run_rubtm(args) == 0);
    const Table h = read_table(out / "history.csv");
    const double h1 = std::abs(whole_period_harmonics(h["t"], h["q1"], w, 10, 3)[1]);
    const double mx = window_peak_abs(h["t"], h["q1"], h["t"].back() - 10 * T);
    const double ref_h1 = frf["q1:h1"][row], ref_max = frf["q1:max"][row];
    const double e1 = std::abs(h1 - ref_h1) / ref_h1, em = std::abs(mx - ref_max) / ref_max;
    if (ref_max > kGap) ++in_contact;
    std::cout << "gap: forced at omega " << w << (ref_max > kGap ? " (contact" : " (no contact")
              << ", from " << (seeded ? std::string(tag) + "-branch seed" : "rest") << ")"
              << ": h1 rubtm " << h1 << " vs rubhb " << ref_h1 << ", rel err " << e1
              << "; max " << mx << " vs " << ref_max << ", rel err " << em << " (tol "
              << kForcedTolerance << ")\n";
    CHECK(e1 <= kForcedTolerance);
    CHECK(em <= kForcedTolerance);
    tm_h1.push_back({w, h1});
    tm_max.push_back({w, mx});
  }
  CHECK(in_contact >= 2);
  const fs::path base = output_root() / kSuite;
  write_table(base / "rubtm_forced_h1.csv", {"omega", "q1:h1"}, tm_h1);
  write_table(base / "rubtm_forced_max.csv", {"omega", "q1:max"}, tm_max);
  for (const char* col : {"h1", "max"})
    plot({"--overlay-frf", hb.string(), "--points",
          (base / (std::string("rubtm_forced_") + col + ".csv")).string(), "--channel", "q1",
          "--column", col, "--title", "gap oscillator: rubhb H=24 (line), rubtm steady states",
          "--out", (base / (std::string("gap_forced_") + col + ".png")).string()});
}
