#include "mvip/core/sensor_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

namespace mvip::core {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("SensorModel: " + what);
}

bool finite_positive(double v) { return std::isfinite(v) && v > 0.0; }
bool finite_non_negative(double v) { return std::isfinite(v) && v >= 0.0; }

void validate(const PlatformConfig& c) {
  const SensorConfig& s = c.sensors;
  require(finite_positive(s.psd_resolution_m), "sensors.psd_resolution_m must be > 0");
  require(finite_positive(s.psd_range_m), "sensors.psd_range_m must be > 0");
  require(finite_positive(s.accel_range_mps2), "sensors.accel_range_mps2 must be > 0");
  require(s.adc_bits >= 2 && s.adc_bits <= 30, "sensors.adc_bits must be 2..30");
  require(finite_non_negative(s.psd_noise_m), "sensors.psd_noise_m must be >= 0");
  require(finite_non_negative(s.accel_noise_mps2), "sensors.accel_noise_mps2 must be >= 0");
  require(finite_non_negative(s.accel_bias_drift_mps2_per_sqrt_s),
          "sensors.accel_bias_drift_mps2_per_sqrt_s must be >= 0");
  for (double d : c.psd_arms_m) require(finite_positive(d), "psd_arms_m must be > 0");
}

// A bipolar ADC spans [-range, +range) in 2^bits codes.
double adc_lsb(double range, int bits) { return 2.0 * range / std::ldexp(1.0, bits); }

}  // namespace

SensorModel::SensorModel(const PlatformConfig& config, std::uint64_t seed)
    : cfg_((validate(config), config.sensors)),
      gravity_(config.gravity_on ? Vec3(0.0, 0.0, -config.gravity_mps2) : Vec3::Zero()),
      // The PSD's 100 nm resolution is coarser than the 18-bit LSB over +/-8 mm
      // (61 nm), so one quantiser at the coarser step models both.
      psd_step_(std::max(cfg_.psd_resolution_m, adc_lsb(cfg_.psd_range_m, cfg_.adc_bits))),
      accel_step_(adc_lsb(cfg_.accel_range_mps2, cfg_.adc_bits)),
      noise_rng_(seed),
      fault_rng_(seed ^ 0x9e3779b97f4a7c15ULL) {
  const auto& d = config.psd_arms_m;
  spots_ = {Vec3(0.0, d[0], 0.0), Vec3(-d[1], 0.0, 0.0), Vec3(0.0, -d[2], 0.0)};
  psd_y_ = {Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitX()};
}

void SensorModel::set_channel_fault(int channel, const SensorChannelFault& fault) {
  require(channel >= 0 && channel < kSensorChannels, "set_channel_fault: channel must be 0..11");
  require(finite_non_negative(fault.extra_sigma),
          "set_channel_fault: extra_sigma must be finite and >= 0");
  faults_[channel] = fault;
}

// Each spot moves with the floater: spot = origin + R r_k; the PSD reads the
// spot's displacement from its centred position in its own (y, z) plane.
Vec6 SensorModel::ideal_psd(const Pose& relative) const {
  const Mat3 R = (Eigen::AngleAxisd(relative.angles[0], Vec3::UnitX()) *
                  Eigen::AngleAxisd(relative.angles[1], Vec3::UnitY()) *
                  Eigen::AngleAxisd(relative.angles[2], Vec3::UnitZ()))
                     .toRotationMatrix();
  Vec6 p;
  for (int k = 0; k < 3; ++k) {
    const Vec3 moved = relative.position + R * spots_[k] - spots_[k];
    p[k] = psd_y_[k].dot(moved);
    p[3 + k] = moved.z();
  }
  return p;
}

double SensorModel::noisy(int channel, double value, double sigma) {
  // Always draw, so that the noise of one channel never depends on another's faults.
  const double n = sigma * unit_normal_(noise_rng_);
  const SensorChannelFault& f = faults_[channel];
  if (f.kind == SensorChannelFault::Kind::extra_noise) {
    return value + n + f.extra_sigma * fault_normal_(fault_rng_);
  }
  return value + n;
}

double SensorModel::deliver(int channel, double value, double step, double range) {
  if (faults_[channel].kind == SensorChannelFault::Kind::frozen && have_last_) {
    return last_[channel];
  }
  const double top = std::floor(range / step);  // saturates inside the full scale
  const double code = std::clamp(std::round(value / step), -top, top);
  last_[channel] = code * step;
  return last_[channel];
}

void SensorModel::walk_biases(double dt) {
  const double s = cfg_.accel_bias_drift_mps2_per_sqrt_s * std::sqrt(dt);
  for (int i = 0; i < 3; ++i) floater_bias_[i] += s * unit_normal_(noise_rng_);
  for (int i = 0; i < 3; ++i) stator_bias_[i] += s * unit_normal_(noise_rng_);
}

SensorSample SensorModel::sample(const PlantState& state) {
  walk_biases(seq_ == 0 ? 0.0 : std::max(0.0, state.time_s - last_time_s_));
  last_time_s_ = state.time_s;
  SensorSample out;
  out.seq = seq_++;
  out.time_s = state.time_s;
  const Vec6 psd = ideal_psd(state.relative);
  for (int ch = 0; ch < kPsdChannels; ++ch) {
    out.psd[ch] = deliver(ch, noisy(ch, psd[ch], cfg_.psd_noise_m), psd_step_, cfg_.psd_range_m);
  }
  // Accelerometers read proper acceleration a - g, resolved in S_B axes.
  const Vec3 floater = state.com_acceleration_mps2 - gravity_ + floater_bias_;
  const Vec3 stator = state.stator.acceleration - gravity_ + stator_bias_;
  for (int i = 0; i < 3; ++i) {
    out.floater_accel[i] = deliver(6 + i, noisy(6 + i, floater[i], cfg_.accel_noise_mps2),
                                   accel_step_, cfg_.accel_range_mps2);
  }
  for (int i = 0; i < 3; ++i) {
    out.stator_accel[i] = deliver(9 + i, noisy(9 + i, stator[i], cfg_.accel_noise_mps2),
                                  accel_step_, cfg_.accel_range_mps2);
  }
  have_last_ = true;
  return out;
}

}  // namespace mvip::core
