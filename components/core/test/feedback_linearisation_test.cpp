#include "mvip/core/feedback_linearisation.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace mvip::core {
namespace {

CableConfig cable() {
  CableConfig c;
  c.stiffness << 20, 21, 22, 0.2, 0.21, 0.22;
  c.damping << 0.5, 0.51, 0.52, 0.005, 0.0051, 0.0052;
  return c;
}

// What the plant applies besides the coils (eq. 13 restoring, eq. 14 gravity
// along -z), written independently of the class under test.
Vec6 plant_passive_wrench(const CableConfig& c, double m, bool gravity, const Vec6& q, const Vec6& qd) {
  Vec6 f;
  for (int i = 0; i < kDof; ++i) f(i) = -c.stiffness(i) * q(i) - c.damping(i) * qd(i);
  if (gravity) f(kZ) -= m * 9.81;
  return f;
}

const Vec6 kPose = (Vec6() << 1e-3, -2e-3, 3e-3, 0.01, -0.02, 0.03).finished();
const Vec6 kVelocity = (Vec6() << 4e-3, 5e-3, -6e-3, 0.1, 0.2, -0.3).finished();
const Vec6 kVirtual = (Vec6() << 0.3, -0.2, 0.1, 0.01, -0.02, 0.005).finished();

TEST(FeedbackLinearisation, FloaterSeesTheVirtualWrenchOnTheGround) {
  const FeedbackLinearisation fl(cable(), 8.0, true, 9.81);
  const Vec6 total = fl.command_wrench(kVirtual, kPose, kVelocity) +
                     plant_passive_wrench(cable(), 8.0, true, kPose, kVelocity);
  EXPECT_LT((total - kVirtual).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(FeedbackLinearisation, FloaterSeesTheVirtualWrenchInOrbit) {
  const FeedbackLinearisation fl(cable(), 8.0, false, 9.81);
  const Vec6 total = fl.command_wrench(kVirtual, kPose, kVelocity) +
                     plant_passive_wrench(cable(), 8.0, false, kPose, kVelocity);
  EXPECT_LT((total - kVirtual).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(FeedbackLinearisation, HoversAgainstGravityWithUpwardForce) {
  const FeedbackLinearisation fl(CableConfig{}, 8.0, true, 9.81);
  const Vec6 f = fl.command_wrench(Vec6::Zero(), Vec6::Zero(), Vec6::Zero());
  EXPECT_DOUBLE_EQ(f(kZ), 8.0 * 9.81);
  EXPECT_EQ(f.norm(), f(kZ));
}

TEST(FeedbackLinearisation, BuildsFromPlatformConfig) {
  PlatformConfig c;
  c.cable = cable();
  c.gravity_on = true;
  const FeedbackLinearisation fl(c);
  EXPECT_EQ(fl.modelled_passive_wrench(kPose, kVelocity),
            plant_passive_wrench(c.cable, c.mass_kg, true, kPose, kVelocity));
}

TEST(FeedbackLinearisation, InvalidParametersAreRejected) {
  EXPECT_THROW(FeedbackLinearisation(cable(), 0.0, true, 9.81), std::invalid_argument);
  EXPECT_THROW(FeedbackLinearisation(cable(), 8.0, true, -1.0), std::invalid_argument);
  CableConfig bad = cable();
  bad.damping(kRy) = -1.0;
  EXPECT_THROW(FeedbackLinearisation(bad, 8.0, false, 9.81), std::invalid_argument);
}

}  // namespace
}  // namespace mvip::core
