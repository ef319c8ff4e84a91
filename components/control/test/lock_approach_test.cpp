// LockApproach: a lift-off from a moving stator (> 2 mm/s) starts following
// it (weight 1), from a quiet one free of it, and fades the following out
// over the lift-off fade (3 s) in every mode but LOCKING; LOCKING
// fades it back in over 2 s; the weight is a raised cosine of the progress.
// The LOCKING setpoint returns to the centre at the configured rates, and the
// fed-forward stator acceleration is DC-free.
#include "mvip/control/lock_approach.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace mvip::control {
namespace {

constexpr double kTs = 1.0 / 2000.0;

int steps(double seconds) { return static_cast<int>(std::lround(seconds / kTs)); }

double raised_cosine(double progress) { return 0.5 - 0.5 * std::cos(std::numbers::pi * progress); }

// `seconds` of a stator shaken along x at 3 Hz with `accel` m/s^2 amplitude
// (worst case 0.98: 52 mm/s), as the clamped floater sees it, then clamped.
void clamped_on_a_shaken_stator(LockApproach& a, double accel, double seconds = 3.0) {
  for (int i = 0; i < steps(seconds); ++i) {
    a.observe_stator(core::Vec3(accel * std::sin(2 * std::numbers::pi * 3.0 * i * kTs), 0.0, 0.0));
    a.on_locked();
  }
}

TEST(LockApproach, ALiftOffFromAShakenStatorStartsFollowingItAndFadesOutOverTheLiftOffFade) {
  LockApproach a(LockApproachConfig{}, kTs);
  clamped_on_a_shaken_stator(a, 0.98);
  EXPECT_GT(a.stator_speed_peak(), 0.045) << "about 52 mm/s";
  EXPECT_EQ(a.weight(), 1.0) << "released moving with the stator, as the clamps held it";
  for (int i = 0; i < steps(0.75); ++i) a.follow(false);
  EXPECT_NEAR(a.weight(), raised_cosine(0.75), 1e-9) << "a quarter of the 3 s fade";
  for (int i = 0; i < steps(0.75); ++i) a.follow(false);
  EXPECT_NEAR(a.weight(), 0.5, 1e-9) << "half way";
  for (int i = 0; i < steps(1.5); ++i) a.follow(false);
  EXPECT_EQ(a.weight(), 0.0) << "free of the stator after 3 s";
  for (int i = 0; i < 100; ++i) a.follow(false);
  EXPECT_EQ(a.weight(), 0.0);
}

TEST(LockApproach, ALiftOffFromAQuietStatorStartsFreeOfIt) {
  // 0.02 m/s^2 at 3 Hz is 1.1 mm/s, below the 2 mm/s worth following: the
  // release costs ~0.3 mm, and following would feed accelerometer noise forward.
  LockApproach a(LockApproachConfig{}, kTs);
  clamped_on_a_shaken_stator(a, 0.02);
  EXPECT_LT(a.stator_speed_peak(), 2e-3);
  EXPECT_EQ(a.weight(), 0.0);
  clamped_on_a_shaken_stator(a, 0.1);  // 5.3 mm/s
  EXPECT_EQ(a.weight(), 1.0);
  clamped_on_a_shaken_stator(a, 0.0, 10.0);  // the shake stopped: the peak decays over its 1 s window
  EXPECT_EQ(a.weight(), 0.0);
}

TEST(LockApproach, TheWeightMovesSmoothlyWithNoStepAtEitherEnd) {
  LockApproach a(LockApproachConfig{}, kTs);
  clamped_on_a_shaken_stator(a, 0.98);
  double last = a.weight(), largest_step = 0.0, first_step = -1.0;
  for (int i = 0; i < steps(3.0); ++i) {
    const double w = a.follow(false);
    if (first_step < 0.0) first_step = last - w;
    largest_step = std::max(largest_step, last - w);
    ASSERT_LE(w, last) << "a fade-out never turns back";
    last = w;
  }
  // A linear 3 s ramp moves 1/6000 per period throughout; the raised cosine
  // moves pi/2 times that at most, in the middle, and almost nothing at the ends.
  EXPECT_NEAR(largest_step, std::numbers::pi / 2.0 / 6000.0, 1e-7);
  EXPECT_LT(first_step, 1e-6);
  EXPECT_LT(last, 1e-12);
}

TEST(LockApproach, LockingFadesTheFollowingBackInOverTheFadeTimeAndNeverBeyondOne) {
  LockApproach a(LockApproachConfig{}, kTs);
  clamped_on_a_shaken_stator(a, 0.98);
  for (int i = 0; i < steps(3.0); ++i) a.follow(false);
  ASSERT_EQ(a.weight(), 0.0);
  for (int i = 0; i < steps(0.5); ++i) a.follow(true);
  EXPECT_NEAR(a.weight(), raised_cosine(0.25), 1e-9) << "a quarter of the 2 s fade-in";
  for (int i = 0; i < steps(0.5); ++i) a.follow(true);
  EXPECT_NEAR(a.weight(), 0.5, 1e-9);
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
  for (int i = 0; i < steps(2.0); ++i) a.follow(true);  // following fully: what passes is fed forward whole
  ASSERT_EQ(a.weight(), 1.0);
  for (int i = 0; i < steps(10.0); ++i) a.observe_stator(core::Vec3(0.02, 0.0, 9.81));
  EXPECT_LT(a.feed_forward(8.0).norm(), 1e-9);
}

TEST(LockApproach, AThreeHertzStatorAccelerationPassesAlmostWhole) {
  LockApproach a(LockApproachConfig{}, kTs);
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
  for (auto bad : {&LockApproachConfig::fade_s, &LockApproachConfig::lift_off_fade_s, &LockApproachConfig::lift_off_follow_above_mps,
                   &LockApproachConfig::stator_velocity_window_s, &LockApproachConfig::return_speed_mps,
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
