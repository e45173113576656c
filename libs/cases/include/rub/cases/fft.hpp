#pragma once
// Amplitude spectra for fft.csv (FFTW real-to-complex transforms).
//
// For N samples x_n at spacing dt, optionally windowed by the periodic Hann
// window w_n = (1 - cos(2 pi n / N)) / 2, the single-sided amplitude at
// f_k = k / (N dt), k = 0 .. N/2, is
//   A_0 = |X_0| / S,  A_k = 2 |X_k| / S (0 < k < N/2),  A_{N/2} = |X_{N/2}| / S (N even),
// with X the DFT of w x and S = sum w_n (N without a window): a sinusoid of
// amplitude A on a bin frequency gives exactly A at that bin, with or without
// the window.

#include <filesystem>
#include <string>
#include <vector>

namespace rub {

struct Spectrum {
  std::vector<double> frequency_hz;
  std::vector<std::vector<double>> amplitude;  // per signal, one entry per frequency
};

// signals: each of the same length N >= 2. dt > 0.
Spectrum amplitude_spectrum(const std::vector<std::vector<double>>& signals, double dt, bool hann);

// Reads the columns `channels` of a history.csv over t in [start, end] and
// writes fft.csv (frequency_hz, then one column per channel). Throws InputError
// when a channel is missing or the window holds fewer than 2 rows.
void write_fft_file(const std::filesystem::path& history, const std::filesystem::path& fft,
                    const std::vector<std::string>& channels, double start, double end, bool hann);

}  // namespace rub
