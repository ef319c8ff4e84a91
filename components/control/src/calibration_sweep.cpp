#include "mvip/control/calibration_sweep.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace mvip::control {
namespace {

void require(bool ok, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("SweepConfig: ") + field + " " + what);
}

}  // namespace

CalibrationSweep::CalibrationSweep(const SweepConfig& c) : config_(c) {
  require(std::isfinite(c.amplitude_m) && c.amplitude_m >= 0.0, "amplitude_m", "must be finite and >= 0");
  require(std::isfinite(c.amplitude_rad) && c.amplitude_rad >= 0.0, "amplitude_rad", "must be finite and >= 0");
  require(std::isfinite(c.f0_hz) && c.f0_hz > 0.0, "f0_hz", "must be finite and > 0");
  require(std::isfinite(c.f1_hz) && c.f1_hz >= c.f0_hz, "f1_hz", "must be finite and >= f0_hz");
  require(std::isfinite(c.half_period_s) && c.half_period_s > 0.0, "half_period_s", "must be finite and > 0");
}

double CalibrationSweep::phase(double t_s) const {
  const double f0 = config_.f0_hz, f1 = config_.f1_hz, T = config_.half_period_s;
  const double cycles = std::floor(t_s / (2.0 * T));
  const double tau = t_s - cycles * 2.0 * T;
  const double per_cycle = (f0 + f1) * T;  // integral of f over one up-down cycle
  double turns = cycles * per_cycle;
  if (tau <= T) {
    turns += f0 * tau + (f1 - f0) * tau * tau / (2.0 * T);
  } else {
    const double u = tau - T;
    turns += 0.5 * (f0 + f1) * T + f1 * u - (f1 - f0) * u * u / (2.0 * T);
  }
  return 2.0 * std::numbers::pi * turns;
}

core::Vec6 CalibrationSweep::at(double t_s) const {
  const double base = phase(t_s);
  core::Vec6 s;
  for (int i = 0; i < core::kDof; ++i) {
    const double amplitude = i < 3 ? config_.amplitude_m : config_.amplitude_rad;
    s(i) = amplitude * std::sin(base * (1.0 + 0.1 * i));
  }
  return s;
}

}  // namespace mvip::control
