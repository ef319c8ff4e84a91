#include "mvip/core/rigid_transform.hpp"

#include <algorithm>
#include <cmath>

namespace mvip::core {

Mat3 rotation_from_angles(const Vec3& a) {
  const Eigen::AngleAxisd rx(a(0), Vec3::UnitX());
  const Eigen::AngleAxisd ry(a(1), Vec3::UnitY());
  const Eigen::AngleAxisd rz(a(2), Vec3::UnitZ());
  return (rx * ry * rz).toRotationMatrix();
}

Vec3 angles_from_rotation(const Mat3& r) {
  // From eq. 12: r02 = s(theta), r12 = -s(psi)c(theta), r22 = c(psi)c(theta),
  // r01 = -c(theta)s(phi), r00 = c(theta)c(phi).
  const double theta = std::asin(std::clamp(r(0, 2), -1.0, 1.0));
  const double psi = std::atan2(-r(1, 2), r(2, 2));
  const double phi = std::atan2(-r(0, 1), r(0, 0));
  return Vec3(psi, theta, phi);
}

Mat4 homogeneous_transform(const Pose& pose) {
  Mat4 t = Mat4::Identity();
  t.topLeftCorner<3, 3>() = rotation_from_angles(pose.angles);
  t.topRightCorner<3, 1>() = pose.position;
  return t;
}

Mat4 inverse_rigid_transform(const Mat4& t) {
  Mat4 inv = Mat4::Identity();
  const Mat3 rt = t.topLeftCorner<3, 3>().transpose();
  inv.topLeftCorner<3, 3>() = rt;
  inv.topRightCorner<3, 1>() = -rt * t.topRightCorner<3, 1>();
  return inv;
}

}  // namespace mvip::core
