#pragma once
// Measurements of the full-chord blade suites (validation/paper_blade) on rubtm's
// results: the response envelope per revolution through a speed sweep, its peak
// (the resonant speed, refined by a parabola), a least-squares line (the growth
// rate of log envelope against t), and the wear map's harmonics (Fig 20: lobes
// and their phase, the raggedness of a track). The runs themselves are the case
// files data/paper/paper_blade_{a,b}.toml with --set overrides (runs.cpp).

#include <complex>
#include <filesystem>
#include <string>
#include <vector>

#include "suite.hpp"

namespace rub::validation::blade {

// One value per whole revolution (theta from 2 pi k to 2 pi (k + 1)).
struct Revolutions {
  std::vector<double> t, omega, amp;  // mid time (s), mean speed (rad/s), max |channel|
  size_t size() const { return t.size(); }
};
Revolutions revolutions(const Table& h, const std::string& channel);

// The largest envelope value and its speed, refined by the parabola through the
// largest revolution and its neighbours (the speed at its vertex).
struct Peak {
  double omega = 0.0, amp = 0.0, t = 0.0;
  size_t index = 0;
};
Peak peak(const Revolutions& r);

// y = a + b x by least squares over x in [x0, x1]: slope b and R^2.
struct Line {
  double intercept = 0.0, slope = 0.0, r2 = 0.0;
  size_t points = 0;
};
Line fit_line(const std::vector<double>& x, const std::vector<double>& y, double x0, double x1);

// wear.csv (t, element, track, cell, angle, wear): one element's map at one snapshot.
struct WearMap {
  double t = 0.0;
  std::vector<double> angle, wear;
};
// Every snapshot of an element's track, in time order.
std::vector<WearMap> read_wear(const std::filesystem::path& csv, int element);
// Complex Fourier coefficient of the map at harmonic k (sum w e^{-i k angle} / N * 2).
std::complex<double> wear_harmonic(const WearMap& m, int k);
// Dominant harmonic >= 1 (largest |coefficient|, k up to N/2).
int dominant_lobes(const WearMap& m);
// Raggedness: RMS of the map's harmonics above `above` over the RMS of harmonics 1..above.
double raggedness(const WearMap& m, int above);
double max_wear(const WearMap& m);

// The first time a 0/1 channel is 1 at t >= t0 whose point sits outside the high
// spot (|wrap(theta + angle - spot)| > half_width), or -1: intermittent contact.
double first_contact_outside(const Table& h, const std::string& contact, double angle,
                             double spot, double half_width, double t0 = 0.0);
double first_contact(const Table& h, const std::string& contact);

// Runs rubtm on a data/paper case with the given --set/--unset arguments into
// output_root()/name (REQUIREs exit 0); returns the folder.
std::filesystem::path rubtm(const std::string& case_name, const std::string& name,
                            const std::vector<std::string>& args);
// "key=value" as two arguments --set key=value, one per entry.
std::vector<std::string> sets(const std::vector<std::string>& key_values);

// One line of the suite's comparison table (printed, and appended to
// output_root()/claims.csv for the README's Gallery): the paper's statement,
// what rub measures, and whether it holds.
void claim(const std::string& id, const std::string& paper, const std::string& measured, bool holds);

}  // namespace rub::validation::blade
