// Step response (paper Fig. 11a): overshoot, rise and settling time of one
// pose axis after a commanded step, all relative to the pre-step mean.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "channels.hpp"
#include "mvip/verification/metrics.hpp"

namespace mvip::verification {
namespace {

constexpr const char* kWho = "step_metrics";

// First time (after the step) the response, signed along the step, reaches `level`.
double first_reach(const detail::Samples& s, std::size_t from, double sign, double pre, double level, double t0) {
  for (std::size_t i = from; i < s.v.size(); ++i) {
    if (sign * (s.v[i] - pre) >= level) return s.t[i] - t0;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

StepMetrics step_metrics(const RunRecord& rec, int axis, double step_time_s, double step_size, double band_fraction) {
  detail::require_frames(rec, kWho);
  detail::require_axis(axis, 6, kWho);
  if (!std::isfinite(step_size) || step_size == 0.0 || !std::isfinite(step_time_s) ||
      !(band_fraction > 0.0 && band_fraction < 1.0)) {
    throw std::invalid_argument(std::string(kWho) + ": need a finite non-zero step_size, a finite step_time_s and "
                                "band_fraction in (0, 1)");
  }
  const auto s = detail::samples(rec, detail::pose(axis), kWho, "pose");
  const auto first_after = static_cast<std::size_t>(std::lower_bound(s.t.begin(), s.t.end(), step_time_s) - s.t.begin());
  const std::size_t after = s.v.size() - first_after;
  if (first_after == 0) throw std::invalid_argument(std::string(kWho) + ": no frames before the step");
  if (after < 10) throw std::invalid_argument(std::string(kWho) + ": fewer than 10 frames after the step");

  double pre = 0.0;
  for (std::size_t i = 0; i < first_after; ++i) pre += s.v[i];
  pre /= static_cast<double>(first_after);
  const std::size_t tail = std::max<std::size_t>(1, after / 10);
  double final_value = 0.0;
  for (std::size_t i = s.v.size() - tail; i < s.v.size(); ++i) final_value += s.v[i] - pre;
  final_value /= static_cast<double>(tail);

  const double sign = step_size > 0.0 ? 1.0 : -1.0;
  const double reach = sign * final_value;  // > 0 when the response went the commanded way
  double peak = -INFINITY;
  for (std::size_t i = first_after; i < s.v.size(); ++i) peak = std::max(peak, sign * (s.v[i] - pre));

  StepMetrics m;
  m.final_value = final_value;
  m.overshoot_percent = reach > 0.0 ? std::max(0.0, peak - reach) / reach * 100.0 : std::numeric_limits<double>::quiet_NaN();
  m.rise_time_s = first_reach(s, first_after, sign, pre, 0.9 * reach, step_time_s) -
                  first_reach(s, first_after, sign, pre, 0.1 * reach, step_time_s);
  // Settling: the frame after the last one outside the band (0 if never out,
  // NaN if the record ends outside it).
  const double band = band_fraction * std::abs(step_size);
  m.settling_time_s = 0.0;
  for (std::size_t i = s.v.size(); i-- > first_after;) {
    if (std::abs(s.v[i] - pre - final_value) > band) {
      m.settling_time_s = i + 1 < s.v.size() ? s.t[i + 1] - step_time_s : std::numeric_limits<double>::quiet_NaN();
      break;
    }
  }
  return m;
}

}  // namespace mvip::verification
