#include "spectrum.hpp"

#include <cmath>
#include <numeric>
#include <unsupported/Eigen/FFT>

namespace mvip::verification::detail {

std::size_t next_pow2(std::size_t n) {
  std::size_t p = 1;
  while (p < n) p <<= 1U;
  return p;
}

// Periodic Hann (the DFT-even form): exact amplitude correction 2/sum(w) for
// a sine on a bin.
std::vector<double> hann(std::size_t n) {
  std::vector<double> w(n);
  for (std::size_t i = 0; i < n; ++i) {
    w[i] = 0.5 - 0.5 * std::cos(2.0 * M_PI * static_cast<double>(i) / static_cast<double>(n));
  }
  return w;
}

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

std::vector<std::complex<double>> windowed_fft(const double* data, std::size_t n, const std::vector<double>& window,
                                               std::size_t nfft) {
  const double m = std::accumulate(data, data + n, 0.0) / static_cast<double>(n);
  std::vector<double> x(nfft, 0.0);
  for (std::size_t i = 0; i < n; ++i) x[i] = (data[i] - m) * window[i];
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, x);
  spectrum.resize(nfft / 2 + 1);
  return spectrum;
}

}  // namespace mvip::verification::detail
