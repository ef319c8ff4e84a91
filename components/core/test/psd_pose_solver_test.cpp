#include "mvip/core/psd_pose_solver.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <stdexcept>

namespace mvip::core {
namespace {

// Arms between 2 cm and 30 cm, deliberately unequal.
rc::Gen<double> arm() {
  return rc::gen::map(rc::gen::inRange(20, 300), [](int mm) { return mm * 1e-3; });
}

rc::Gen<double> reading() {
  return rc::gen::map(rc::gen::inRange(-4000, 4000), [](int um) { return um * 1e-6; });
}

RC_GTEST_PROP(PsdPoseSolver, Eq9InvertsEq8ForUnequalArms, ()) {
  const std::array<double, 3> d{*arm(), *arm(), *arm()};
  const PsdPoseSolver solver(d);
  Vec6 pose;
  for (int i = 0; i < kDof; ++i) pose(i) = *reading();
  RC_ASSERT((solver.solve(solver.measure(pose)) - pose).cwiseAbs().maxCoeff() < 1e-12);
  RC_ASSERT((solver.measure(solver.solve(pose)) - pose).cwiseAbs().maxCoeff() < 1e-12);
}

TEST(PsdPoseSolver, MeasurementMatchesEq8RowByRow) {
  const PsdPoseSolver solver({0.1, 0.2, 0.3});
  // [dx dy dphi dz dpsi dtheta]
  const Vec6 pose = (Vec6() << 1e-3, 2e-3, 0.01, 3e-3, 0.02, 0.03).finished();
  const Vec6 p = solver.measure(pose);
  EXPECT_DOUBLE_EQ(p(0), 1e-3 - 0.1 * 0.01);   // p1y = dx - d1 dphi
  EXPECT_DOUBLE_EQ(p(1), 2e-3 - 0.2 * 0.01);   // p2y = dy - d2 dphi
  EXPECT_DOUBLE_EQ(p(2), -1e-3 - 0.3 * 0.01);  // p3y = -dx - d3 dphi
  EXPECT_DOUBLE_EQ(p(3), 3e-3 + 0.1 * 0.02);   // p1z = dz + d1 dpsi
  EXPECT_DOUBLE_EQ(p(4), 3e-3 + 0.2 * 0.03);   // p2z = dz + d2 dtheta
  EXPECT_DOUBLE_EQ(p(5), 3e-3 - 0.3 * 0.02);   // p3z = dz - d3 dpsi
}

TEST(PsdPoseSolver, SolvePoseReturnsAxisOrder) {
  const PsdPoseSolver solver({0.1, 0.12, 0.08});
  const Vec6 axes = (Vec6() << 1e-3, -2e-3, 5e-4, 0.01, -0.02, 0.03).finished();  // x y z rx ry rz
  const Pose pose = solver.solve_pose(solver.measure(axis_to_eq8_order(axes)));
  EXPECT_LT((pose.as_vector() - axes).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(PsdPoseSolver, OrderConvertersMapPaperAnglesToAxes) {
  const Vec6 eq8 = (Vec6() << 1, 2, 3, 4, 5, 6).finished();  // dx dy dphi dz dpsi dtheta
  const Vec6 axes = eq8_to_axis_order(eq8);
  EXPECT_EQ(axes, (Vec6() << 1, 2, 4, 5, 6, 3).finished());  // x y z rx=psi ry=theta rz=phi
  EXPECT_EQ(axis_to_eq8_order(axes), eq8);
}

TEST(PsdPoseSolver, NonPositiveArmIsRejectedNamingIt) {
  try {
    PsdPoseSolver({0.1, 0.0, 0.1});
    FAIL() << "accepted a zero arm";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("d2"), std::string::npos);
  }
}

}  // namespace
}  // namespace mvip::core
