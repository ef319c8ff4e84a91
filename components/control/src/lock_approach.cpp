#include "mvip/control/lock_approach.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace mvip::control {
namespace {

double positive(double v, const char* name) {
  if (!(std::isfinite(v) && v > 0.0)) throw std::invalid_argument(std::string("LockApproachConfig: ") + name + " must be finite and > 0");
  return v;
}

}  // namespace

LockApproach::LockApproach(const LockApproachConfig& c, double period_s)
    : fade_in_steps_(std::max(1L, std::lround(positive(c.fade_s, "fade_s") / positive(period_s, "period_s")))),
      fade_out_steps_(std::max(1L, std::lround(positive(c.lift_off_fade_s, "lift_off_fade_s") / period_s))),
      progress_ticks_(fade_in_steps_ * fade_out_steps_) {
  const double v = positive(c.return_speed_mps, "return_speed_mps") * period_s;
  const double w = positive(c.return_rate_radps, "return_rate_radps") * period_s;
  max_step_ << v, v, v, w, w, w;
  const double tau = 1.0 / (2.0 * std::numbers::pi * positive(c.stator_highpass_hz, "stator_highpass_hz"));
  hp_pole_ = tau / (tau + period_s);
  period_s_ = period_s;
  constexpr double kVelocityLeakHz = 0.1;  // far below the 3 Hz worst case: the integral is its velocity within 0.1 %
  velocity_pole_ = std::exp(-2.0 * std::numbers::pi * kVelocityLeakHz * period_s);
  peak_decay_ = std::exp(-period_s / positive(c.stator_velocity_window_s, "stator_velocity_window_s"));
  follow_above_mps_ = positive(c.lift_off_follow_above_mps, "lift_off_follow_above_mps");
}

void LockApproach::observe_stator(const core::Vec3& reading) {
  if (!reading.allFinite()) return;  // a broken reading is skipped: the filter holds its output
  if (!hp_started_) {  // start at rest on the first reading: gravity and bias never pass
    hp_started_ = true;
    stator_in_ = reading;
  }
  stator_hp_ = hp_pole_ * (stator_hp_ + reading - stator_in_);
  stator_in_ = reading;
  stator_velocity_ = velocity_pole_ * stator_velocity_ + period_s_ * stator_hp_;
  speed_peak_ = std::max(stator_velocity_.cwiseAbs().maxCoeff(), peak_decay_ * speed_peak_);
}

void LockApproach::on_locked() {
  progress_ticks_ = speed_peak_ > follow_above_mps_ ? fade_in_steps_ * fade_out_steps_ : 0;
  returning_ = false;
  last_.setZero();
}

core::Pose LockApproach::setpoint(bool locking, const core::Pose& setpoint) {
  if (!locking) {
    returning_ = false;
    last_ = setpoint.as_vector();
    return setpoint;
  }
  returning_ = true;  // from last_, the setpoint flown until now
  const core::Vec6 step = (-last_).cwiseMax(-max_step_).cwiseMin(max_step_);
  last_ += step;
  return core::Pose::from_vector(last_);
}

double LockApproach::follow(bool locking) {
  const long span = fade_in_steps_ * fade_out_steps_;
  progress_ticks_ = std::clamp(progress_ticks_ + (locking ? fade_out_steps_ : -fade_in_steps_), 0L, span);
  return weight();
}

double LockApproach::weight() const {
  const long span = fade_in_steps_ * fade_out_steps_;
  if (progress_ticks_ <= 0) return 0.0;
  if (progress_ticks_ >= span) return 1.0;
  const double progress = static_cast<double>(progress_ticks_) / static_cast<double>(span);
  return 0.5 - 0.5 * std::cos(std::numbers::pi * progress);
}

}  // namespace mvip::control
