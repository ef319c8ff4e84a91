// Test helpers: a synthetic closed loop with a known coupling matrix. Six
// decoupled PD loops plus multi-sine excitation (distinct frequencies per
// axis, so the six commanded wrench channels are not collinear) drive a
// double-integrator floater whose actuators produce R_cp * F_C; it answers
// like the real chain: command of frame k -> estimate of frame k+1 with the
// proper acceleration and the velocity the command caused.
#pragma once

#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include "mvip/calibration/calibration_run.hpp"

namespace mvip::calibration::test {

inline core::PlatformConfig platform() {
  core::PlatformConfig p;
  p.cable.stiffness << 20.0, 20.0, 20.0, 0.2, 0.2, 0.2;  // stiff enough that ignoring it would show
  p.cable.damping << 0.1, 0.1, 0.1, 0.001, 0.001, 0.001;
  return p;
}

// A few % cross-coupling (the CoM offset of a mounted payload couples forces into torques).
inline core::Mat6 true_coupling() {
  core::Mat6 r = core::Mat6::Identity();
  r(0, 1) = 0.03;  r(1, 0) = -0.02;  r(2, 2) = 0.95;
  r(3, 1) = 0.004; r(4, 0) = -0.005; r(5, 3) = 0.04; r(0, 5) = 0.05;
  return r;
}

inline CalibrationConfig fast_config() {
  CalibrationConfig c;
  c.estimator.window = 500;
  c.min_updates = 40000;  // 20 s: a few cycles of the slowest excitation line
  c.max_relative_change = 2e-3;
  return c;
}

inline msg::ModeState mode_state(msg::Mode mode, std::uint64_t stamp_ns = 1'000'000'000ull) {
  static std::uint64_t seq = 0;  // as the mode manager numbers its samples: consumers refuse repeats
  msg::ModeState s;
  s.epoch = 1;
  s.seq = ++seq;
  s.stamp_ns = stamp_ns;
  s.mode = mode;
  s.coil_health_mask = 0xFF;
  return s;
}

class SyntheticLoop {
 public:
  explicit SyntheticLoop(const core::Mat6& coupling, const core::PlatformConfig& p = platform())
      : coupling_(coupling), p_(p), dt_(1.0 / p.control.loop_rate_hz) {
    inertia_.setZero();
    inertia_.topLeftCorner<3, 3>() = p.mass_kg * core::Mat3::Identity();
    inertia_.bottomRightCorner<3, 3>() = p.inertia_kgm2;
    for (int i = 0; i < 6; ++i) {
      const double m = inertia_(i, i);
      kp_(i) = m * std::pow(2 * std::numbers::pi * 3.0, 2);  // 3 Hz loops
      kd_(i) = m * 2 * 0.7 * 2 * std::numbers::pi * 3.0;
    }
  }

  // The estimate of the current frame (seq = frame), with the sample's stamp.
  msg::StateEstimate estimate() const {
    msg::StateEstimate e;
    e.seq = e.sensor_seq = frame_;
    e.stamp_ns = 2'000'000'000ull + frame_ * 500'000ull;
    e.pose = q_;
    e.velocity = v_;
    e.floater_accel = proper_.head<3>() + noise_;
    e.valid_mask = msg::kAllChannelBits;
    return e;
  }

  // Control's answer to the current frame: PD + excitation, a CALIBRATE command.
  msg::WrenchCommand command() const {
    const double t = frame_ * dt_;
    core::Vec6 excitation;
    for (int i = 0; i < 6; ++i) excitation(i) = 0.1 * inertia_(i, i) * std::sin(2 * std::numbers::pi * (0.7 + 0.37 * i) * t + i);
    msg::WrenchCommand c;
    c.seq = frame_ + 1;
    c.wrench = -(kp_.array() * q_.array() + kd_.array() * v_.array()).matrix() + excitation;
    c.pose = q_;
    c.mode = msg::Mode::kCalibrate;
    c.sensor_seq = frame_;
    return c;
  }

  // Hold the command's wrench over one frame (actuators give R_cp F_C, the
  // cable acts as modelled) and advance to the next frame.
  void apply(const msg::WrenchCommand& c) {
    const core::Vec6 cable = -p_.cable.stiffness.cwiseProduct(q_) - p_.cable.damping.cwiseProduct(v_);
    const core::Vec6 accel = inertia_.inverse() * (coupling_ * c.wrench + cable);
    q_ += v_ * dt_ + 0.5 * accel * dt_ * dt_;
    v_ += accel * dt_;
    const core::Vec6 cable_after = -p_.cable.stiffness.cwiseProduct(q_) - p_.cable.damping.cwiseProduct(v_);
    proper_ = inertia_.inverse() * (coupling_ * c.wrench + cable_after);  // what the accelerometer reads at the new frame
    for (int i = 0; i < 3; ++i) noise_(i) = accel_noise_ * normal_(rng_);
    ++frame_;
  }

  void set_accel_noise(double sigma_mps2) { accel_noise_ = sigma_mps2; }

  std::uint64_t frame() const { return frame_; }

 private:
  core::Mat6 coupling_;
  core::PlatformConfig p_;
  double dt_;
  core::Mat6 inertia_;
  core::Vec6 kp_, kd_;
  core::Vec6 q_ = core::Vec6::Zero(), v_ = core::Vec6::Zero(), proper_ = core::Vec6::Zero();
  std::uint64_t frame_ = 1;
  double accel_noise_ = 0.0;
  core::Vec3 noise_ = core::Vec3::Zero();
  std::mt19937_64 rng_{7};
  std::normal_distribution<double> normal_;
};

// Runs the loop through `run` for at most `frames`; the first outcome, if any.
inline std::optional<RunOutcome> drive(CalibrationRun& run, SyntheticLoop& loop, std::uint64_t frames) {
  for (std::uint64_t i = 0; i < frames; ++i) {
    if (auto out = run.on_estimate(loop.estimate())) return out;
    const auto c = loop.command();
    run.on_command(c);
    loop.apply(c);
  }
  return std::nullopt;
}

}  // namespace mvip::calibration::test
