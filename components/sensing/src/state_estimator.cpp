#include "mvip/sensing/state_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mvip::sensing {
namespace {

bool within(double value, double limit) { return std::isfinite(value) && std::abs(value) <= limit; }

// Accelerometer full scale: a reading at (or beyond) it is a clipped ADC code.
bool below_full_scale(double value, double full_scale) { return std::isfinite(value) && std::abs(value) < full_scale; }

}  // namespace

StateEstimator::StateEstimator(const core::PlatformConfig& platform, const StateEstimatorConfig& config)
    : solver_(platform.psd_arms_m), velocity_(config.velocity_cutoff_hz), config_(config),
      accel_limit_mps2_(platform.sensors.accel_range_mps2) {
  if (!(platform.control.loop_rate_hz > 0.0) || !std::isfinite(platform.control.loop_rate_hz)) {
    throw std::invalid_argument("StateEstimator: control.loop_rate_hz must be > 0 and finite");
  }
  sample_period_s_ = 1.0 / platform.control.loop_rate_hz;
  if (!(config.psd_margin_m >= 0.0) || !std::isfinite(config.psd_margin_m)) {
    throw std::invalid_argument("StateEstimator: psd_margin_m must be >= 0 and finite");
  }
  if (!(accel_limit_mps2_ > 0.0) || !std::isfinite(accel_limit_mps2_)) {
    throw std::invalid_argument("StateEstimator: sensors.accel_range_mps2 must be > 0 and finite");
  }
  // The floater's displacement field is affine and bounded by the stroke at the
  // walls, so a spot between the walls cannot move further than the largest
  // in-plane stroke (y channels) or the vertical stroke (z channels). The ADC
  // full scale bounds it too.
  const auto& s = platform.limits.stroke_m;
  const double in_plane = std::max(s.x(), s.y()) + config.psd_margin_m;
  const double vertical = s.z() + config.psd_margin_m;
  for (int c = 0; c < core::kPsdChannels; ++c) {
    psd_limit_m_[static_cast<std::size_t>(c)] = std::min(c < 3 ? in_plane : vertical, platform.sensors.psd_range_m);
  }
}

std::uint16_t StateEstimator::range_mask(const msg::SensorFrame& f) const {
  std::uint16_t mask = 0;
  for (int c = 0; c < core::kPsdChannels; ++c) {
    if (within(f.psd(c), psd_limit_m_[static_cast<std::size_t>(c)])) mask |= static_cast<std::uint16_t>(1u << c);
  }
  for (int a = 0; a < 3; ++a) {
    if (below_full_scale(f.floater_accel(a), accel_limit_mps2_)) mask |= static_cast<std::uint16_t>(1u << (6 + a));
    if (below_full_scale(f.stator_accel(a), accel_limit_mps2_)) mask |= static_cast<std::uint16_t>(1u << (9 + a));
  }
  return mask;
}

bool StateEstimator::accept_seq(std::uint64_t seq) {
  if (has_seq_ && seq <= last_seq_) {
    if (last_seq_ - seq <= config_.restart_window) {
      ++counters_.ignored;
      return false;
    }
    const auto kept = counters_;
    reset();
    counters_ = kept;
    ++counters_.restarts;
  } else if (has_seq_ && seq > last_seq_ + 1) {
    ++counters_.gaps;
    counters_.missed += seq - last_seq_ - 1;
  }
  has_seq_ = true;
  last_seq_ = seq;
  return true;
}

void StateEstimator::hold_accelerations(const msg::SensorFrame& f, std::uint16_t valid) {
  for (int a = 0; a < 3; ++a) {
    if (valid & (1u << (6 + a))) floater_accel_(a) = f.floater_accel(a);
    if (valid & (1u << (9 + a))) stator_accel_(a) = f.stator_accel(a);
  }
}

bool StateEstimator::update(const msg::SensorFrame& frame, msg::StateEstimate& out) {
  if (!accept_seq(frame.seq)) return false;
  const std::uint16_t valid = frame.valid_mask & range_mask(frame);
  if ((valid & kPsdBits) == kPsdBits) {
    pose_ = solver_.solve_pose(frame.psd).as_vector();
    // The sample clock is the frame count: the sensors sample every period
    // whatever the stamps say (in lock-step they are wall time at the
    // machine's speed, and in real time they carry the bus's jitter).
    velocity_.update(pose_, static_cast<double>(frame.seq) * sample_period_s_);
    has_good_pose_ = true;
  } else {
    ++counters_.pose_held;  // pose_ and the velocity filter keep their last good values
  }
  hold_accelerations(frame, valid);
  ++counters_.accepted;
  last_valid_mask_ = valid;

  out.seq = ++out_seq_;
  out.stamp_ns = frame.stamp_ns;
  out.sensor_seq = frame.seq;
  out.pose = pose_;
  out.velocity = velocity_.velocity();
  out.floater_accel = floater_accel_;
  out.stator_accel = stator_accel_;
  out.valid_mask = valid;
  return true;
}

void StateEstimator::reset() {
  velocity_.reset();
  counters_ = {};
  has_seq_ = false;
  last_seq_ = 0;
  has_good_pose_ = false;
  pose_.setZero();
  floater_accel_.setZero();
  stator_accel_.setZero();
  last_valid_mask_ = 0;
}

}  // namespace mvip::sensing
