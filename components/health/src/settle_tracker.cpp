#include "mvip/health/settle_tracker.hpp"

#include <cmath>
#include <numbers>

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

PlatformObservation SlowMotionFilter::filter(const PlatformObservation& obs, std::uint64_t now_ns) {
  if (cutoff_hz_ <= 0.0) return obs;
  if (!obs.estimate_valid || (last_ns_ && now_ns < *last_ns_)) {
    restart();  // nothing to filter, or a clock step back: start again from the next sample
    return obs;
  }
  const double wc = 2.0 * std::numbers::pi * cutoff_hz_;
  if (!last_ns_) {
    pose_.fill(obs.pose);
  } else {
    const double a = 1.0 - std::exp(-wc * seconds_between(*last_ns_, now_ns));
    const core::Vec6* in = &obs.pose;
    for (auto& stage : pose_) {
      stage += a * (*in - stage);
      in = &stage;
    }
  }
  last_ns_ = now_ns;
  PlatformObservation slow = obs;
  slow.pose = pose_[kStages - 1];
  slow.velocity = wc * (pose_[kStages - 2] - pose_[kStages - 1]);  // d/dt of the last stage
  return slow;
}

bool StatorShakeDetector::observe(const core::Vec3& accel, std::uint64_t now_ns) {
  if (!last_ns_ || now_ns < *last_ns_) {
    mean_ = accel;
    mean_square_ = 0.0;
  } else {
    const double dt = seconds_between(*last_ns_, now_ns);
    mean_ += (1.0 - std::exp(-dt / (kMeanWindows * window_s_))) * (accel - mean_);
    mean_square_ += (1.0 - std::exp(-dt / window_s_)) * ((accel - mean_).squaredNorm() - mean_square_);
  }
  last_ns_ = now_ns;
  return shaken();
}

bool SettleTracker::observe(const PlatformObservation& obs, std::uint64_t now_ns) {
  if (since_ns_ && now_ns < *since_ns_) reset();  // a clock step back restarts the hold
  slow_last_ = slow_.filter(obs, now_ns);
  judging_slow_ = shake_.observe(obs.stator_accel, now_ns) && thresholds_.motion_cutoff_hz > 0.0;
  const PlatformObservation& judged = judging_slow_ ? slow_last_ : obs;
  // Near the stroke guard is never settled, however briefly: a margin, not noise.
  if (obs.pose.head<3>().cwiseAbs().maxCoeff() > thresholds_.max_excursion_m) {
    reset();
    return false;
  }
  if (!since_ns_) {
    if (!inside_settled_bounds(judged, thresholds_)) return false;
    since_ns_ = now_ns;
  }
  if (inside_settled_bounds(judged, thresholds_, thresholds_.exit_factor)) {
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
