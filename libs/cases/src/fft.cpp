#include "rub/cases/fft.hpp"

#include <fftw3.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "rub/cases/output_folder.hpp"
#include "rub/model/error.hpp"

namespace rub {

Spectrum amplitude_spectrum(const std::vector<std::vector<double>>& signals, double dt, bool hann) {
  Spectrum s;
  if (signals.empty()) return s;
  const size_t n = signals.front().size();
  RUB_DEMAND(n >= 2 && dt > 0.0);
  const size_t bins = n / 2 + 1;
  std::vector<double> window(n, 1.0);
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  if (hann)
    for (size_t i = 0; i < n; ++i)
      window[i] = 0.5 * (1.0 - std::cos(kTwoPi * static_cast<double>(i) / static_cast<double>(n)));
  double sum = 0.0;
  for (double w : window) sum += w;
  for (size_t k = 0; k < bins; ++k)
    s.frequency_hz.push_back(static_cast<double>(k) / (static_cast<double>(n) * dt));

  double* in = fftw_alloc_real(n);
  fftw_complex* out = fftw_alloc_complex(bins);
  // Planned once for all signals (FFTW planning is not thread safe: plan once, execute many).
  fftw_plan plan = fftw_plan_dft_r2c_1d(static_cast<int>(n), in, out, FFTW_ESTIMATE);
  for (const auto& x : signals) {
    RUB_DEMAND(x.size() == n);
    for (size_t i = 0; i < n; ++i) in[i] = window[i] * x[i];
    fftw_execute(plan);
    std::vector<double> a(bins);
    for (size_t k = 0; k < bins; ++k) {
      const double mag = std::hypot(out[k][0], out[k][1]);
      const bool edge = k == 0 || (n % 2 == 0 && k == n / 2);
      a[k] = (edge ? 1.0 : 2.0) * mag / sum;
    }
    s.amplitude.push_back(std::move(a));
  }
  fftw_destroy_plan(plan);
  fftw_free(in);
  fftw_free(out);
  return s;
}

void write_fft_file(const std::filesystem::path& history, const std::filesystem::path& fft,
                    const std::vector<std::string>& channels, double start, double end, bool hann) {
  std::ifstream in(history);
  if (!in) throw InputError(history.string() + ": cannot read the history file");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::istringstream h(line);
    std::string col;
    while (std::getline(h, col, ',')) header.push_back(col);
  }
  std::vector<size_t> columns;
  for (const auto& c : channels) {
    size_t k = 0;
    while (k < header.size() && header[k] != c) ++k;
    if (k == header.size()) throw InputError(history.string() + ": no column '" + c + "'");
    columns.push_back(k);
  }
  std::vector<std::vector<double>> signals(channels.size());
  std::vector<double> row;
  std::vector<double> times;
  while (std::getline(in, line)) {
    row.clear();
    const char* p = line.data();
    const char* e = line.data() + line.size();
    while (p < e) {
      double x = 0.0;
      auto r = std::from_chars(p, e, x);
      if (r.ec != std::errc()) x = std::nan("");
      row.push_back(x);
      p = r.ptr;
      while (p < e && *p != ',') ++p;
      if (p < e) ++p;
    }
    if (row.empty()) continue;
    const double t = row[0];
    const double slack = 1e-9 * std::max(1.0, std::abs(end));
    if (t < start - slack || t > end + slack) continue;
    times.push_back(t);
    for (size_t j = 0; j < columns.size(); ++j)
      signals[j].push_back(columns[j] < row.size() ? row[columns[j]] : std::nan(""));
  }
  if (times.size() < 2)
    throw InputError(history.string() + ": fewer than 2 rows in the fft window [" +
                     std::to_string(start) + ", " + std::to_string(end) + "] s");
  const double dt = (times.back() - times.front()) / static_cast<double>(times.size() - 1);
  const Spectrum s = amplitude_spectrum(signals, dt, hann);
  AtomicFile file(fft);
  std::ostream& out = file.stream();
  out << "frequency_hz";
  for (const auto& c : channels) out << "," << c;
  out << "\n";
  char buf[64];
  for (size_t k = 0; k < s.frequency_hz.size(); ++k) {
    auto r = std::to_chars(buf, buf + sizeof(buf), s.frequency_hz[k]);
    out.write(buf, r.ptr - buf);
    for (const auto& a : s.amplitude) {
      r = std::to_chars(buf, buf + sizeof(buf), a[k]);
      out << ',';
      out.write(buf, r.ptr - buf);
    }
    out << "\n";
  }
  file.commit();
}

}  // namespace rub
