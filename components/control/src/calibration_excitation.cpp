#include "mvip/control/calibration_excitation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mvip::control {
namespace {

SweepConfig unit_chirp(const ExcitationConfig& c) {
  const auto require = [](bool ok, const char* field) {
    if (!ok) throw std::invalid_argument(std::string("ExcitationConfig: ") + field + " must be finite and >= 0");
  };
  require(std::isfinite(c.accel_mps2) && c.accel_mps2 >= 0.0, "accel_mps2");
  require(std::isfinite(c.angular_accel_radps2) && c.angular_accel_radps2 >= 0.0, "angular_accel_radps2");
  SweepConfig s;
  s.amplitude_m = 1.0;
  s.amplitude_rad = 1.0;
  s.f0_hz = c.f0_hz;
  s.f1_hz = c.f1_hz;
  s.half_period_s = c.half_period_s;
  return s;  // CalibrationSweep validates the frequencies and the period
}

}  // namespace

CalibrationExcitation::CalibrationExcitation(const ExcitationConfig& c, double mass_kg, const core::Mat3& inertia_kgm2)
    : chirp_(unit_chirp(c)) {
  if (!(mass_kg > 0.0) || !(inertia_kgm2.diagonal().minCoeff() > 0.0)) {
    throw std::invalid_argument("CalibrationExcitation: mass and principal inertias must be > 0");
  }
  scale_ << mass_kg * core::Vec3::Constant(c.accel_mps2), inertia_kgm2.diagonal() * c.angular_accel_radps2;
}

core::Vec6 CalibrationExcitation::at(double t_s) const { return chirp_.at(t_s).cwiseProduct(scale_); }

}  // namespace mvip::control
