// Internal: the Hann-windowed FFT both spectral estimators (Welch sweep H1,
// noise amplitude spectrum) use, so the window and its corrections live once.
#pragma once

#include <complex>
#include <cstddef>
#include <vector>

namespace mvip::verification::detail {

std::size_t next_pow2(std::size_t n);
std::vector<double> hann(std::size_t n);
double sum(const std::vector<double>& v);

// Spectrum (bins 0..nfft/2) of data[0..n) with its mean removed, multiplied by
// `window` (size n) and zero-padded to nfft >= n.
std::vector<std::complex<double>> windowed_fft(const double* data, std::size_t n, const std::vector<double>& window,
                                               std::size_t nfft);

}  // namespace mvip::verification::detail
