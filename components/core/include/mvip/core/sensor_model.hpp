// The sensor suite as the hardware delivers it, computed from the plant's true
// state: three 2-axis PSDs (eq. 8 geometry, evaluated exactly rather than
// linearised), the floater's and the stator's 3-axis accelerometers, white
// noise, bias random walk, ADC quantisation and injectable channel faults.
// Deterministic given the seed. See docs/algorithms/plant.md.
#pragma once

#include <array>
#include <cstdint>
#include <random>

#include "mvip/core/plant_model.hpp"
#include "mvip/core/platform_config.hpp"
#include "mvip/core/types.hpp"

namespace mvip::core {

// Channel numbering follows SensorSample::valid: 0-5 PSD (eq. 8 order),
// 6-8 floater accelerometer x y z, 9-11 stator accelerometer x y z.
inline constexpr int kSensorChannels = 12;

struct SensorChannelFault {
  enum class Kind { none, frozen, extra_noise };
  Kind kind = Kind::none;
  double extra_sigma = 0.0;  // added 1-sigma white noise (m or m/s^2), extra_noise only

  static SensorChannelFault none() { return {}; }
  static SensorChannelFault frozen() { return {Kind::frozen, 0.0}; }
  static SensorChannelFault extra_noise(double sigma) { return {Kind::extra_noise, sigma}; }
};

class SensorModel {
 public:
  // Throws std::invalid_argument on non-positive resolutions, ranges or bits,
  // or negative noise levels.
  SensorModel(const PlatformConfig& config, std::uint64_t seed);

  // One sample of every channel at the plant state. Hot path: no allocation.
  SensorSample sample(const PlantState& state);

  // Throws on a channel outside 0..11 or a negative/non-finite extra_sigma.
  // A frozen channel repeats the last value it delivered.
  void set_channel_fault(int channel, const SensorChannelFault& fault);

  // Noise-free PSD spots for a relative pose: the exact geometry whose
  // linearisation is eq. 8 (light spots at (0, d1, 0), (-d2, 0, 0), (0, -d3, 0)).
  Vec6 ideal_psd(const Pose& relative) const;

  double psd_step_m() const { return psd_step_; }
  double accel_step_mps2() const { return accel_step_; }
  const Vec3& floater_bias() const { return floater_bias_; }
  const Vec3& stator_bias() const { return stator_bias_; }

 private:
  double noisy(int channel, double value, double sigma);
  double deliver(int channel, double value, double step, double range);
  void walk_biases(double dt);

  SensorConfig cfg_;
  Vec3 gravity_;
  std::array<Vec3, 3> spots_{};  // light sources in S_F
  std::array<Vec3, 3> psd_y_{};  // each PSD's in-plane "y" axis in S_B
  double psd_step_;
  double accel_step_;
  std::mt19937_64 noise_rng_;
  std::mt19937_64 fault_rng_;  // separate, so injecting a fault leaves other channels' noise unchanged
  // One distribution per engine: normal_distribution caches a pair of draws.
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  std::normal_distribution<double> fault_normal_{0.0, 1.0};
  std::array<SensorChannelFault, kSensorChannels> faults_{};
  std::array<double, kSensorChannels> last_{};
  bool have_last_ = false;
  Vec3 floater_bias_ = Vec3::Zero();
  Vec3 stator_bias_ = Vec3::Zero();
  double last_time_s_ = 0.0;
  std::uint64_t seq_ = 0;
};

}  // namespace mvip::core
