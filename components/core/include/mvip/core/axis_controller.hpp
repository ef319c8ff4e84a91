// One decoupled axis of the Fig. 9 control law: I-PD with a filtered
// derivative (eq. 29) plus band-pass acceleration compensation (eq. 27),
// discretised with a zero-order hold at the loop rate. The recursions are
// derived in docs/algorithms/control.md.
#pragma once

#include <Eigen/Core>

#include "mvip/core/platform_config.hpp"

namespace mvip::core {

// ZOH equivalent of x' = A x + B u over one period ts: x+ = Ad x + Bd u.
void zoh_discretise(const Eigen::Matrix2d& a, const Eigen::Vector2d& b, double ts,
                    Eigen::Matrix2d& ad, Eigen::Vector2d& bd);

// The discrete coefficients of one axis; shared by AxisController (which runs
// them) and LoopAnalysis (which evaluates their transfer functions), so the
// analysis is of the code that flies, not of a re-derivation.
struct DiscreteAxisLaw {
  double ts = 0.0;          // s
  double kp = 0.0;          // N/m
  double ki_ts = 0.0;       // integrator increment per unit error, N/m
  double kd_n = 0.0;        // derivative jump per unit position step, N/m
  double d_pole = 0.0;      // exp(-N ts)
  double ka = 0.0;          // kg
  Eigen::Matrix2d wa_ad = Eigen::Matrix2d::Zero();  // band-pass W_A state update
  Eigen::Vector2d wa_bd = Eigen::Vector2d::Zero();
  Eigen::RowVector2d wa_c = Eigen::RowVector2d::Zero();
};

// Throws std::invalid_argument naming the offending field of AxisGains.
void validate_axis_gains(const AxisGains& g, double loop_rate_hz);
DiscreteAxisLaw discretise(const AxisGains& g, double loop_rate_hz);

class AxisController {
 public:
  AxisController(const AxisGains& gains, double loop_rate_hz);

  // One control period: setpoint r, measured position y, measured floater
  // acceleration a -> virtual force (before linearisation). The caller applies
  // the result one period later (Fig. 9's e^{-Ts}). Non-finite input throws
  // std::invalid_argument and leaves the state untouched.
  double step(double setpoint, double measured, double accel);

  // Bumpless start: the next step() with this measurement (and setpoint equal
  // to it) outputs `output` with no derivative kick; filters start at rest.
  void reset(double measured = 0.0, double output = 0.0);

  // Saturation seen by the caller after the last step (+1 upper, -1 lower,
  // 0 none). While saturated, the integral is not wound further that way.
  void report_saturation(int sign);
  void hold_integrator(bool hold) { hold_ = hold; }
  void enable_accel_compensation(bool on) { accel_on_ = on; }
  bool accel_compensation_enabled() const { return accel_on_; }

  double integral() const { return integral_; }
  const AxisGains& gains() const { return gains_; }
  const DiscreteAxisLaw& law() const { return law_; }

 private:
  void integrate(double error);

  AxisGains gains_;
  DiscreteAxisLaw law_;
  double integral_ = 0.0;    // i[k], N
  double derivative_ = 0.0;  // d[k-1], N
  double y_prev_ = 0.0;
  Eigen::Vector2d wa_state_ = Eigen::Vector2d::Zero();
  int saturation_ = 0;
  bool hold_ = false;
  bool accel_on_ = true;
};

}  // namespace mvip::core
