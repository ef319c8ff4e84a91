#include "mvip/core/axis_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

namespace mvip::core {
namespace {

void require(bool ok, const std::string& field, const std::string& why) {
  if (!ok) throw std::invalid_argument("AxisGains." + field + ": " + why);
}

bool finite_nonneg(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

void zoh_discretise(const Eigen::Matrix2d& a, const Eigen::Vector2d& b, double ts,
                    Eigen::Matrix2d& ad, Eigen::Vector2d& bd) {
  // exp([[A B];[0 0]] ts) = [[Ad Bd];[0 1]] holds for singular A too (the
  // double integrator), which A^{-1}(Ad - I)B would not.
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  m.topLeftCorner<2, 2>() = a * ts;
  m.topRightCorner<2, 1>() = b * ts;
  const Eigen::Matrix3d e = m.exp();
  ad = e.topLeftCorner<2, 2>();
  bd = e.topRightCorner<2, 1>();
}

void validate_axis_gains(const AxisGains& g, double loop_rate_hz) {
  if (!(std::isfinite(loop_rate_hz) && loop_rate_hz > 0.0))
    throw std::invalid_argument("loop_rate_hz: must be finite and > 0");
  const double nyquist = 0.5 * loop_rate_hz;
  require(finite_nonneg(g.kp), "kp", "must be finite and >= 0");
  require(finite_nonneg(g.ki), "ki", "must be finite and >= 0");
  require(finite_nonneg(g.kd), "kd", "must be finite and >= 0");
  require(finite_nonneg(g.ka), "ka", "must be finite and >= 0");
  require(finite_nonneg(g.integrator_limit), "integrator_limit", "must be finite and >= 0");
  require(g.ki == 0.0 || g.integrator_limit > 0.0, "integrator_limit",
          "must be > 0 when ki > 0 (a zero clamp silently disables the integrator)");
  if (g.kd > 0.0)
    require(std::isfinite(g.d_filter_hz) && g.d_filter_hz > 0.0 && g.d_filter_hz < nyquist,
            "d_filter_hz", "must lie in (0, loop_rate/2) when kd > 0");
  if (g.ka > 0.0) {
    require(std::isfinite(g.wa_center_hz) && g.wa_center_hz > 0.0 && g.wa_center_hz < nyquist,
            "wa_center_hz", "must lie in (0, loop_rate/2) when ka > 0");
    require(std::isfinite(g.wa_xi) && g.wa_xi > 0.0, "wa_xi", "must be finite and > 0 when ka > 0");
  }
}

DiscreteAxisLaw discretise(const AxisGains& g, double loop_rate_hz) {
  validate_axis_gains(g, loop_rate_hz);
  DiscreteAxisLaw law;
  law.ts = 1.0 / loop_rate_hz;
  law.kp = g.kp;
  law.ki_ts = g.ki * law.ts;  // ZOH of K_I/s is K_I ts / (z - 1)
  law.ka = g.ka;
  if (g.kd > 0.0) {
    // ZOH of K_D N s/(s+N) is K_D N (z - 1)/(z - e^{-N ts}).
    const double n = 2.0 * std::numbers::pi * g.d_filter_hz;
    law.kd_n = g.kd * n;
    law.d_pole = std::exp(-n * law.ts);
  }
  if (g.ka > 0.0) {
    // W_A = 2 xi wn s/(s^2 + 2 xi wn s + wn^2) in controllable form:
    // x1' = x2, x2' = -wn^2 x1 - 2 xi wn x2 + a, w = 2 xi wn x2.
    const double wn = 2.0 * std::numbers::pi * g.wa_center_hz;
    Eigen::Matrix2d a;
    a << 0.0, 1.0, -wn * wn, -2.0 * g.wa_xi * wn;
    zoh_discretise(a, Eigen::Vector2d(0.0, 1.0), law.ts, law.wa_ad, law.wa_bd);
    law.wa_c << 0.0, 2.0 * g.wa_xi * wn;
  }
  return law;
}

AxisController::AxisController(const AxisGains& gains, double loop_rate_hz)
    : gains_(gains), law_(discretise(gains, loop_rate_hz)) {}

double AxisController::step(double setpoint, double measured, double accel) {
  if (!std::isfinite(setpoint)) throw std::invalid_argument("AxisController::step: setpoint is not finite");
  if (!std::isfinite(measured)) throw std::invalid_argument("AxisController::step: measured is not finite");
  if (!std::isfinite(accel)) throw std::invalid_argument("AxisController::step: accel is not finite");

  derivative_ = law_.d_pole * derivative_ + law_.kd_n * (measured - y_prev_);
  y_prev_ = measured;
  double force = integral_ - law_.kp * measured - derivative_;
  if (accel_on_ && law_.ka > 0.0) force -= law_.ka * law_.wa_c.dot(wa_state_);
  // The band-pass keeps running while compensation is off so that switching
  // it back on does not start from a stale state.
  wa_state_ = law_.wa_ad * wa_state_ + law_.wa_bd * accel;
  integrate(setpoint - measured);
  return force;
}

void AxisController::integrate(double error) {
  if (hold_) return;
  const double increment = law_.ki_ts * error;
  // Conditional integration: do not push further into a reported saturation.
  if (saturation_ * increment > 0.0) return;
  integral_ = std::clamp(integral_ + increment, -gains_.integrator_limit, gains_.integrator_limit);
}

void AxisController::reset(double measured, double output) {
  if (!std::isfinite(measured)) throw std::invalid_argument("AxisController::reset: measured is not finite");
  if (!std::isfinite(output)) throw std::invalid_argument("AxisController::reset: output is not finite");
  y_prev_ = measured;
  derivative_ = 0.0;
  wa_state_.setZero();
  saturation_ = 0;
  // u = i - K_P y at rest, so i = u + K_P y gives the requested output.
  integral_ = std::clamp(output + law_.kp * measured, -gains_.integrator_limit, gains_.integrator_limit);
}

void AxisController::report_saturation(int sign) { saturation_ = (sign > 0) - (sign < 0); }

}  // namespace mvip::core
