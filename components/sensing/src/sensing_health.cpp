#include "mvip/sensing/sensing_health.hpp"

namespace mvip::sensing {
namespace {

constexpr const char* kPsdNames[6] = {"p1y", "p2y", "p3y", "p1z", "p2z", "p3z"};
constexpr const char* kAxisNames[3] = {"x", "y", "z"};

void append_group(std::string& out, const char* group, std::uint16_t valid, int first_bit, int count,
                  const char* const* names) {
  std::string items;
  for (int i = 0; i < count; ++i) {
    if (!(valid & (1u << (first_bit + i)))) items += std::string(" ") + names[i];
  }
  if (items.empty()) return;
  if (!out.empty()) out += ", ";
  out += group + items;
}

}  // namespace

std::string invalid_channel_names(std::uint16_t valid) {
  std::string out;
  append_group(out, "psd", valid, 0, 6, kPsdNames);
  append_group(out, "floater_accel", valid, 6, 3, kAxisNames);
  append_group(out, "stator_accel", valid, 9, 3, kAxisNames);
  return out;
}

SensingHealthMonitor::SensingHealthMonitor(const SensingHealthConfig& config) : config_(config) {}

void SensingHealthMonitor::roll_window(const EstimatorCounters& c, std::uint64_t now_ns) {
  if (now_ns - window_start_ns_ < config_.window_ns) return;
  const double missed = static_cast<double>(c.missed - window_start_.missed);
  const double seen = static_cast<double>(c.accepted - window_start_.accepted);
  lossy_ = missed + seen > 0.0 && missed / (missed + seen) > config_.max_missed_fraction;
  window_start_ = c;
  window_start_ns_ = now_ns;
}

HealthAssessment SensingHealthMonitor::assess(const StateEstimator& est, std::uint64_t last_frame_ns,
                                              std::uint64_t now_ns) {
  const auto& c = est.counters();
  // A restart resets the counters: start a fresh window rather than subtract.
  if (c.accepted < window_start_.accepted || c.missed < window_start_.missed) window_start_ = c;
  roll_window(c, now_ns);
  if (c.accepted == 0) return {msg::ComponentState::kStarting, "waiting for mvip/sensor_frame"};
  if (now_ns > last_frame_ns && now_ns - last_frame_ns > config_.stale_after_ns) {
    return {msg::ComponentState::kDegraded, "no sensor frame: estimate stale"};
  }
  const std::uint16_t valid = est.last_valid_mask();
  if ((valid & kAllChannelBits) != kAllChannelBits) {
    std::string detail = "invalid channels: " + invalid_channel_names(valid);
    if ((valid & kPsdBits) != kPsdBits) detail += "; pose held";
    return {msg::ComponentState::kDegraded, detail};
  }
  if (lossy_) return {msg::ComponentState::kDegraded, "sensor frames lost: sequence gaps above max_missed_fraction"};
  return {msg::ComponentState::kNominal, {}};
}

}  // namespace mvip::sensing
