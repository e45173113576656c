// Amplitude spectra: a sinusoid on a bin gives its amplitude exactly, with or
// without the Hann window; the mean goes to the 0 Hz bin; fft.csv from a history.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "rub/cases/fft.hpp"
#include "scratch.hpp"

TEST_CASE("bin-centred sinusoids give their amplitudes") {
  const double dt = 1e-3;
  const size_t n = 1000;  // 1 s: bins every 1 Hz
  std::vector<double> x(n);
  for (size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    x[i] = 0.3 + 2.5 * std::cos(2 * M_PI * 50.0 * t + 0.4) + 0.7 * std::sin(2 * M_PI * 120.0 * t);
  }
  for (bool hann : {false, true}) {
    CAPTURE(hann);
    const rub::Spectrum s = rub::amplitude_spectrum({x}, dt, hann);
    REQUIRE(s.frequency_hz.size() == n / 2 + 1);
    CHECK(s.frequency_hz[50] == doctest::Approx(50.0).epsilon(1e-14));
    CHECK(s.amplitude[0][0] == doctest::Approx(0.3).epsilon(1e-12));
    CHECK(s.amplitude[0][50] == doctest::Approx(2.5).epsilon(1e-12));
    CHECK(s.amplitude[0][120] == doctest::Approx(0.7).epsilon(1e-12));
    if (!hann) CHECK(s.amplitude[0][80] < 1e-12);
    // The Hann window leaks into the neighbours by exactly one half.
    if (hann) CHECK(s.amplitude[0][51] == doctest::Approx(1.25).epsilon(1e-12));
  }
}

TEST_CASE("fft.csv from the columns of a history file over a window") {
  const auto d = rub::test::process_dir("rub_test_fft_");
  std::filesystem::create_directories(d);
  {
    std::ofstream h(d / "history.csv");
    h.precision(17);
    h << "t,theta,omega,q1,q2\n";
    for (int i = 0; i <= 3000; ++i) {
      const double t = i * 1e-3;
      h << t << ",0,0," << 1.5 * std::sin(2 * M_PI * 20.0 * t) << "," << (t < 1.0 ? 9.0 : 0.0) << "\n";
    }
  }
  // Window [1, 2): 1000 rows (t = 2.0 is excluded by taking [1, 1.999]).
  rub::write_fft_file(d / "history.csv", d / "fft.csv", {"q1", "q2"}, 1.0, 1.999, false);
  std::ifstream f(d / "fft.csv");
  std::string header, line;
  std::getline(f, header);
  CHECK(header == "frequency_hz,q1,q2");
  int rows = 0;
  double at20 = 0.0, q2max = 0.0;
  while (std::getline(f, line)) {
    double fr = 0, a = 0, b = 0;
    std::sscanf(line.c_str(), "%lf,%lf,%lf", &fr, &a, &b);
    if (std::abs(fr - 20.0) < 1e-9) at20 = a;
    q2max = std::max(q2max, b);
    ++rows;
  }
  CHECK(rows == 501);
  CHECK(at20 == doctest::Approx(1.5).epsilon(1e-9));
  CHECK(q2max < 1e-12);  // the 9.0 before t = 1 is outside the window
}
