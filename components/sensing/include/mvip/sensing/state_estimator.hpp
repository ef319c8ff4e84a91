// SensorFrame -> StateEstimate, the sensing component's logic (DDS-free).
//
// Pose: eq. 9 on the six PSD readings (PsdPoseSolver with the platform's arms),
// reordered to [x y z rx ry rz]. Velocity: VelocityFilter on that pose.
// Accelerations: passed through. Validity per channel (bits as in
// SensorFrame::valid_mask): a channel is good when its frame bit is set AND its
// value is physically possible (finite; |psd| <= stroke + margin; |accel| below
// the ADC full scale, since a reading at full scale is clipped). With any PSD
// channel bad the pose and velocity are held at their last good values; a bad
// accelerometer channel is held at its last good value. The estimate's
// valid_mask is the frame's mask with the range-rejected bits cleared, so a
// clear PSD bit tells the consumer the pose is held.
//
// Sequence: a frame whose seq is not above the last accepted one is a repeat
// (lock-step simulation may resend) and is ignored; a jump back by more than
// restart_window is taken as a restarted source and resets the estimator.
#pragma once

#include <cstdint>

#include "mvip/bus/messages.hpp"
#include "mvip/core/platform_config.hpp"
#include "mvip/core/psd_pose_solver.hpp"
#include "mvip/sensing/velocity_filter.hpp"

namespace mvip::sensing {

// Channel bits of SensorFrame::valid_mask and StateEstimate::valid_mask.
using msg::kAllChannelBits;
using msg::kFloaterAccelBits;
using msg::kPsdBits;
using msg::kStatorAccelBits;

struct StateEstimatorConfig {
  double velocity_cutoff_hz = 100.0;  // pole of the velocity low-pass
  double psd_margin_m = 0.001;        // allowed beyond the mechanical stroke (noise, calibration)
  std::uint64_t restart_window = 2000;  // seq drop (frames, 1 s at 2 kHz) taken as a source restart
};

struct EstimatorCounters {
  std::uint64_t accepted = 0;   // frames turned into estimates
  std::uint64_t ignored = 0;    // repeated or older seq
  std::uint64_t gaps = 0;       // times seq jumped by more than one
  std::uint64_t missed = 0;     // frames those jumps skipped
  std::uint64_t restarts = 0;   // source restarts detected
  std::uint64_t pose_held = 0;  // accepted frames whose pose was held
};

class StateEstimator {
 public:
  // Throws std::invalid_argument naming the parameter on bad PSD arms, a bad
  // velocity cutoff or a negative/non-finite margin.
  explicit StateEstimator(const core::PlatformConfig& platform, const StateEstimatorConfig& config = {});

  // Hot path, no allocation. True: `out` holds the estimate of `frame`.
  // False: the frame is a repeat or older, ignored; `out` and the state untouched.
  bool update(const msg::SensorFrame& frame, msg::StateEstimate& out);

  // Bits of the channels whose values are physically possible (frame bits not consulted).
  std::uint16_t range_mask(const msg::SensorFrame& frame) const;

  const EstimatorCounters& counters() const { return counters_; }
  std::uint16_t last_valid_mask() const { return last_valid_mask_; }
  bool has_good_pose() const { return has_good_pose_; }
  double psd_limit_m(int channel) const { return psd_limit_m_[static_cast<std::size_t>(channel)]; }
  void reset();

 private:
  bool accept_seq(std::uint64_t seq);
  void hold_accelerations(const msg::SensorFrame& frame, std::uint16_t valid);

  core::PsdPoseSolver solver_;
  VelocityFilter velocity_;
  StateEstimatorConfig config_;
  std::array<double, core::kPsdChannels> psd_limit_m_{};
  double accel_limit_mps2_;
  double sample_period_s_ = 0.0;  // 1 / loop rate: frame seq k was sampled at k periods
  EstimatorCounters counters_;
  bool has_seq_ = false;
  std::uint64_t last_seq_ = 0;
  std::uint64_t out_seq_ = 0;
  bool has_good_pose_ = false;
  core::Vec6 pose_ = core::Vec6::Zero();
  core::Vec3 floater_accel_ = core::Vec3::Zero();
  core::Vec3 stator_accel_ = core::Vec3::Zero();
  std::uint16_t last_valid_mask_ = 0;
};

}  // namespace mvip::sensing
