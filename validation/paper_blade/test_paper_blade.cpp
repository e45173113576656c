// The paper's full-chord tip rub example (issue 12 item 3; paper Figs 16-20): one
// reduced blade (data/models/blade_a, the baseline design with 15 mm lean) earthed at
// its root, rigid shaft and casing, wipeout only, three independent snubs (LE, MC,
// TE tip nodes, each its own liner track) and a localised advancing high spot on the
// MC track; the speed sweeps through mode 1 at engine order 6 (data/paper/paper_blade_a.toml).
// Default variant: 575 -> 605 rad/s at 5 %/s of the 585 rad/s crossing (1.03 s), the
// step tolerance 1e-3; every run 1.5-3 s CPU. What the paper states and what rub
// measures are printed side by side (claims.csv); the asserts hold rub to what it
// reproduces, with the margins stated, and each would fail on a wrong sign of the
// wipeout force, of the lean or a missing liner feedback.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "blade_runs.hpp"

using namespace rub::validation;
using namespace rub::validation::blade;
namespace fs = std::filesystem;

namespace {

constexpr double kFrom = 575.0, kTo = 605.0, kRate = 0.05, kDuration = 1.03;
constexpr double kSpot = 0.0, kSpotHalf = 0.05;  // the high spot: angle 0, width 0.1 rad
constexpr double kLinerDepth = 1e-3;              // m: every track's d0 (paper_blade_a.toml)
const std::string kCase = "paper_blade_a.toml";

// The step control of every run: the error per step at 1e-3 (error_time 0), as
// before the error per unit step became the default. Per unit step the blade's
// lightly damped kHz modes rung by each contact hold the step far below dt_max:
// measured on the CI sweep of blade A at the case's density (1,000 kg/m^3, 186
// contact events), against a run per unit step at 1e-2 (1.53 M steps):
//   per step 1e-3:      71 k steps, peak of c50.y 0.9 % low, per-revolution
//                       amplitude within 3.6 %, resonance 0.3 rad/s early;
//   per unit step 1e-1: 594 k steps (8.3x), peak 0.16 %, amplitudes 0.2 %.
// The asserts' margins (stated at each) are far wider than the former.
const std::string kStepControl[] = {"timedomain.tolerance=1e-3", "timedomain.error_time=0"};

std::vector<std::string> sweep(double to = kTo, double duration = kDuration) {
  return sets({"speed.from_omega=" + num(kFrom), "speed.to_omega=" + num(to),
               "speed.rate=" + num(kRate), "timedomain.duration=" + num(duration),
               kStepControl[0], kStepControl[1]});
}

std::vector<std::string> density(double rho) {
  return sets({"element.1.liner.density=" + num(rho), "element.2.liner.density=" + num(rho),
               "element.3.liner.density=" + num(rho)});
}

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof(buf), f, a, b, c, d);
  return buf;
}

// The suite's plots (validation/paper_blade/plot_paper_blade.py; best effort).
void draw(const std::string& what) {
  const fs::path script = source_dir() / "validation" / "paper_blade" / "plot_paper_blade.py";
  const std::string cmd = "/usr/bin/python3 " + script.string() + " " + what + " " +
                          output_root().string() + " > /dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) std::cout << "paper_blade: no plot for " << what << "\n";
}

}  // namespace

TEST_CASE("isolated snubs at LE, MC and TE (Fig 17)") {
  // One snub at a time, the high spot on its own track, density 2000 kg/m^3 (all
  // three stable); the free reference is the MC snub at 20 kg/m^3 (linear: the
  // response is proportional to the density, the peak speed is the sweep's own lag).
  const std::string hs = "{ kind = \"high_spot\", angle = 0.0, width = 0.1, rate = 5.0e-5 }";
  const std::string ch = "output.channels=[\"c50.x\", \"c50.y\", \"le.x\", \"le.y\", \"te.x\", \"te.y\"]";
  struct Snub {
    std::string name, keep_unset1, keep_unset2;  // unset the other two (highest first)
    std::string radial;                          // the snub point's radial motion
  };
  const std::vector<Snub> snubs = {{"LE", "element.3", "element.1", "le.x"},
                                   {"MC", "element.3", "element.2", "c50.x"},
                                   {"TE", "element.2", "element.1", "te.x"}};
  auto run = [&](const Snub& s, double rho, const std::string& name) {
    std::vector<std::string> a = {"--unset", s.keep_unset1, "--unset", s.keep_unset2};
    a = a + sweep() + sets({"element.1.liner.density=" + num(rho), ch});
    if (s.name != "MC") a = a + sets({"element.1.profile=" + hs});
    return read_table(rubtm(kCase, name, a) / "history.csv");
  };
  const Peak free = peak(revolutions(run(snubs[1], 20.0, "snub_free"), "c50.y"));
  std::vector<Peak> response, radial;
  std::vector<double> sharpness;
  for (const Snub& s : snubs) {
    const Table h = run(s, 2000.0, "snub_" + s.name);
    const Revolutions r = revolutions(h, "c50.y"), rr = revolutions(h, s.radial);
    response.push_back(peak(r));
    radial.push_back(peak(rr));
    std::vector<double> sorted = r.amp;
    std::sort(sorted.begin(), sorted.end());
    sharpness.push_back(response.back().amp / sorted[sorted.size() / 2]);
    std::cout << "paper_blade: snub " << s.name << ": peak c50.y " << response.back().amp << " m at "
              << response.back().omega << " rad/s (free " << free.omega << "); radial at the snub "
              << radial.back().amp << " m; peak / median " << sharpness.back() << "\n";
  }
  const size_t LE = 0, MC = 1, TE = 2;
  const bool te_incursion = radial[TE].amp > radial[LE].amp && radial[TE].amp > radial[MC].amp;
  claim("17a", "maximum dynamic incursion at the TE",
        fmt("radial motion at the snub LE %.3g, MC %.3g, TE %.3g um", 1e6 * radial[LE].amp,
            1e6 * radial[MC].amp, 1e6 * radial[TE].amp),
        te_incursion);
  CHECK(te_incursion);  // the TE's radial share of mode 1 (lean and stagger) is the largest
  const bool mc_response = response[MC].amp > response[LE].amp && response[MC].amp > response[TE].amp;
  claim("17b", "maximum overall response with MC excitation",
        fmt("peak tangential c50.y LE %.3g, MC %.3g, TE %.3g um (the TE snub drives most: its wipeout "
            "feedback is the strongest)",
            1e6 * response[LE].amp, 1e6 * response[MC].amp, 1e6 * response[TE].amp),
        mc_response);
  const bool le_flat = sharpness[LE] < sharpness[MC] && sharpness[LE] < sharpness[TE];
  claim("17c", "no clear resonance for LE excitation",
        fmt("peak / median envelope LE %.2f, MC %.2f, TE %.2f", sharpness[LE], sharpness[MC], sharpness[TE]),
        le_flat);
  CHECK(le_flat);
  bool above = true;
  for (const Peak& p : response) above = above && p.omega > free.omega;
  const double spread = std::max({response[0].omega, response[1].omega, response[2].omega}) -
                        std::min({response[0].omega, response[1].omega, response[2].omega});
  claim("17d", "resonant speed above the free one, different per location (2.8 % rise)",
        fmt("free %.2f rad/s; LE +%.2f, MC +%.2f, TE +%.2f rad/s", free.omega, response[LE].omega - free.omega,
            response[MC].omega - free.omega, response[TE].omega - free.omega) +
            fmt(" (%.2f %% at most; spread %.2f rad/s)",
                100 * (std::max({response[0].omega, response[1].omega, response[2].omega}) / free.omega - 1),
                spread),
        above && std::max({response[0].omega, response[1].omega, response[2].omega}) > 1.01 * free.omega);
  CHECK(above);  // the wipeout feedback stiffens: a wrong sign of it lowers them
  draw("snubs");
}

TEST_CASE("all three snubs, high spot at MC: density to the onset of instability (Figs 18, 19)") {
  // Densities below the onset (measured here between 6,000 and 8,000 kg/m^3 for this
  // sweep: validation_paper_blade_threshold) and one above it.
  const std::vector<double> stable = {1000.0, 3000.0, 6000.0};
  const double unstable = 10000.0;
  std::vector<Peak> peaks;
  std::vector<double> finals;
  for (double rho : stable) {
    const Table h = read_table(rubtm(kCase, "density_" + num(rho), sweep() + density(rho)) / "history.csv");
    const Revolutions r = revolutions(h, "c50.y");
    peaks.push_back(peak(r));
    finals.push_back(r.amp.back());
    std::cout << "paper_blade: density " << rho << ": peak c50.y " << peaks.back().amp << " m at "
              << peaks.back().omega << " rad/s, last revolution " << finals.back() << " m\n";
  }
  bool rising = true;
  for (size_t i = 1; i < peaks.size(); ++i)
    rising = rising && peaks[i].omega > peaks[i - 1].omega && peaks[i].amp > peaks[i - 1].amp;
  claim("18a", "frequency and amplitude of the resonant response rise with density up to a critical value",
        fmt("rho 1000 / 3000 / 6000: peak %.3g / %.3g / %.3g um", 1e6 * peaks[0].amp, 1e6 * peaks[1].amp,
            1e6 * peaks[2].amp) +
            fmt(" at %.2f / %.2f / %.2f rad/s", peaks[0].omega, peaks[1].omega, peaks[2].omega),
        rising);
  CHECK(rising);

  // Below: the response collapses above resonance and all contact stops for a while.
  const fs::path below = output_root() / ("density_" + num(stable.back()));
  const Table hb = read_table(below / "history.csv");
  const Revolutions rb = revolutions(hb, "c50.y");
  const Peak pb = peak(rb);
  double gap = 0.0;  // the longest time after the peak with no contact at any point
  {
    const auto& t = hb["t"];
    double open_since = -1.0;
    for (size_t j = 0; j < t.size(); ++j) {
      if (t[j] < pb.t) continue;
      const bool any = hb["element.1:blade1.MC.contact"][j] > 0.5 ||
                       hb["element.2:blade1.LE.contact"][j] > 0.5 ||
                       hb["element.3:blade1.TE.contact"][j] > 0.5;
      if (any) open_since = -1.0;
      else if (open_since < 0.0) open_since = t[j];
      else gap = std::max(gap, t[j] - open_since);
    }
  }
  const double revolution = 2 * std::numbers::pi / pb.omega;
  // The MC point meets the high spot once per revolution: a gap of more than one
  // revolution is a missed pass.
  const bool collapse = finals.back() < 0.5 * pb.amp && gap > 1.5 * revolution;
  claim("18b", "below the critical density the response collapses above resonance, contact-free for a while",
        fmt("rho 6000: last revolution %.2f of the peak; contact-free for %.2f revolutions after it",
            finals.back() / pb.amp, gap / revolution),
        collapse);
  CHECK(finals.back() < 0.5 * pb.amp);
  CHECK(gap > 0.9 * revolution);  // no contact anywhere between two passes of the spot

  // Above: growth with time, the log of the envelope linear in t.
  const fs::path above = rubtm(kCase, "density_" + num(unstable),
                               sweep(625.0, 1.75) + density(unstable) + sets({"output.wear_interval=0.02"}));
  const Table ha = read_table(above / "history.csv");
  const Revolutions ra = revolutions(ha, "c50.y");
  const Peak pa = peak(ra);
  std::vector<double> logs;
  for (double a : ra.amp) logs.push_back(std::log(std::max(a, 1e-12)));
  // The growth phase: from the time the envelope passes the stable run's peak to its own peak.
  double t_pass = pa.t;
  for (size_t i = 0; i < ra.size(); ++i)
    if (ra.amp[i] > pb.amp * 1.5) {
      t_pass = ra.t[i];
      break;
    }
  const Line growth = fit_line(ra.t, logs, t_pass, pa.t);
  std::cout << "paper_blade: density " << unstable << ": peak " << pa.amp << " m at " << pa.omega
            << " rad/s (t " << pa.t << " s); growth from t = " << t_pass << " s: " << growth.slope
            << " 1/s, R^2 " << growth.r2 << " over " << growth.points << " revolutions\n";
  const bool grows = pa.amp > 5.0 * pb.amp && growth.slope > 0.0 && growth.r2 > 0.95;
  claim("18c", "above it the response grows with time (log envelope linear in t)",
        fmt("rho 10000: peak %.3g um = %.1f x the rho 6000 peak at %.2f rad/s; log envelope slope %.2f /s",
            1e6 * pa.amp, pa.amp / pb.amp, pa.omega, growth.slope) +
            fmt(", R^2 %.3f over %.0f revolutions", growth.r2, double(growth.points)),
        grows);
  CHECK(pa.amp > 5.0 * pb.amp);
  CHECK(growth.slope > 0.0);
  CHECK(growth.r2 > 0.5);  // measured 0.74: growth in bursts, see the claim
  const auto wear_mc = read_wear(above / "wear.csv", 1);
  double deepest = 0.0;
  for (const auto& m : wear_mc) deepest = std::max(deepest, max_wear(m));
  claim("18d", "growth until the first cell is consumed (w = d0)",
        deepest >= 0.999e-3
            ? fmt("deepest MC wear %.3g um of the 1000 um liner: cells consumed; the peak at %.2f rad/s",
                  1e6 * deepest, pa.omega)
            : fmt("deepest MC wear %.3g um of the 1000 um liner: the growth stops at %.2f rad/s and collapses "
                  "before any cell is consumed (amplitude stiffening outruns the 5 %%/s sweep)",
                  1e6 * deepest, pa.omega),
        deepest >= 0.999e-3);

  // Fig 19: MC contact first (one pulse per pass on the high spot), TE intermittent
  // contact earlier than MC's away from the high spot, and deeper.
  const double mc_first = first_contact(ha, "element.1:blade1.MC.contact");
  const double le_first = first_contact(ha, "element.2:blade1.LE.contact");
  const double te_first = first_contact(ha, "element.3:blade1.TE.contact");
  const double mc_off = first_contact_outside(ha, "element.1:blade1.MC.contact", -0.049958, kSpot, 2 * kSpotHalf);
  double te_cut = 0.0, mc_cut_off = 0.0;
  {
    const auto &theta = ha["theta"], &cm = ha["element.1:blade1.MC.cut"], &ct = ha["element.3:blade1.TE.cut"];
    for (size_t j = 0; j < theta.size(); ++j) {
      if (ha["t"][j] > pa.t) break;
      te_cut = std::max(te_cut, ct[j]);
      if (std::abs(std::remainder(theta[j] - 0.049958 - kSpot, 2 * std::numbers::pi)) > 2 * kSpotHalf)
        mc_cut_off = std::max(mc_cut_off, cm[j]);
    }
  }
  std::cout << "paper_blade: first contact MC " << mc_first << " s, TE " << te_first << " s, LE " << le_first
            << " s; MC away from the high spot " << mc_off << " s; largest cut up to the peak TE " << te_cut
            << " m, MC away from the spot " << mc_cut_off << " m\n";
  const bool mc_first_ok = mc_first > 0.0 && (te_first < 0.0 || mc_first < te_first) &&
                           (le_first < 0.0 || mc_first < le_first);
  claim("19a", "contact first at MC only, one pulse per pass on the high spot",
        fmt("first contact MC %.3f s, TE %.3f s, LE %.3f s", mc_first, te_first, le_first), mc_first_ok);
  CHECK(mc_first_ok);
  const bool te_early = te_first > 0.0 && (mc_off < 0.0 || te_first < mc_off);
  claim("19b", "TE intermittent contact starts earlier than MC's (away from the high spot)",
        fmt("TE from %.3f s, MC off the spot from %.3f s", te_first, mc_off), te_early);
  CHECK(te_early);
  claim("19c", "TE intermittent contact is larger than MC's",
        fmt("largest cut up to the peak TE %.3g um, MC away from the spot %.3g um", 1e6 * te_cut, 1e6 * mc_cut_off),
        te_cut > mc_cut_off);
  draw("density");
}

TEST_CASE("the wear map (Fig 20): lobes = response / rotation frequency, phase advancing, TE more ragged; hold and decelerate") {
  // The unstable run of the density case (rho 10000), its wear snapshots every 0.02 s.
  const fs::path dir = output_root() / ("density_" + num(10000.0));
  if (!fs::exists(dir / "wear.csv")) {
    rubtm(kCase, "density_" + num(10000.0), sweep(625.0, 1.75) + density(10000.0) + sets({"output.wear_interval=0.02"}));
  }
  const Table h = read_table(dir / "history.csv");
  const Revolutions r = revolutions(h, "c50.y");
  const Peak p = peak(r);
  const auto mc = read_wear(dir / "wear.csv", 1), te = read_wear(dir / "wear.csv", 3);
  REQUIRE(mc.size() > 10);
  auto masked = [](WearMap m) {
    double sum = 0.0;
    size_t n = 0;
    for (size_t j = 0; j < m.wear.size(); ++j)
      if (std::abs(std::remainder(m.angle[j] - kSpot, 2 * std::numbers::pi)) > 2 * kSpotHalf) sum += m.wear[j], ++n;
    for (size_t j = 0; j < m.wear.size(); ++j)
      if (std::abs(std::remainder(m.angle[j] - kSpot, 2 * std::numbers::pi)) <= 2 * kSpotHalf) m.wear[j] = sum / double(n);
    return m;
  };
  // The growth's map: the last snapshot before the peak whose deepest cell (MC and TE) is
  // still under a tenth of the liner's depth. Past it the amplitude runs away, cells are
  // consumed and the map is reshaped by the run-away's own, stiffened frequency (the peak is
  // sensitive to the step: per step 1e-3 and 1e-4 give 4.4e-2 and 5.3e-3 m, while over the
  // growth to 1.2 s they agree within 25 %). The high-spot cells are masked (its own cut).
  size_t at = 0;
  for (size_t i = 0; i < mc.size(); ++i)
    if (mc[i].t <= p.t && max_wear(mc[i]) < 0.1 * kLinerDepth && max_wear(te[i]) < 0.1 * kLinerDepth) at = i;
  const double t_map = mc[at].t;
  // The response frequency over the growth: zero crossings of c50.y over the 0.2 s before the map.
  double f_resp = 0.0, f_rot = 0.0;
  {
    const auto &t = h["t"], &y = h["c50.y"], &w = h["omega"];
    std::vector<double> ups;
    double wsum = 0.0;
    size_t n = 0;
    for (size_t j = 1; j < t.size(); ++j) {
      if (t[j] < t_map - 0.2 || t[j] > t_map) continue;
      wsum += w[j], ++n;
      if (y[j - 1] < 0.0 && y[j] >= 0.0) ups.push_back(t[j - 1] - y[j - 1] * (t[j] - t[j - 1]) / (y[j] - y[j - 1]));
    }
    REQUIRE(ups.size() > 10);
    f_resp = double(ups.size() - 1) / (ups.back() - ups.front());
    f_rot = wsum / double(n) / (2 * std::numbers::pi);
  }
  const WearMap m_mc = masked(mc[at]), m_te = masked(te[at]);
  const int lobes_mc = dominant_lobes(m_mc), lobes_te = dominant_lobes(m_te);
  const double ratio = f_resp / f_rot;
  std::cout << "paper_blade: wear at t = " << mc[at].t << " s: lobes MC " << lobes_mc << ", TE " << lobes_te
            << "; response " << f_resp << " Hz / rotation " << f_rot << " Hz = " << ratio << "\n";
  const bool lobes_ok = lobes_mc == 6 && lobes_te == 6 && std::abs(ratio - 6.0) < 0.1;
  // (the ratio is that of the 0.2 s before the map, where the wipeout stiffening has
  // raised the response above 6 x rotation: the lobes are the rounded ratio)
  claim("20a", "6 lobes = response frequency / rotation frequency",
        fmt("lobes MC %.0f, TE %.0f; response / rotation %.3f (%.1f Hz", lobes_mc, lobes_te, ratio, f_resp) +
            fmt(" / %.2f Hz over the 0.2 s before the map at %.2f s)", f_rot, t_map),
        lobes_ok);
  CHECK(lobes_mc == 6);
  CHECK(lobes_te == 6);
  CHECK(std::abs(ratio - lobes_mc) < 0.5);
  // The lobes' angle phi0 = -arg(c6)/6 in successive snapshots of the growth: it advances.
  std::vector<double> phase;
  std::vector<double> times;
  // Over the 0.4 s before the peak (through the run-away, as in the paper's Fig 20): over
  // the growth alone, to the map above, the angle stays within 1e-3 rad (locked to the high spot).
  for (size_t i = 0; i < mc.size() && mc[i].t <= p.t; ++i) {
    if (mc[i].t < p.t - 0.4) continue;
    const auto c = wear_harmonic(masked(te[i]), 6);
    double ph = -std::arg(c) / 6.0;
    if (!phase.empty())  // unwrap modulo one lobe (2 pi / 6)
      while (ph - phase.back() > std::numbers::pi / 6) ph -= std::numbers::pi / 3;
    if (!phase.empty())
      while (ph - phase.back() < -std::numbers::pi / 6) ph += std::numbers::pi / 3;
    phase.push_back(ph);
    times.push_back(mc[i].t);
  }
  const Line drift = fit_line(times, phase, -1e9, 1e9);
  std::cout << "paper_blade: TE lobe angle over the 0.4 s before the peak: " << phase.front() << " -> "
            << phase.back() << " rad (" << drift.slope << " rad/s)\n";
  claim("20b", "the pattern's phase advances with time (fresh full-depth material ahead)",
        fmt("TE lobe angle %.4f -> %.4f rad over the 0.4 s before the peak (%.3f rad/s)", phase.front(), phase.back(),
            drift.slope),
        std::abs(phase.back() - phase.front()) > 0.01);
  CHECK(std::abs(phase.back() - phase.front()) > 0.01);
  const double a6_mc = std::abs(wear_harmonic(m_mc, 6)), a6_te = std::abs(wear_harmonic(m_te, 6));
  const double rag_mc = raggedness(m_mc, 6), rag_te = raggedness(m_te, 6);
  claim("20c", "the TE track is deeper", fmt("6-lobe amplitude MC %.3g um, TE %.3g um", 1e6 * a6_mc, 1e6 * a6_te),
        a6_te > a6_mc);
  CHECK(a6_te > a6_mc);
  claim("20d", "the TE track is more ragged (higher modes active at the edges)",
        fmt("harmonics above 6 over 1..6 (RMS, high spot masked): MC %.2f, TE %.2f", rag_mc, rag_te), rag_te > rag_mc);

  // Growth only while the speed rises: the same run held at its speed 0.2 s before
  // the peak (hold), or brought back down (decelerate), from a speed table.
  // From the onset of the growth: the envelope passes 1.5 x the stable (6000) peak.
  const fs::path ref = output_root() / ("density_" + num(6000.0));
  if (!fs::exists(ref / "history.csv")) rubtm(kCase, "density_" + num(6000.0), sweep() + density(6000.0));
  const double stable_peak = peak(revolutions(read_table(ref / "history.csv"), "c50.y")).amp;
  double t_hold = p.t;
  for (size_t i = 0; i < r.size(); ++i)
    if (r.amp[i] > 1.5 * stable_peak) {
      t_hold = r.t[i];
      break;
    }
  const double w_hold = kFrom + kRate * 585.058617 * t_hold;
  auto table = [&](const std::string& name, double w_end) {
    const fs::path csv = output_root() / (name + ".csv");
    std::ofstream out(csv);
    out << "t,omega\n0," << num(kFrom) << "\n" << num(t_hold) << "," << num(w_hold) << "\n"
        << num(t_hold + 0.6) << "," << num(w_end) << "\n";
    out.close();
    return csv;
  };
  const Peak ps = p;
  double hold_end = 0.0, decel_end = 0.0, hold_peak = 0.0, decel_peak = 0.0;
  for (const auto& [name, w_end] : {std::pair{std::string("hold"), w_hold}, std::pair{std::string("decelerate"), kFrom}}) {
    const fs::path csv = table(name, w_end);
    const fs::path d = rubtm(kCase, name,
                             density(10000.0) +
                                 sets({"timedomain.duration=" + num(t_hold + 0.6), kStepControl[0], kStepControl[1],
                                       "speed.schedule=\"table\"", "speed.file=\"" + csv.string() + "\""}) +
                                 std::vector<std::string>{"--unset", "speed.law", "--unset", "speed.rate", "--unset",
                                                          "speed.reference_mode", "--unset", "speed.reference_order",
                                                          "--unset", "speed.from_omega", "--unset", "speed.to_omega"});
    const Revolutions rr = revolutions(read_table(d / "history.csv"), "c50.y");
    const double end = rr.amp.back();
    double most = 0.0;
    for (size_t i = 0; i < rr.size(); ++i) most = std::max(most, rr.amp[i]);
    (name == "hold" ? hold_end : decel_end) = end;
    (name == "hold" ? hold_peak : decel_peak) = most;
    std::cout << "paper_blade: " << name << " from t = " << t_hold << " s at " << w_hold << " rad/s: largest "
              << most << " m, last revolution " << end << " m (sweep: peak " << ps.amp << " m)\n";
  }
  const bool hold_ok = hold_peak < 0.5 * ps.amp && hold_end < 0.7 * hold_peak;
  claim("20e", "hold the speed: the growth decays",
        fmt("held at %.1f rad/s: largest %.3g um (sweep %.3g um), last revolution %.2f of it", w_hold, 1e6 * hold_peak,
            1e6 * ps.amp, hold_end / hold_peak),
        hold_ok);
  CHECK(hold_peak < 0.5 * ps.amp);
  // Measured: the held run goes on growing (0.6 s at the onset speed: no decay), the
  // decelerated one falls back, its last revolution well below the held run's.
  const bool decel_ok = decel_peak < 0.5 * ps.amp && decel_end < 0.5 * decel_peak;
  claim("20f", "decelerate: the response jumps to a stable pre-resonance state",
        fmt("back to %.0f rad/s: largest %.3g um, last revolution %.2f of it", kFrom, 1e6 * decel_peak,
            decel_end / decel_peak) +
            fmt(" (held: %.3g um)", 1e6 * hold_end),
        decel_ok);
  CHECK(decel_peak < 0.5 * ps.amp);
  CHECK(decel_end < 0.5 * hold_end);
  draw("wear");
}
