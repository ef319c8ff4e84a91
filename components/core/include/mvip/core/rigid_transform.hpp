// Eq. 12: the floater frame S_F relative to the stator frame S_B.
// Convention (types.hpp): angles [psi theta phi] about x, y, z and
// R = Rx(psi) * Ry(theta) * Rz(phi); p_B = R * p_F + P_FORG.
#pragma once

#include <Eigen/Geometry>

#include "mvip/core/types.hpp"

namespace mvip::core {

using Mat4 = Eigen::Matrix4d;

// ^B_F R of eq. 12.
Mat3 rotation_from_angles(const Vec3& psi_theta_phi);

// Inverse of rotation_from_angles for |theta| < pi/2 (the platform stays
// within 0.1 rad); returns [psi theta phi].
Vec3 angles_from_rotation(const Mat3& r);

// ^{S_B}_{S_F} T of eq. 12 as a 4x4 homogeneous matrix.
Mat4 homogeneous_transform(const Pose& pose);

// Inverse of a rigid homogeneous transform, using R^T rather than a general inverse.
Mat4 inverse_rigid_transform(const Mat4& t);

// A point of S_F expressed in S_B.
inline Vec3 floater_to_stator(const Pose& pose, const Vec3& p_floater) {
  return rotation_from_angles(pose.angles) * p_floater + pose.position;
}

}  // namespace mvip::core
