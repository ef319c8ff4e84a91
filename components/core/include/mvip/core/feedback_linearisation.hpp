// Eq. 17, corrected: cancel the cable and gravity forces the plant really
// applies, so that the floater sees the virtual wrench F_T' of eq. 18.
//
// Plant (eq. 13 with the restoring sign, eq. 14 with gravity along -z of S_B):
//   M a = F_C + F_d + F_g,  F_d = -K_u q - D_u q_dot,  F_g = [0 0 -m g 0 0 0]
// so the command is F_C = F_T' - F_d - F_g = F_T' + K_u q + D_u q_dot + [0 0 m g 0 0 0].
// The paper's eq. 17 (F_T' = F_T - K q - D q_dot - G with Gr = +mg in eq. 14)
// double-counts gravity's sign and flips the cable's; see
// docs/algorithms/geometry-and-actuators.md.
#pragma once

#include "mvip/core/platform_config.hpp"
#include "mvip/core/types.hpp"

namespace mvip::core {

class FeedbackLinearisation {
 public:
  // Throws std::invalid_argument (naming the parameter) for mass <= 0,
  // gravity < 0 or negative cable stiffness/damping.
  FeedbackLinearisation(const CableConfig& cable, double mass_kg, bool gravity_on,
                        double gravity_mps2);
  explicit FeedbackLinearisation(const PlatformConfig& config);

  // Wrench F_C to command so that the floater sees virtual_wrench.
  // pose: [x y z rx ry rz] of S_F relative to S_B, m / rad.
  // velocity: its time derivative (Euler-angle rates, as in eq. 13), m/s / rad/s.
  Vec6 command_wrench(const Vec6& virtual_wrench, const Vec6& pose, const Vec6& velocity) const {
    return virtual_wrench - modelled_passive_wrench(pose, velocity);
  }

  // F_d + F_g as the controller believes the plant applies it.
  Vec6 modelled_passive_wrench(const Vec6& pose, const Vec6& velocity) const {
    return gravity_wrench_ - (stiffness_.array() * pose.array()).matrix() -
           (damping_.array() * velocity.array()).matrix();
  }

 private:
  Vec6 stiffness_;
  Vec6 damping_;
  Vec6 gravity_wrench_;  // [0 0 -m g 0 0 0] or zero in orbit
};

}  // namespace mvip::core
