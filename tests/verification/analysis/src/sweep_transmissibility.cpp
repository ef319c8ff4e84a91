// Swept-sine transmissibility: the H1 estimate Sxy / Sxx (x stator, y floater
// acceleration) from Welch-averaged spectra, read on a log frequency grid.
// H1 is unbiased by noise on the output (the floater accelerometer), which is
// where the noise is; coherence says where the estimate can be trusted.
#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

#include "channels.hpp"
#include "mvip/verification/metrics.hpp"
#include "spectrum.hpp"

namespace mvip::verification {
namespace {

constexpr const char* kWho = "transmissibility_sweep";
using Complex = std::complex<double>;

struct CrossSpectra {
  std::vector<Complex> sxy;
  std::vector<double> sxx, syy;
};

// Welch: Hann segments of nfft frames, 50 % overlap, averaged (unscaled:
// only ratios of these spectra are used).
CrossSpectra welch(const std::vector<double>& x, const std::vector<double>& y, std::size_t nfft) {
  const auto window = detail::hann(nfft);
  CrossSpectra s{std::vector<Complex>(nfft / 2 + 1), std::vector<double>(nfft / 2 + 1),
                 std::vector<double>(nfft / 2 + 1)};
  for (std::size_t start = 0; start + nfft <= x.size(); start += nfft / 2) {
    const auto fx = detail::windowed_fft(x.data() + start, nfft, window, nfft);
    const auto fy = detail::windowed_fft(y.data() + start, nfft, window, nfft);
    for (std::size_t k = 0; k < fx.size(); ++k) {
      s.sxy[k] += std::conj(fx[k]) * fy[k];
      s.sxx[k] += std::norm(fx[k]);
      s.syy[k] += std::norm(fy[k]);
    }
  }
  return s;
}

// The bins within +/- 5 % of f around its nearest bin (one bin at low
// frequencies). Symmetric in f so a steep slope does not bias the average:
// a log-wide cell weighted by a log sweep's 1/f input spectrum would read
// high (+2 dB for a -40 dB/decade curve on a 5-point grid).
TonePoint read_cell(const CrossSpectra& s, double f_hz, double bin_hz) {
  const auto last = static_cast<long>(s.sxx.size()) - 1;
  const long centre = std::clamp(std::lround(f_hz / bin_hz), 1L, last);
  const long half = static_cast<long>(0.05 * static_cast<double>(centre));
  const long lo = std::max(1L, centre - half), hi = std::min(last, centre + half);
  Complex sxy = 0.0;
  double sxx = 0.0, syy = 0.0;
  for (long k = lo; k <= hi; ++k) {
    sxy += s.sxy[static_cast<std::size_t>(k)];
    sxx += s.sxx[static_cast<std::size_t>(k)];
    syy += s.syy[static_cast<std::size_t>(k)];
  }
  if (!(sxx > 0.0)) {
    throw std::invalid_argument(std::string(kWho) + ": no stator excitation near " + std::to_string(f_hz) + " Hz");
  }
  const Complex h = sxy / sxx;
  return {f_hz, std::abs(h), std::arg(h), syy > 0.0 ? std::norm(sxy) / (sxx * syy) : 0.0};
}

}  // namespace

std::vector<TonePoint> transmissibility_sweep(const RunRecord& rec, int axis, double f_lo_hz, double f_hi_hz,
                                              int points) {
  detail::require_frames(rec, kWho);
  detail::require_axis(axis, 3, kWho);
  detail::require_below_nyquist(f_lo_hz, rec.rate_hz, kWho);
  detail::require_below_nyquist(f_hi_hz, rec.rate_hz, kWho);
  if (!(f_hi_hz > f_lo_hz) || points < 2) {
    throw std::invalid_argument(std::string(kWho) + ": need f_lo < f_hi and points >= 2");
  }
  // Resolution at least f_lo / 2, so the lowest grid point has bins of its own.
  const std::size_t nfft = detail::next_pow2(static_cast<std::size_t>(std::ceil(2.0 * rec.rate_hz / f_lo_hz)));
  const auto x = detail::uniform(rec, detail::stator_accel(axis), kWho, "stator_accel");
  const auto y = detail::uniform(rec, detail::floater_accel(axis), kWho, "floater_accel");
  if (x.size() < nfft) {
    throw std::invalid_argument(std::string(kWho) + ": record spans " + std::to_string(x.size()) +
                                " frames, f_lo = " + std::to_string(f_lo_hz) + " Hz needs at least " +
                                std::to_string(nfft) + " (one Welch segment)");
  }
  const CrossSpectra s = welch(x, y, nfft);
  const double bin_hz = rec.rate_hz / static_cast<double>(nfft);
  const double span = std::log(f_hi_hz / f_lo_hz);
  std::vector<TonePoint> out;
  out.reserve(static_cast<std::size_t>(points));
  for (int k = 0; k < points; ++k) {
    const double f = f_lo_hz * std::exp(span * k / (points - 1));
    out.push_back(read_cell(s, f, bin_hz));
  }
  return out;
}

}  // namespace mvip::verification
