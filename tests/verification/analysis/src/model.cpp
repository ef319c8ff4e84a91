#include "mvip/verification/model.hpp"

#include <cmath>
#include <stdexcept>

#include "channels.hpp"

namespace mvip::verification {

std::vector<TonePoint> model_transmissibility(const core::PlatformConfig& platform, int axis,
                                              const std::vector<double>& frequencies_hz, core::LoopModel model) {
  const char* who = "model_transmissibility";
  detail::require_axis(axis, 6, who);
  const double rate = platform.control.loop_rate_hz;
  for (double f : frequencies_hz) detail::require_below_nyquist(f, rate, who);
  const core::LoopAnalysis loop(platform.control.axes[static_cast<std::size_t>(axis)],
                                core::flown_axis_plant(platform, axis), rate);
  std::vector<TonePoint> out;
  out.reserve(frequencies_hz.size());
  for (double f : frequencies_hz) {
    const auto t = loop.transmissibility(f, model);
    out.push_back({f, std::abs(t), std::arg(t), 1.0});
  }
  return out;
}

std::vector<double> log_grid(double f_lo_hz, double f_hi_hz, int points) {
  if (!(f_lo_hz > 0.0) || !(f_hi_hz > f_lo_hz) || !std::isfinite(f_hi_hz) || points < 2) {
    throw std::invalid_argument("log_grid: need 0 < f_lo < f_hi (finite) and points >= 2");
  }
  std::vector<double> f(static_cast<std::size_t>(points));
  for (int k = 0; k < points; ++k) f[static_cast<std::size_t>(k)] = f_lo_hz * std::pow(f_hi_hz / f_lo_hz, static_cast<double>(k) / (points - 1));
  f.back() = f_hi_hz;
  return f;
}

}  // namespace mvip::verification
