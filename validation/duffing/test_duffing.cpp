// Validation suite 2 (issue 6): the hardening Duffing oscillator of
// validation/duffing/duffing.toml, q'' + 0.05 q' + q + 0.1 q^3 = 0.18 cos(omega t).
//   - rubhb (H = 9) continues through both folds (about 1.116 and 1.270 rad/s), the middle
//     branch between them unstable.
//   - rubtm reaches the steady state on both stable branches at speeds inside the bistable
//     range: the lower branch from rest, the upper branch from a seed (the HB point of the
//     upper branch nearest the speed, points/NNNN.toml); each transient runs at the speed of
//     its HB point, so the reference is that point's h1 exactly. First harmonic by a DFT over
//     the last 10 periods: within 1e-4 relative of HB. Marcher settings that achieve it:
//     tolerance 5e-9 per unit step (error_time 0.1 s; was 1e-10 per step), dt_max = T/256
//     (output rows at T/256); the lower branch needs 120 periods from rest (decay
//     exp(-0.025 t): 8e-9 after 620 s).
//   - a transient seeded on the unstable middle branch leaves it: after 200 periods its first
//     harmonic is far (> 10 %) from the middle value and within 1e-3 of one of the stable
//     branches at that speed (quadratic interpolation of the HB curve between its points).
// A wrong sign of k3 (softening: no fold to the right) or a factor of two in the force would
// move every comparison by far more than these tolerances.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "fourier.hpp"
#include "suite.hpp"

using namespace rub::validation;
namespace fs = std::filesystem;

#ifndef RUB_VALIDATION_LONG
#define RUB_VALIDATION_LONG 0
#endif

namespace {

// The long variant (validation_duffing_long, label `long`): five speeds on both branches and
// three seeds on the middle branch, lower-branch runs of 200 periods, into duffing_long/.
constexpr bool kLong = RUB_VALIDATION_LONG;
const std::string kSuite = kLong ? "duffing_long" : "duffing";
const std::vector<double> kSpeeds =
    kLong ? std::vector<double>{1.13, 1.16, 1.19, 1.22, 1.25} : std::vector<double>{1.16, 1.22};
const std::vector<double> kMiddleSpeeds =
    kLong ? std::vector<double>{1.15, 1.2, 1.25} : std::vector<double>{1.2};
constexpr int kLowerPeriods = kLong ? 200 : 120;

constexpr double kTolerance = 1e-4;        // TM vs HB first harmonic, relative
constexpr double kBranchTolerance = 1e-3;  // seeded-unstable end state vs a stable branch
constexpr int kPerPeriod = 256;            // dt_max and output interval: T / 256

const fs::path kCase = case_path("duffing", "duffing.toml");

struct Hb {
  fs::path dir;
  Table frf;
  size_t first_unstable = 0, last_unstable = 0;
};

const Hb& hb() {
  static const Hb h = [] {
    Hb r;
    r.dir = output_root() / kSuite / "hb";
    REQUIRE(run_rubhb({kCase.string(), "-o", r.dir.string()}) == 0);
    r.frf = read_table(r.dir / "frf.csv");
    const auto& st = r.frf["stable"];
    bool seen = false;
    for (size_t i = 0; i < st.size(); ++i)
      if (st[i] < 0.5) {
        if (!seen) r.first_unstable = i;
        seen = true;
        r.last_unstable = i;
      }
    REQUIRE(seen);
    return r;
  }();
  return h;
}

enum class Branch { upper, middle, lower };

// Row of the HB curve on `branch` nearest the speed w.
size_t nearest_row(Branch branch, double w) {
  const Hb& h = hb();
  size_t lo = 0, hi = h.first_unstable;  // upper: stable rows before the middle branch
  if (branch == Branch::middle) lo = h.first_unstable, hi = h.last_unstable + 1;
  if (branch == Branch::lower) lo = h.last_unstable + 1, hi = h.frf.rows();
  size_t best = lo;
  for (size_t r = lo; r < hi; ++r)
    if (std::abs(h.frf["omega"][r] - w) < std::abs(h.frf["omega"][best] - w)) best = r;
  return best;
}

// h1 of `branch` at w by quadratic interpolation through the three HB points of the branch
// nearest w, two of them bracketing it (NaN when the branch does not reach w).
double branch_h1(Branch branch, double w) {
  const Hb& h = hb();
  size_t lo = 0, hi = h.first_unstable;
  if (branch == Branch::lower) lo = h.last_unstable + 1, hi = h.frf.rows();
  const auto& om = h.frf["omega"];
  const auto& h1 = h.frf["q1:h1"];
  for (size_t r = lo; r + 1 < hi; ++r) {
    if ((om[r] - w) * (om[r + 1] - w) > 0) continue;
    if (hi - lo < 3) return h1[r] + (h1[r + 1] - h1[r]) * (w - om[r]) / (om[r + 1] - om[r]);
    size_t a = r + 2 < hi ? r : r - 1;  // nodes a, a + 1, a + 2
    if (r > lo && r + 2 < hi && std::abs(om[r - 1] - w) < std::abs(om[r + 2] - w)) a = r - 1;
    double sum = 0.0;
    for (size_t i = a; i < a + 3; ++i) {
      double l = 1.0;
      for (size_t j = a; j < a + 3; ++j)
        if (j != i) l *= (w - om[j]) / (om[i] - om[j]);
      sum += l * h1[i];
    }
    return sum;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// rubtm at the speed of HB row `row` for `periods` periods, from rest or seeded from the
// row's point file; returns the first-harmonic amplitude over the last 10 periods.
double tm_h1(size_t row, bool seeded, int periods, const std::string& name) {
  const Hb& h = hb();
  const double w = h.frf["omega"][row];
  const double T = 2 * M_PI / w;
  const fs::path out = output_root() / kSuite / name;
  std::vector<std::string> args = {kCase.string(), "-o", out.string(),
                                   "--set", "speed.omega=" + num(w),
                                   "--set", "timedomain.duration=" + num(periods * T),
                                   "--set", "timedomain.dt_max=" + num(T / kPerPeriod),
                                   "--set", "output.interval=" + num(T / kPerPeriod)};
  if (seeded) {
    char file[32];
    std::snprintf(file, sizeof(file), "%04zu.toml", row + 1);
    args.push_back("--seed");
    args.push_back((h.dir / "points" / file).string());
  }
  REQUIRE(run_rubtm(args) == 0);
  const Table hist = read_table(out / "history.csv");
  return std::abs(whole_period_harmonics(hist["t"], hist["q1"], w, 10, 3)[1]);
}

std::vector<std::vector<double>> g_lower, g_upper, g_middle, g_middle_seed;

void check_branch(Branch branch, double w_target) {
  const bool upper = branch == Branch::upper;
  const size_t row = nearest_row(branch, w_target);
  const double w = hb().frf["omega"][row];
  const double ref = hb().frf["q1:h1"][row];
  REQUIRE(hb().frf["stable"][row] == 1.0);
  const double h1 = tm_h1(row, upper, upper ? 40 : kLowerPeriods,
                          std::string(upper ? "tm_upper_w" : "tm_lower_w") + num(w_target));
  const double err = std::abs(h1 - ref) / ref;
  std::cout << "duffing: rubtm " << (upper ? "upper (seeded)" : "lower (from rest)")
            << " at omega " << w << ": h1 " << h1 << " vs rubhb " << ref << ", rel err " << err
            << " (tol " << kTolerance << ")\n";
  CHECK(err <= kTolerance);
  (upper ? g_upper : g_lower).push_back({w, h1});
}

void draw(const std::string& file) {
  const fs::path base = output_root() / kSuite;
  std::vector<std::string> args = {"--overlay-frf", hb().dir.string(), "--channel", "q1",
                                   "--column", "h1", "--title",
                                   "Duffing: rubhb H=9 (solid stable, dashed unstable), rubtm",
                                   "--out", (base / file).string()};
  for (auto [name, rows] : {std::pair{"rubtm_lower_from_rest.csv", &g_lower},
                            std::pair{"rubtm_upper_seeded.csv", &g_upper},
                            std::pair{"seed_on_middle_branch.csv", &g_middle_seed},
                            std::pair{"rubtm_seeded_on_middle_end.csv", &g_middle}}) {
    if (rows->empty()) continue;
    write_table(base / name, {"omega", "q1:h1"}, *rows);
    args.push_back("--points");
    args.push_back((base / name).string());
  }
  plot(args);
}

}  // namespace

TEST_CASE("duffing: rubhb continues through both folds, middle branch unstable") {
  const Hb& h = hb();
  const double w_fold_up = h.frf["omega"][h.first_unstable];
  const double w_fold_down = h.frf["omega"][h.last_unstable];
  std::cout << "duffing: rubhb folds at omega " << w_fold_up << " and " << w_fold_down << ", "
            << h.frf.rows() << " points\n";
  // Hardening: the jump-down fold lies right of the linear resonance (1.0) and of the jump-up.
  CHECK(w_fold_up > 1.2);
  CHECK(w_fold_up < 1.35);
  CHECK(w_fold_down > 1.05);
  CHECK(w_fold_down < w_fold_up - 0.1);
  CHECK(h.frf["omega"].back() == doctest::Approx(1.6).epsilon(1e-12));
  CHECK(json_number(h.dir / "summary.json", "turning_points") == 2);
  // H = 9 is converged: the highest harmonic is negligible against the first everywhere.
  for (size_t r = 0; r < h.frf.rows(); ++r) CHECK(h.frf["q1:h9"][r] <= 1e-6 * h.frf["q1:h1"][r]);
}

TEST_CASE("duffing: rubtm on both stable branches within 1e-4 of rubhb") {
  for (double w : kSpeeds) {
    check_branch(Branch::lower, w);
    check_branch(Branch::upper, w);
  }
}

TEST_CASE("duffing: a transient seeded on the unstable middle branch leaves it") {
  for (double w_target : kMiddleSpeeds) {
    const size_t row = nearest_row(Branch::middle, w_target);
    const double w = hb().frf["omega"][row];
    const double mid = hb().frf["q1:h1"][row];
    REQUIRE(hb().frf["stable"][row] == 0.0);
    const double h1 = tm_h1(row, true, 200, "tm_middle_w" + num(w_target));
    const double upper = branch_h1(Branch::upper, w), lower = branch_h1(Branch::lower, w);
    const double to_upper = std::abs(h1 - upper) / upper;
    const double to_lower = std::abs(h1 - lower) / lower;
    std::cout << "duffing: seeded on the middle branch at omega " << w << " (h1 " << mid
              << "): ends at h1 " << h1 << ", " << std::abs(h1 - mid) / mid
              << " from the middle value; stable branches " << upper << " (rel " << to_upper
              << "), " << lower << " (rel " << to_lower << ", tol " << kBranchTolerance << ")\n";
    CHECK(std::abs(h1 - mid) / mid > 0.1);
    CHECK(std::min(to_upper, to_lower) <= kBranchTolerance);
    g_middle_seed.push_back({w, mid});
    g_middle.push_back({w, h1});
  }
  draw("duffing_h1.png");
}
