#include "mvip/calibration/rotational_acceleration.hpp"

namespace mvip::calibration {

RotationalAccelerationEstimator::RotationalAccelerationEstimator(double frame_rate_hz, double cutoff_hz, int stages)
    : frame_rate_hz_(frame_rate_hz),
      filter_(low_pass_alpha(cutoff_hz, frame_rate_hz, "RotationalAccelerationEstimator"),
              low_pass_stages(stages, "RotationalAccelerationEstimator")) {}

std::optional<core::Vec3> RotationalAccelerationEstimator::update(std::uint64_t sensor_seq, const core::Vec3& rates) {
  if (!rates.allFinite()) throw std::invalid_argument("RotationalAccelerationEstimator::update: rates are not finite");
  const bool consecutive = have_last_ && sensor_seq == last_seq_ + 1;
  const core::Vec3 difference = (rates - last_rates_) * frame_rate_hz_;
  have_last_ = true;
  last_seq_ = sensor_seq;
  last_rates_ = rates;
  if (!consecutive) {
    filter_.reset();
    return std::nullopt;
  }
  return filter_.step(difference);
}

void RotationalAccelerationEstimator::reset() {
  filter_.reset();
  have_last_ = false;
  last_seq_ = 0;
  last_rates_.setZero();
}

}  // namespace mvip::calibration
