#include "mvip/core/feedback_linearisation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mvip::core {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("FeedbackLinearisation: " + what);
}

bool all_non_negative(const Vec6& v) { return v.allFinite() && (v.array() >= 0.0).all(); }

}  // namespace

FeedbackLinearisation::FeedbackLinearisation(const CableConfig& cable, double mass_kg,
                                             bool gravity_on, double gravity_mps2)
    : stiffness_(cable.stiffness), damping_(cable.damping), gravity_wrench_(Vec6::Zero()) {
  require(mass_kg > 0.0 && std::isfinite(mass_kg), "mass_kg must be > 0");
  require(gravity_mps2 >= 0.0 && std::isfinite(gravity_mps2), "gravity_mps2 must be >= 0");
  require(all_non_negative(cable.stiffness), "cable.stiffness must be >= 0");
  require(all_non_negative(cable.damping), "cable.damping must be >= 0");
  if (gravity_on) gravity_wrench_(kZ) = -mass_kg * gravity_mps2;
}

FeedbackLinearisation::FeedbackLinearisation(const PlatformConfig& c)
    : FeedbackLinearisation(c.cable, c.mass_kg, c.gravity_on, c.gravity_mps2) {}

}  // namespace mvip::core
