#include "mvip/core/coil_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "mvip/core/actuation_matrix.hpp"

namespace mvip::core {
namespace {

constexpr double kL1 = 0.12, kL2 = 0.10;

TEST(CoilGeometry, RebuildsTheActuationMatrixOfEq1b) {
  const CoilGeometry g(kL1, kL2);
  EXPECT_LT((g.actuation_matrix_from_geometry() - actuation_matrix(kL1, kL2)).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(CoilGeometry, YokeFramesAreRightHandedWithForceAlongYAndGapAlongZ) {
  const CoilGeometry g(kL1, kL2);
  for (int m = 0; m < kCoils; ++m) {
    const Mat3& r = g.yoke_rotation(m);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-15) << "coil " << m + 1;
    EXPECT_EQ(r.col(1), g.force_direction(m));
    // z_yoke points out of the floater: along the coil's in-plane position.
    EXPECT_GT(r.col(2).dot(g.position_in_floater(m)), 0.0) << "coil " << m + 1;
  }
}

TEST(CoilGeometry, CentredPoseLeavesEveryCoilAtItsYokeOrigin) {
  const CoilGeometry g(kL1, kL2);
  for (const auto& yz : g.coil_positions_in_yokes(Pose{})) EXPECT_EQ(yz, Yz::Zero());
}

TEST(CoilGeometry, PureTranslationMovesCoilsAlongTheirYokeAxes) {
  const CoilGeometry g(kL1, kL2);
  const Vec3 t(1e-3, 2e-3, 3e-3);
  const auto yz = g.coil_positions_in_yokes(Pose{t, Vec3::Zero()});
  // Coil 1: force +x, gap +y. Coil 2: force +z, gap +y. Coil 3: force +y, gap +x.
  // Coil 5: force -x, gap -y. Coil 7: force -y, gap -x. Coil 8: force +z, gap -x.
  EXPECT_NEAR(yz[0](0), 1e-3, 1e-15);
  EXPECT_NEAR(yz[0](1), 2e-3, 1e-15);
  EXPECT_NEAR(yz[1](0), 3e-3, 1e-15);
  EXPECT_NEAR(yz[1](1), 2e-3, 1e-15);
  EXPECT_NEAR(yz[2](0), 2e-3, 1e-15);
  EXPECT_NEAR(yz[2](1), 1e-3, 1e-15);
  EXPECT_NEAR(yz[4](0), -1e-3, 1e-15);
  EXPECT_NEAR(yz[4](1), -2e-3, 1e-15);
  EXPECT_NEAR(yz[6](0), -2e-3, 1e-15);
  EXPECT_NEAR(yz[6](1), -1e-3, 1e-15);
  EXPECT_NEAR(yz[7](0), 3e-3, 1e-15);
  EXPECT_NEAR(yz[7](1), -1e-3, 1e-15);
}

TEST(CoilGeometry, SmallYawMovesHorizontalCoilsAlongTheirForce) {
  const CoilGeometry g(kL1, kL2);
  const double a = 0.01;  // rad about z
  const auto yz = g.coil_positions_in_yokes(Pose{Vec3::Zero(), Vec3(0, 0, a)});
  // Coil 1 at (0, L1) rotates to (-L1 sin a, L1 cos a): along its force (+x) by
  // -L1 sin a, which is why C_K(tau_z, coil 1) = -L1; across the gap by L1 (cos a - 1).
  EXPECT_NEAR(yz[0](0), -kL1 * std::sin(a), 1e-15);
  EXPECT_NEAR(yz[0](1), kL1 * (std::cos(a) - 1.0), 1e-15);
  // Coil 3 at (L1, 0) -> (L1 cos a, L1 sin a): force +y by +L1 sin a.
  EXPECT_NEAR(yz[2](0), kL1 * std::sin(a), 1e-15);
  EXPECT_NEAR(yz[2](1), kL1 * (std::cos(a) - 1.0), 1e-15);
}

TEST(CoilGeometry, SmallRollLiftsCoilsOnThePositiveYWall) {
  const CoilGeometry g(kL1, kL2);
  const double a = 0.002;  // rad about x
  const auto yz = g.coil_positions_in_yokes(Pose{Vec3::Zero(), Vec3(a, 0, 0)});
  // Coil 2 at (L2, L1, 0): z gains L1 sin a (its force axis), y loses L1 (1 - cos a).
  EXPECT_NEAR(yz[1](0), kL1 * std::sin(a), 1e-15);
  EXPECT_NEAR(yz[1](1), kL1 * (std::cos(a) - 1.0), 1e-15);
  // Coil 6 at (-L2, -L1, 0) goes down by L1 sin a; its gap normal is -y.
  EXPECT_NEAR(yz[5](0), -kL1 * std::sin(a), 1e-15);
  EXPECT_NEAR(yz[5](1), kL1 * (std::cos(a) - 1.0), 1e-15);
}

TEST(CoilGeometry, NonPositiveArmIsRejected) {
  EXPECT_THROW(CoilGeometry(0.0, kL2), std::invalid_argument);
  EXPECT_THROW(CoilGeometry(kL1, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace mvip::core
