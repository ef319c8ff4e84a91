#include "mvip/core/platform_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace mvip::core {
namespace {

std::array<AxisController, kDof> make_axes(const ControlConfig& c, double mass, const Mat3& j) {
  if (!(std::isfinite(mass) && mass > 0.0))
    throw std::invalid_argument("PlatformController: mass_kg must be finite and > 0");
  if (!j.allFinite() || (j.diagonal().array() <= 0.0).any())
    throw std::invalid_argument("PlatformController: inertia_kgm2 must be finite with a positive diagonal");
  const Vec6 inertia = (Vec6() << mass, mass, mass, j(0, 0), j(1, 1), j(2, 2)).finished();
  for (int i = 0; i < kDof; ++i)
    if (c.axes[static_cast<std::size_t>(i)].ka >= inertia(i))
      throw std::invalid_argument("PlatformController: axes[" + std::to_string(i) +
                                  "].ka must be < the axis' mass/inertia");
  auto ax = [&](int i) { return AxisController(c.axes[static_cast<std::size_t>(i)], c.loop_rate_hz); };
  return {ax(0), ax(1), ax(2), ax(3), ax(4), ax(5)};
}

AxisGains scaled(AxisGains g, double factor) {
  g.kp *= factor; g.ki *= factor; g.kd *= factor; g.ka *= factor;
  // Not scaled: a static torque (CoM offset under gravity on the ground,
  // 1 mm x 78 N = 0.08 N*m) must stay within the integrator's reach.
  g.integrator_limit = 0.5;
  return g;
}

}  // namespace

PlatformController::PlatformController(const ControlConfig& config, double mass_kg,
                                       const Mat3& inertia_kgm2)
    : axes_(make_axes(config, mass_kg, inertia_kgm2)) {}

Vec6 PlatformController::step(const Pose& setpoint, const Pose& measured, const Vec6& accel) {
  const Vec6 r = setpoint.as_vector(), y = measured.as_vector();
  if (!r.allFinite()) throw std::invalid_argument("PlatformController::step: setpoint is not finite");
  if (!y.allFinite()) throw std::invalid_argument("PlatformController::step: measured is not finite");
  if (!accel.allFinite()) throw std::invalid_argument("PlatformController::step: accel is not finite");
  for (int i = 0; i < kDof; ++i) loop_forces_(i) = axes_[static_cast<std::size_t>(i)].step(r(i), y(i), accel(i));
  return r_rt_ * loop_forces_;
}

void PlatformController::set_mode(ControlMode mode) {
  mode_ = mode;
  for (auto& a : axes_) a.enable_accel_compensation(mode == ControlMode::kIsolate);
}

void PlatformController::hold_integrators(bool hold) {
  for (auto& a : axes_) a.hold_integrator(hold);
}

void PlatformController::reset(const Pose& measured, const Vec6& loop_forces) {
  const Vec6 y = measured.as_vector();
  if (!y.allFinite()) throw std::invalid_argument("PlatformController::reset: measured is not finite");
  if (!loop_forces.allFinite()) throw std::invalid_argument("PlatformController::reset: loop_forces is not finite");
  for (int i = 0; i < kDof; ++i) axes_[static_cast<std::size_t>(i)].reset(y(i), loop_forces(i));
  loop_forces_ = loop_forces;
}

void PlatformController::report_saturation(const std::array<int, kDof>& sign) {
  for (std::size_t i = 0; i < axes_.size(); ++i) axes_[i].report_saturation(sign[i]);
}

void PlatformController::set_rectification(const Mat6& r_rt) {
  if (!r_rt.allFinite()) throw std::invalid_argument("PlatformController::set_rectification: r_rt is not finite");
  r_rt_ = r_rt;
}

ControlConfig default_tuned_control() {
  // tune_axis(TuningTarget{}, 8.0, 2000.0), rounded to 4 digits. Every loop is
  // the same loop normalised by its mass/inertia, so the rotational gains are
  // the translational ones scaled by J_ii / m (J's small products of inertia
  // are left to the rectification R_rt).
  AxisGains x;
  x.kp = 53.42;
  x.ki = 40.28;
  x.kd = 26.00;
  x.d_filter_hz = 1.365;
  x.ka = 4.0;
  x.wa_center_hz = 20.0;
  x.wa_xi = 2.0;
  x.integrator_limit = 5.0;
  ControlConfig c;
  c.loop_rate_hz = 2000.0;
  c.axes = {x, x, x, scaled(x, 0.060 / 8.0), scaled(x, 0.062 / 8.0), scaled(x, 0.085 / 8.0)};
  return c;
}

TrajectoryGenerator::TrajectoryGenerator(const Pose& hold_pose) { hold(hold_pose); }

void TrajectoryGenerator::hold(const Pose& pose) {
  if (!pose.as_vector().allFinite()) throw std::invalid_argument("TrajectoryGenerator::hold: pose is not finite");
  kind_ = Kind::kHold;
  base_ = pose.as_vector();
}

void TrajectoryGenerator::ramp(const Vec6& offset, double t_start_s, double duration_s) {
  if (!offset.allFinite()) throw std::invalid_argument("TrajectoryGenerator::ramp: offset is not finite");
  if (!std::isfinite(t_start_s)) throw std::invalid_argument("TrajectoryGenerator::ramp: t_start_s is not finite");
  if (!(std::isfinite(duration_s) && duration_s >= 0.0))
    throw std::invalid_argument("TrajectoryGenerator::ramp: duration_s must be finite and >= 0");
  base_ = at(t_start_s).as_vector();
  kind_ = Kind::kRamp;
  offset_ = offset;
  t0_ = t_start_s;
  duration_ = duration_s;
}

void TrajectoryGenerator::circle(double radius_m, double period_s, double t_start_s) {
  if (!(std::isfinite(radius_m) && radius_m >= 0.0))
    throw std::invalid_argument("TrajectoryGenerator::circle: radius_m must be finite and >= 0");
  if (!(std::isfinite(period_s) && period_s > 0.0))
    throw std::invalid_argument("TrajectoryGenerator::circle: period_s must be finite and > 0");
  if (!std::isfinite(t_start_s)) throw std::invalid_argument("TrajectoryGenerator::circle: t_start_s is not finite");
  // Centre one radius behind the current setpoint along -x: the circle starts
  // exactly where the setpoint is, so there is no step.
  base_ = at(t_start_s).as_vector();
  base_(kX) -= radius_m;
  kind_ = Kind::kCircle;
  radius_ = radius_m;
  period_ = period_s;
  t0_ = t_start_s;
}

Pose TrajectoryGenerator::at(double t_s) const {
  Vec6 v = base_;
  if (kind_ == Kind::kRamp) {
    const double s = duration_ > 0.0 ? std::clamp((t_s - t0_) / duration_, 0.0, 1.0) : (t_s >= t0_ ? 1.0 : 0.0);
    v += s * offset_;
  } else if (kind_ == Kind::kCircle && t_s >= t0_) {
    const double phase = 2.0 * std::numbers::pi * (t_s - t0_) / period_;
    v(kX) += radius_ * std::cos(phase);
    v(kY) += radius_ * std::sin(phase);
  } else if (kind_ == Kind::kCircle) {
    v(kX) += radius_;
  }
  return Pose::from_vector(v);
}

}  // namespace mvip::core
