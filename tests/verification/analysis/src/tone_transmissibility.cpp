// Stepped / multi-tone transmissibility by lock-in: core::ToneFit on floater
// and stator acceleration at each excitation frequency (the same estimator as
// tests/integration's acceleration_transmissibility, so the numbers agree).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "channels.hpp"
#include "mvip/core/tone_fit.hpp"
#include "mvip/verification/metrics.hpp"

namespace mvip::verification {
namespace {

constexpr const char* kWho = "transmissibility_tones";

double wrap_pi(double a) { return std::remainder(a, 2.0 * M_PI); }

struct Tone {
  double amplitude, phase;
};

// Standard error of a fitted sine amplitude: the residual after removing
// every requested tone (and the mean) has rms sigma, and a least-squares sine
// amplitude over N samples has standard error sigma * sqrt(2 / N).
double amplitude_standard_error(const detail::Samples& s, const std::vector<double>& freqs, const std::vector<Tone>& tones) {
  std::vector<double> residual = s.v;
  for (std::size_t k = 0; k < freqs.size(); ++k) {
    const double w = 2.0 * M_PI * freqs[k];
    for (std::size_t i = 0; i < residual.size(); ++i) residual[i] -= tones[k].amplitude * std::sin(w * s.t[i] + tones[k].phase);
  }
  const double m = detail::mean(residual);
  double sq = 0.0;
  for (double r : residual) sq += (r - m) * (r - m);
  const double n = static_cast<double>(residual.size());
  return std::sqrt(sq / n) * std::sqrt(2.0 / n);
}

// ToneFit's "samples do not determine the tone" is bad input here: the window
// is too short for this frequency.
Tone fit(const detail::Samples& s, double f_hz, const char* what) {
  core::ToneFit tone(f_hz);
  for (std::size_t i = 0; i < s.v.size(); ++i) tone.add(s.t[i], s.v[i]);
  try {
    return {tone.amplitude(), tone.phase_rad()};
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(std::string(kWho) + ": " + what + " at " + std::to_string(f_hz) + " Hz: " + e.what());
  }
}

}  // namespace

double snap_to_record_grid(double frequency_hz, double window_s) {
  if (!std::isfinite(frequency_hz) || !(frequency_hz > 0.0) || !std::isfinite(window_s) || !(window_s > 0.0)) {
    throw std::invalid_argument("snap_to_record_grid: need finite frequency_hz > 0 and window_s > 0");
  }
  return std::max(1.0, std::round(frequency_hz * window_s)) / window_s;
}

std::vector<TonePoint> transmissibility_tones(const RunRecord& rec, int axis,
                                              const std::vector<double>& frequencies_hz) {
  detail::require_frames(rec, kWho, 3);
  detail::require_axis(axis, 3, kWho);
  if (frequencies_hz.empty()) throw std::invalid_argument(std::string(kWho) + ": no frequencies given");
  for (double f : frequencies_hz) detail::require_below_nyquist(f, rec.rate_hz, kWho);
  const auto floater = detail::samples(rec, detail::floater_accel(axis), kWho, "floater_accel");
  const auto stator = detail::samples(rec, detail::stator_accel(axis), kWho, "stator_accel");

  std::vector<Tone> floater_tones;
  for (double f : frequencies_hz) floater_tones.push_back(fit(floater, f, "floater_accel"));
  const double standard_error = amplitude_standard_error(floater, frequencies_hz, floater_tones);

  std::vector<TonePoint> out;
  out.reserve(frequencies_hz.size());
  for (std::size_t k = 0; k < frequencies_hz.size(); ++k) {
    const double f = frequencies_hz[k];
    const Tone& yf = floater_tones[k];
    const Tone xs = fit(stator, f, "stator_accel");
    const double input = xs.amplitude;
    if (!(input > 0.0)) {
      throw std::invalid_argument(std::string(kWho) + ": no stator excitation at " + std::to_string(f) + " Hz");
    }
    TonePoint p;
    p.frequency_hz = f;
    p.magnitude = yf.amplitude / input;
    p.phase_rad = wrap_pi(yf.phase - xs.phase);
    p.coherence_or_snr = standard_error > 0.0 ? yf.amplitude / standard_error : INFINITY;
    out.push_back(p);
  }
  return out;
}

}  // namespace mvip::verification
