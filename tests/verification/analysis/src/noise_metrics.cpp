// Static noise (paper Table 3, Figs. 11b and 12): rms of the pose and of the
// floater acceleration about their means, acceleration peak-to-peak, and the
// largest line of the acceleration's amplitude spectrum.
#include <algorithm>
#include <cmath>

#include "channels.hpp"
#include "mvip/verification/metrics.hpp"
#include "spectrum.hpp"

namespace mvip::verification {
namespace {

constexpr const char* kWho = "noise_metrics";

double rms_about_mean(const std::vector<double>& v) {
  const double m = detail::mean(v);
  double sq = 0.0;
  for (double x : v) sq += (x - m) * (x - m);
  return std::sqrt(sq / static_cast<double>(v.size()));
}

}  // namespace

// Single-sided amplitude spectrum, Hann window over the whole record
// (zero-padded to a power of two), amplitude-corrected: 2 |X_k| / sum(w),
// so a sine of amplitude A on a bin reads A. DC bin excluded.
std::vector<std::pair<double, double>> acceleration_spectrum(const RunRecord& rec, int axis) {
  const char* who = "acceleration_spectrum";
  detail::require_frames(rec, who, 16);
  detail::require_axis(axis, 3, who);
  const auto x = detail::uniform(rec, detail::floater_accel(axis), who, "floater_accel");
  const auto window = detail::hann(x.size());
  const std::size_t nfft = detail::next_pow2(x.size());
  const auto spectrum = detail::windowed_fft(x.data(), x.size(), window, nfft);
  const double scale = 2.0 / detail::sum(window);
  std::vector<std::pair<double, double>> out;
  out.reserve(spectrum.size());
  for (std::size_t k = 1; k < spectrum.size(); ++k) {
    out.emplace_back(static_cast<double>(k) * rec.rate_hz / static_cast<double>(nfft), scale * std::abs(spectrum[k]));
  }
  return out;
}

NoiseMetrics noise_metrics(const RunRecord& rec) {
  detail::require_frames(rec, kWho, 16);
  NoiseMetrics n;
  for (int a = 0; a < 6; ++a) {
    n.pose_rms[static_cast<std::size_t>(a)] = rms_about_mean(detail::samples(rec, detail::pose(a), kWho, "pose").v);
  }
  for (int a = 0; a < 3; ++a) {
    const auto i = static_cast<std::size_t>(a);
    const auto v = detail::samples(rec, detail::floater_accel(a), kWho, "floater_accel").v;
    n.accel_rms[i] = rms_about_mean(v);
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    n.accel_peak_to_peak[i] = *hi - *lo;
    const auto spectrum = acceleration_spectrum(rec, a);
    const auto peak = std::max_element(spectrum.begin(), spectrum.end(),
                                       [](const auto& p, const auto& q) { return p.second < q.second; });
    n.largest_spectral_peak[i] = peak->second;
    n.largest_peak_hz[i] = peak->first;
  }
  return n;
}

}  // namespace mvip::verification
