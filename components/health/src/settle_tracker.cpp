#include "mvip/health/settle_tracker.hpp"

namespace mvip::health {

bool inside_settled_bounds(const PlatformObservation& obs, const SettledThresholds& t, double scale) {
  if (!obs.estimate_valid) return false;
  const auto& p = obs.pose;
  const auto& v = obs.velocity;
  return p.head<3>().cwiseAbs().maxCoeff() <= scale * t.position_m &&
         p.tail<3>().cwiseAbs().maxCoeff() <= scale * t.angle_rad &&
         v.head<3>().cwiseAbs().maxCoeff() <= scale * t.velocity_mps &&
         v.tail<3>().cwiseAbs().maxCoeff() <= scale * t.rate_radps;
}

namespace {
double seconds_between(std::uint64_t from_ns, std::uint64_t to_ns) { return static_cast<double>(to_ns - from_ns) * 1e-9; }
}  // namespace

bool SettleTracker::observe(const PlatformObservation& obs, std::uint64_t now_ns) {
  if (since_ns_ && now_ns < *since_ns_) reset();  // a clock step back restarts the hold
  if (!since_ns_) {
    if (!inside_settled_bounds(obs, thresholds_)) return false;
    since_ns_ = now_ns;
  }
  if (inside_settled_bounds(obs, thresholds_, thresholds_.exit_factor)) {
    outside_since_ns_.reset();
  } else {
    if (!outside_since_ns_ || now_ns < *outside_since_ns_) outside_since_ns_ = now_ns;
    if (seconds_between(*outside_since_ns_, now_ns) >= thresholds_.exit_persist_s) {
      reset();
      return false;
    }
    return settled_;  // a short excursion neither ends the hold nor completes it
  }
  settled_ = seconds_between(*since_ns_, now_ns) >= thresholds_.hold_s;
  return settled_;
}

}  // namespace mvip::health
