// LockApproach: the stator-following weight slews between 0 (lift-off,
// LEVITATE, ISOLATE, CALIBRATE) and 1 (LOCKING) over the fade time, the LOCKING setpoint returns to the centre at the
// configured rates, and the fed-forward stator acceleration is DC-free.
#include "mvip/control/lock_approach.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace mvip::control {
namespace {

constexpr double kTs = 1.0 / 2000.0;

int steps(double seconds) { return static_cast<int>(std::lround(seconds / kTs)); }

TEST(LockApproach, StartsFreeOfTheStatorAndFadesInOverTheFadeTimeWhileLocking) {
  LockApproach a(LockApproachConfig{}, kTs);
  a.on_locked();
  EXPECT_EQ(a.weight(), 0.0) << "a lift-off starts free of the stator";
  for (int i = 0; i < steps(1.0); ++i) a.follow(true);
  EXPECT_NEAR(a.weight(), 0.5, 1e-9) << "half way through the 2 s fade";
  for (int i = 0; i < steps(1.0); ++i) a.follow(false);
  EXPECT_NEAR(a.weight(), 0.0, 1e-9) << "and out again at the same rate";
  for (int i = 0; i < 100; ++i) a.follow(false);
  EXPECT_EQ(a.weight(), 0.0);
}

TEST(LockApproach, FollowingFadesBackInAndNeverBeyondOne) {
  LockApproach a(LockApproachConfig{}, kTs);
  a.on_locked();
  for (int i = 0; i < steps(3.0); ++i) a.follow(false);
  for (int i = 0; i < steps(0.5); ++i) a.follow(true);
  EXPECT_NEAR(a.weight(), 0.25, 1e-9);
  for (int i = 0; i < steps(3.0); ++i) a.follow(true);
  EXPECT_EQ(a.weight(), 1.0);
}

TEST(LockApproach, LockingReturnsTheSetpointToTheCentreAtTheConfiguredRates) {
  LockApproach a(LockApproachConfig{}, kTs);
  core::Vec6 off;
  off << 3e-3, -0.5e-3, 0.0, 20e-3, 0.0, -1e-3;
  a.setpoint(false, core::Pose::from_vector(off));  // an ISOLATE offset
  core::Vec6 sp = core::Vec6::Zero();
  for (int i = 0; i < steps(1.0); ++i) sp = a.setpoint(true, core::Pose::from_vector(off)).as_vector();
  EXPECT_NEAR(sp(0), 2e-3, 1e-9) << "1 mm/s";
  EXPECT_NEAR(sp(1), 0.0, 1e-12) << "a short way is simply done sooner";
  EXPECT_NEAR(sp(3), 10e-3, 1e-9) << "10 mrad/s";
  EXPECT_NEAR(sp(5), 0.0, 1e-12);
  for (int i = 0; i < steps(2.5); ++i) sp = a.setpoint(true, core::Pose::from_vector(off)).as_vector();
  EXPECT_TRUE(sp.isZero(1e-12)) << sp.transpose();
  EXPECT_TRUE(a.returning());
}

TEST(LockApproach, EachStepOfTheReturnIsWithinTheRate) {
  LockApproach a(LockApproachConfig{}, kTs);
  core::Vec6 off;
  off << -4e-3, 1e-3, 2e-3, 0.0, 0.0, 0.0;
  a.setpoint(false, core::Pose::from_vector(off));
  core::Vec6 last = off;
  for (int i = 0; i < steps(5.0); ++i) {
    const core::Vec6 sp = a.setpoint(true, core::Pose::from_vector(off)).as_vector();
    ASSERT_LE((sp - last).head<3>().cwiseAbs().maxCoeff(), 1e-3 * kTs * (1 + 1e-9));
    last = sp;
  }
}

TEST(LockApproach, OutsideLockingTheModesSetpointPassesThrough) {
  LockApproach a(LockApproachConfig{}, kTs);
  core::Vec6 off = core::Vec6::Constant(1e-4);
  EXPECT_EQ(a.setpoint(false, core::Pose::from_vector(off)).as_vector(), off);
  EXPECT_FALSE(a.returning());
}

TEST(LockApproach, TheFedForwardStatorAccelerationIsFreeOfGravityAndBias) {
  LockApproach a(LockApproachConfig{}, kTs);
  a.on_locked();
  for (int i = 0; i < steps(2.0); ++i) a.follow(true);  // following fully: what passes is fed forward whole
  ASSERT_EQ(a.weight(), 1.0);
  for (int i = 0; i < steps(10.0); ++i) a.observe_stator(core::Vec3(0.02, 0.0, 9.81));
  EXPECT_LT(a.feed_forward(8.0).norm(), 1e-9);
}

TEST(LockApproach, AThreeHertzStatorAccelerationPassesAlmostWhole) {
  LockApproach a(LockApproachConfig{}, kTs);
  a.on_locked();
  for (int i = 0; i < steps(2.0); ++i) a.follow(true);
  ASSERT_EQ(a.weight(), 1.0);
  double peak = 0.0;
  for (int i = 0; i < steps(20.0); ++i) {
    const double t = i * kTs;
    a.observe_stator(core::Vec3(0.98 * std::sin(2 * std::numbers::pi * 3.0 * t), 0.0, 9.81));
    if (t > 15.0) peak = std::max(peak, std::abs(a.feed_forward(8.0)(0)));
  }
  EXPECT_NEAR(peak, 8.0 * 0.98, 8.0 * 0.98 * 0.01) << "gain within 1 % at 3 Hz";
}

TEST(LockApproach, BadConfigIsRefused) {
  for (auto bad : {&LockApproachConfig::fade_s, &LockApproachConfig::return_speed_mps,
                   &LockApproachConfig::return_rate_radps, &LockApproachConfig::stator_highpass_hz}) {
    LockApproachConfig c;
    c.*bad = 0.0;
    EXPECT_THROW(LockApproach(c, kTs), std::invalid_argument);
    c.*bad = std::nan("");
    EXPECT_THROW(LockApproach(c, kTs), std::invalid_argument);
  }
}

}  // namespace
}  // namespace mvip::control
