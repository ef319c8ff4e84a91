// Angular acceleration from the estimate's rotational velocity (the three
// floater accelerometers measure only translation). Backward difference of
// consecutive frames, (w_k - w_{k-1}) / T with T the nominal frame period
// (frames are equally spaced in sample time; stamps carry bus jitter), then
// the LowPass. The difference is the MEAN acceleration over the
// interval k-1 -> k, i.e. the one the command of frame k-1 caused (the
// currents are held over that interval). The velocity is sensing's Euler-rate
// estimate; within the calibration envelope (<= 20 mrad) Euler rates equal
// body rates to first order.
#pragma once

#include <cstdint>
#include <optional>

#include "mvip/calibration/low_pass.hpp"
#include "mvip/core/types.hpp"

namespace mvip::calibration {

class RotationalAccelerationEstimator {
 public:
  // Throws std::invalid_argument unless 0 < cutoff_hz < frame_rate_hz / 2 and
  // 1 <= stages <= kMaxLowPassStages.
  RotationalAccelerationEstimator(double frame_rate_hz, double cutoff_hz, int stages = 1);

  // The filtered angular acceleration (rad/s^2) once two consecutive frames
  // (sensor_seq + 1) are seen; nullopt for the first frame and after a gap,
  // which also restarts the filter from zero. Throws std::invalid_argument on
  // non-finite rates, leaving the state intact.
  std::optional<core::Vec3> update(std::uint64_t sensor_seq, const core::Vec3& rates);

  // Zero the filter but keep the last frame: the next consecutive frame gives
  // the first output of a fresh filter (so other channels can restart with it).
  void restart_filter() { filter_.reset(); }
  void reset();

 private:
  double frame_rate_hz_;
  LowPass<3> filter_;
  bool have_last_ = false;
  std::uint64_t last_seq_ = 0;
  core::Vec3 last_rates_ = core::Vec3::Zero();
};

}  // namespace mvip::calibration
