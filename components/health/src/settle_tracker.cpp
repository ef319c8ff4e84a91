#include "mvip/health/settle_tracker.hpp"

namespace mvip::health {

bool inside_settled_bounds(const PlatformObservation& obs, const SettledThresholds& t) {
  if (!obs.estimate_valid) return false;
  const auto& p = obs.pose;
  const auto& v = obs.velocity;
  return p.head<3>().cwiseAbs().maxCoeff() <= t.position_m &&
         p.tail<3>().cwiseAbs().maxCoeff() <= t.angle_rad &&
         v.head<3>().cwiseAbs().maxCoeff() <= t.velocity_mps &&
         v.tail<3>().cwiseAbs().maxCoeff() <= t.rate_radps;
}

bool SettleTracker::observe(const PlatformObservation& obs, std::uint64_t now_ns) {
  if (!inside_settled_bounds(obs, thresholds_)) {
    reset();
    return false;
  }
  if (!since_ns_ || now_ns < *since_ns_) since_ns_ = now_ns;  // a clock step back restarts the hold
  settled_ = static_cast<double>(now_ns - *since_ns_) * 1e-9 >= thresholds_.hold_s;
  return settled_;
}

}  // namespace mvip::health
