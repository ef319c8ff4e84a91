// Six decoupled Fig. 9 loops on [x y z rx ry rz]. The output is the virtual
// wrench F_T' of eq. 17 in N and N*m: each loop's gains already carry the mass
// (or principal inertia) of its axis, so the loop forces ARE the wrench (no
// separate blockdiag(M, J) multiply). R_rt of eq. 31, when set, is applied last.
#pragma once

#include <array>

#include "mvip/core/axis_controller.hpp"
#include "mvip/core/types.hpp"

namespace mvip::core {

// LEVITATE: position loops only (start-up, ground tests with noisy accel).
// ISOLATE: acceleration compensation on as well (the operating mode).
enum class ControlMode { kLevitate, kIsolate };

class PlatformController {
 public:
  // Throws std::invalid_argument if any axis' gains are invalid or its K_A is
  // not below the axis' mass / principal inertia (eq. 28 stability limit).
  PlatformController(const ControlConfig& config, double mass_kg, const Mat3& inertia_kgm2);

  // One period. accel = measured generalised acceleration
  // [x'' y'' z'' wdot_x wdot_y wdot_z]. Non-finite input throws
  // std::invalid_argument and leaves every loop untouched. No allocation.
  Vec6 step(const Pose& setpoint, const Pose& measured, const Vec6& accel);

  void set_mode(ControlMode mode);
  ControlMode mode() const { return mode_; }
  void hold_integrators(bool hold);
  // Bumpless restart of every loop at `measured`, producing `loop_forces`.
  void reset(const Pose& measured, const Vec6& loop_forces = Vec6::Zero());
  // Per-axis saturation of the last output (+1 upper, -1 lower, 0 none),
  // expressed in loop (pre-R_rt) axes.
  void report_saturation(const std::array<int, kDof>& sign);
  // Throws std::invalid_argument (state unchanged) unless all entries finite.
  void set_rectification(const Mat6& r_rt);
  void clear_rectification() { r_rt_.setIdentity(); }
  const Mat6& rectification() const { return r_rt_; }

  const Vec6& loop_forces() const { return loop_forces_; }  // before R_rt
  const AxisController& axis(int i) const { return axes_[static_cast<std::size_t>(i)]; }

 private:
  std::array<AxisController, kDof> axes_;
  Mat6 r_rt_ = Mat6::Identity();
  Vec6 loop_forces_ = Vec6::Zero();
  ControlMode mode_ = ControlMode::kIsolate;
};

// The gains tuned for the default platform (8 kg; inertia diag 0.060, 0.062,
// 0.085 kg m^2; 2 kHz) by tune_axis(); derivation in docs/algorithms/control.md.
ControlConfig default_tuned_control();

// Setpoint generator: hold, ramp (a step is a ramp of zero duration) and the
// paper's x-y circle (section 5, 6 mm diameter). Pure function of time.
class TrajectoryGenerator {
 public:
  explicit TrajectoryGenerator(const Pose& hold = Pose{});
  void hold(const Pose& pose);
  // From the current setpoint at t_start to from + offset over duration_s.
  void ramp(const Vec6& offset, double t_start_s, double duration_s);
  // Counter-clockwise circle in x-y through the setpoint at t_start (its centre
  // is one radius along -x from there), so it starts without a step.
  void circle(double radius_m, double period_s, double t_start_s);
  Pose at(double t_s) const;

 private:
  enum class Kind { kHold, kRamp, kCircle };
  Kind kind_ = Kind::kHold;
  Vec6 base_ = Vec6::Zero();
  Vec6 offset_ = Vec6::Zero();
  double t0_ = 0.0, duration_ = 0.0, radius_ = 0.0, period_ = 1.0;
};

}  // namespace mvip::core
