#pragma once
// The cross-domain check the suites share: rubtm's settled harmonics of one
// channel (a DFT over its last whole periods, fourier.hpp) against one rubhb
// point of frf.csv (<channel>:h0 .. :hH and :max), harmonic by harmonic,
// relative to rubhb's peak of the channel.

#include <cmath>
#include <string>
#include <vector>

#include "fourier.hpp"
#include "suite.hpp"

namespace rub::validation {

struct HarmonicGap {
  double peak = 0.0;       // rubhb's <channel>:max
  double worst = 0.0;      // max over k of |tm_k - hb_k| / peak
  int at = 0;              // the k of worst
  std::vector<double> tm;  // rubtm's: k = 0 the mean, k >= 1 the amplitude
  std::vector<double> hb;  // rubhb's <channel>:hk
};

// history: rubtm's history.csv (rows a whole fraction of the period 2 pi / w
// apart); frf: rubhb's frf.csv, compared at `row`. The suites require peak > 0.
inline HarmonicGap harmonic_gap(const Table& history, const Table& frf, const std::string& channel,
                                double w, int periods, int harmonics, size_t row = 0) {
  HarmonicGap g;
  g.peak = frf[channel + ":max"][row];
  const auto c = whole_period_harmonics(history["t"], history[channel], w, periods, harmonics);
  for (int k = 0; k <= harmonics; ++k) {
    g.tm.push_back(k == 0 ? c[0].real() : std::abs(c[size_t(k)]));
    g.hb.push_back(frf[channel + ":h" + std::to_string(k)][row]);
    const double e = std::abs(g.tm.back() - g.hb.back()) / g.peak;
    if (e > g.worst) g.worst = e, g.at = k;
  }
  return g;
}

}  // namespace rub::validation
