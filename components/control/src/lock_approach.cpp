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
    : fade_steps_(std::max(1L, std::lround(positive(c.fade_s, "fade_s") / positive(period_s, "period_s")))),
      weight_steps_(0) {
  const double v = positive(c.return_speed_mps, "return_speed_mps") * period_s;
  const double w = positive(c.return_rate_radps, "return_rate_radps") * period_s;
  max_step_ << v, v, v, w, w, w;
  const double tau = 1.0 / (2.0 * std::numbers::pi * positive(c.stator_highpass_hz, "stator_highpass_hz"));
  hp_pole_ = tau / (tau + period_s);
}

void LockApproach::observe_stator(const core::Vec3& reading) {
  if (!reading.allFinite()) return;  // a broken reading is skipped: the filter holds its output
  if (!hp_started_) {  // start at rest on the first reading: gravity and bias never pass
    hp_started_ = true;
    stator_in_ = reading;
  }
  stator_hp_ = hp_pole_ * (stator_hp_ + reading - stator_in_);
  stator_in_ = reading;
}

void LockApproach::on_locked() {
  weight_steps_ = 0;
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

double LockApproach::follow(bool following) {
  weight_steps_ = std::clamp(weight_steps_ + (following ? 1L : -1L), 0L, fade_steps_);
  return weight();
}

}  // namespace mvip::control
