// The actuators as the hardware really is (plant side only). The flight code
// never uses this: its model is the calibrated fit in PlatformConfig::actuators.
//
// TRUTH SIDE: the coil geometry and the rigid-body transform of eq. 20 are
// re-derived here from the eq. 1b geometry facts, deliberately independent of
// the controller's coil_geometry / rigid_transform code, so that a bug in
// either one shows up in closed-loop tests against the other.
#pragma once

#include <array>

#include "mvip/core/platform_config.hpp"
#include "mvip/core/types.hpp"

namespace mvip::core {

// The eight coil forces at one pose, in S_B axes, with the lever arms about
// the floater's true centre of mass.
struct CoilWrench {
  Vec3 force = Vec3::Zero();   // N, sum of the coil forces
  Vec3 torque = Vec3::Zero();  // N*m about the CoM, S_B axes
};

class TrueForceField {
 public:
  // Throws std::invalid_argument for non-positive arms, force constant or force_scale,
  // or a negative field_variation.
  explicit TrueForceField(const PlatformConfig& config);

  // True force per ampere (N/A) of coil `coil` (0-based) at yoke-frame (y, z) (m):
  //   Q = s K (1 + s_i)(1 - a y^2 + a z^2) - s K b y^4,
  //   s = force_scale, a = 2400 * field_variation / 0.12, b = 2e7 * field_variation / 0.12,
  //   s_i = 0.015 sin(1.7 (coil + 1)).
  double force_per_ampere(int coil, double y_m, double z_m) const;

  // Coil centre in the floater frame S_F (m; origin at the geometric centre).
  const Vec3& coil_position(int coil) const { return position_[coil]; }
  // Unit force direction in S_F (y_yoke) and the outward wall normal (z_yoke).
  const Vec3& force_direction(int coil) const { return direction_[coil]; }
  const Vec3& wall_normal(int coil) const { return normal_[coil]; }

  // (y, z) of eq. 20: the coil centre's displacement from its centred position,
  // in its yoke frame, for the floater origin at `origin` (S_B) rotated by `rotation`.
  Eigen::Vector2d yoke_position(int coil, const Mat3& rotation, const Vec3& origin) const;

  // Total coil force and torque about the CoM (at com_offset in S_F): each coil
  // pushes along its rotated force direction at its moved, rotated position.
  CoilWrench wrench(const Vec8& currents_a, const Mat3& rotation, const Vec3& origin,
                    const Vec3& com_offset) const;

 private:
  double constant_;    // s K
  double quadratic_;   // a
  double quartic_;     // b
  std::array<double, kCoils> spread_{};
  std::array<Vec3, kCoils> position_{};
  std::array<Vec3, kCoils> direction_{};
  std::array<Vec3, kCoils> normal_{};
};

}  // namespace mvip::core
