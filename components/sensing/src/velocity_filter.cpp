#include "mvip/sensing/velocity_filter.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace mvip::sensing {

VelocityFilter::VelocityFilter(double cutoff_hz) {
  if (!(cutoff_hz > 0.0) || !std::isfinite(cutoff_hz)) {
    throw std::invalid_argument("VelocityFilter: velocity_cutoff_hz must be > 0 and finite");
  }
  tau_s_ = 1.0 / (2.0 * std::numbers::pi * cutoff_hz);
}

const core::Vec6& VelocityFilter::update(const core::Vec6& pose, double sample_time_s) {
  if (!primed_) {
    last_pose_ = pose;
    last_time_s_ = sample_time_s;
    primed_ = true;
    return velocity_;
  }
  if (!(sample_time_s > last_time_s_)) return velocity_;  // no time passed: nothing to differentiate
  const double dt = sample_time_s - last_time_s_;
  const double alpha = dt / (tau_s_ + dt);
  velocity_ += alpha * ((pose - last_pose_) / dt - velocity_);
  last_pose_ = pose;
  last_time_s_ = sample_time_s;
  return velocity_;
}

void VelocityFilter::reset() {
  last_pose_.setZero();
  velocity_.setZero();
  last_time_s_ = 0.0;
  primed_ = false;
}

}  // namespace mvip::sensing
