#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "mvip/core/stator_excitation.hpp"

namespace mvip::core {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("multi-tone excitation: " + what);
}

}  // namespace

MultiToneExcitation::MultiToneExcitation(Axis axis, double max_displacement_m, double max_accel_mps2,
                                         std::vector<double> frequencies_hz)
    : axis_(axis), max_displacement_(max_displacement_m), max_accel_(max_accel_mps2),
      frequency_(std::move(frequencies_hz)) {
  require(axis == kX || axis == kY || axis == kZ, "axis must be x, y or z (translations only)");
  require(std::isfinite(max_displacement_m) && max_displacement_m > 0.0, "max_displacement_m must be finite and > 0");
  require(std::isfinite(max_accel_mps2) && max_accel_mps2 > 0.0, "max_accel_mps2 must be finite and > 0");
  require(!frequency_.empty() && frequency_.size() <= kMaxTones, "needs 1 to 64 frequencies");
  const auto n = static_cast<double>(frequency_.size());
  for (std::size_t k = 0; k < frequency_.size(); ++k) {
    const double f = frequency_[k];
    require(std::isfinite(f) && f > 0.0, "frequency " + std::to_string(k + 1) + " must be finite and > 0");
    const double w = kTwoPi * f;
    omega_.push_back(w);
    const double kk = static_cast<double>(k);
    phase_.push_back(-std::numbers::pi * kk * (kk - 1.0) / n);  // Schroeder: low crest factor
    amplitude_.push_back(std::min(max_accel_mps2, max_displacement_m * w * w / n));
  }
  for (std::size_t k = 0; k < omega_.size(); ++k) {
    position_at_zero_ -= amplitude_[k] * std::sin(phase_[k]) / (omega_[k] * omega_[k]);
  }
}

StatorMotion MultiToneExcitation::motion(double t) const {
  double x = -position_at_zero_, v = 0.0, a = 0.0;
  for (std::size_t k = 0; k < omega_.size(); ++k) {
    const double w = omega_[k];
    const double s = std::sin(w * t + phase_[k]);
    const double c = std::cos(w * t + phase_[k]);
    a += amplitude_[k] * s;
    v -= amplitude_[k] * c / w;
    x -= amplitude_[k] * s / (w * w);
  }
  StatorMotion m;
  m.position[axis_] = x;
  m.velocity[axis_] = v;
  m.acceleration[axis_] = a;
  return m;
}

std::string MultiToneExcitation::describe() const {
  std::ostringstream o;
  o << "tones:" << "xyz"[axis_] << ':' << max_displacement_ << ':' << max_accel_ << ':';
  for (std::size_t k = 0; k < frequency_.size(); ++k) o << (k ? "," : "") << frequency_[k];
  return o.str();
}

}  // namespace mvip::core
