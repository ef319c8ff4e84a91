#include "mvip/core/rigid_transform.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

namespace mvip::core {
namespace {

rc::Gen<double> angle() {  // +/- 1.5 rad: well inside |theta| < pi/2
  return rc::gen::map(rc::gen::inRange(-1500000, 1500000), [](int u) { return u * 1e-6; });
}

RC_GTEST_PROP(RigidTransform, AnglesRoundTripThroughTheRotation, ()) {
  const Vec3 a(*angle(), *angle(), *angle());
  RC_ASSERT((angles_from_rotation(rotation_from_angles(a)) - a).cwiseAbs().maxCoeff() < 1e-12);
}

TEST(RigidTransform, RotationMatchesEq12Entries) {
  const double psi = 0.3, theta = -0.2, phi = 0.7;
  const Mat3 r = rotation_from_angles(Vec3(psi, theta, phi));
  const double cs = std::cos(psi), ss = std::sin(psi), ct = std::cos(theta), st = std::sin(theta),
               cp = std::cos(phi), sp = std::sin(phi);
  Mat3 eq12;
  eq12 << ct * cp, -ct * sp, st,
          ss * st * cp + cs * sp, -ss * st * sp + cs * cp, -ss * ct,
          -cs * st * cp + ss * sp, cs * st * sp + ss * cp, cs * ct;
  EXPECT_LT((r - eq12).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(RigidTransform, HomogeneousTransformMapsFloaterPointsAndInverts) {
  const Pose pose{Vec3(1e-3, -2e-3, 3e-3), Vec3(0.05, -0.02, 0.08)};
  const Mat4 t = homogeneous_transform(pose);
  const Vec3 p(0.12, 0.1, 0.0);
  EXPECT_LT(((t * p.homogeneous()).head<3>() - floater_to_stator(pose, p)).norm(), 1e-15);
  EXPECT_LT((inverse_rigid_transform(t) * t - Mat4::Identity()).cwiseAbs().maxCoeff(), 1e-15);
}

}  // namespace
}  // namespace mvip::core
