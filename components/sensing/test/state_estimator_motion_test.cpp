// Pose and velocity of known motions, and the trace fields of the estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "frames.hpp"

namespace mvip::sensing {
namespace {

using test::frame_at;
using test::kPeriodNs;

TEST(StateEstimatorMotion, SolvesTheOffCentrePoseInAxisOrder) {
  const core::PlatformConfig p;
  StateEstimator est(p);
  msg::StateEstimate out;
  ASSERT_TRUE(est.update(frame_at(p, 1, test::off_centre_pose()), out));
  EXPECT_LT((out.pose - test::off_centre_pose()).norm(), 1e-15);
  EXPECT_EQ(out.valid_mask, kAllChannelBits);
  EXPECT_TRUE(out.velocity.isZero());  // one sample: nothing to differentiate yet
}

TEST(StateEstimatorMotion, RampVelocityFollowsTheFirstOrderStepResponse) {
  const core::PlatformConfig p;
  StateEstimatorConfig cfg;
  cfg.velocity_cutoff_hz = 100.0;
  StateEstimator est(p, cfg);
  core::Vec6 v0;
  v0 << 2e-3, -1e-3, 0.5e-3, 0.01, -0.02, 0.03;  // m/s, rad/s
  const double dt = kPeriodNs * 1e-9;
  const double alpha = dt / (1.0 / (2.0 * std::numbers::pi * 100.0) + dt);
  msg::StateEstimate out;
  for (std::uint64_t k = 0; k <= 20; ++k) {
    ASSERT_TRUE(est.update(frame_at(p, k + 1, v0 * (static_cast<double>(k) * dt)), out));
    const double expected_fraction = 1.0 - std::pow(1.0 - alpha, static_cast<double>(k));
    EXPECT_LT((out.velocity - expected_fraction * v0).norm(), 1e-9 * v0.norm()) << "frame " << k;
  }
}

TEST(StateEstimatorMotion, RampVelocitySettlesToTheRampSlope) {
  const core::PlatformConfig p;
  StateEstimator est(p);
  core::Vec6 v0;
  v0 << 1e-3, 2e-3, -3e-3, -0.01, 0.02, 0.005;
  msg::StateEstimate out;
  for (std::uint64_t k = 0; k < 200; ++k) {  // 0.1 s = 63 filter time constants
    est.update(frame_at(p, k + 1, test::off_centre_pose() + v0 * (static_cast<double>(k) * kPeriodNs * 1e-9)), out);
  }
  EXPECT_LT((out.velocity - v0).norm(), 1e-9 * v0.norm());
}

TEST(StateEstimatorMotion, LostFramesDoNotBiasTheRampVelocity) {
  const core::PlatformConfig p;
  StateEstimator est(p);
  core::Vec6 v0 = core::Vec6::Constant(1e-3);
  msg::StateEstimate out;
  for (std::uint64_t seq = 1; seq < 400; seq += (seq % 7 == 0 ? 3 : 1)) {
    est.update(frame_at(p, seq, v0 * (static_cast<double>(seq) * kPeriodNs * 1e-9)), out);
  }
  EXPECT_LT((out.velocity - v0).norm(), 1e-9 * v0.norm());
  EXPECT_GT(est.counters().gaps, 0u);
  EXPECT_EQ(est.counters().missed, 2 * est.counters().gaps);
}

// In lock-step the stamps are wall time at the machine's speed (here half
// real time, with jitter): the velocity is still the physical one, because
// the sensors' clock is the frame count, not the stamp.
TEST(StateEstimatorMotion, VelocityFollowsTheSampleClockNotTheStamps) {
  const core::PlatformConfig p;
  StateEstimator est(p);
  core::Vec6 v0;
  v0 << 1e-3, 2e-3, -3e-3, -0.01, 0.02, 0.005;
  msg::StateEstimate out;
  std::uint64_t stamp = 5'000'000'000ull;
  for (std::uint64_t k = 0; k < 200; ++k) {
    auto f = frame_at(p, k + 1, test::off_centre_pose() + v0 * (static_cast<double>(k) * kPeriodNs * 1e-9));
    stamp += 2 * kPeriodNs + (k % 3) * 170'000;  // slower than real time, uneven
    f.stamp_ns = stamp;
    est.update(f, out);
  }
  EXPECT_LT((out.velocity - v0).norm(), 1e-9 * v0.norm());
  EXPECT_EQ(out.stamp_ns, stamp) << "the estimate still carries the frame's stamp";
}

TEST(StateEstimatorMotion, CarriesSensorSeqStampAndAccelerations) {
  const core::PlatformConfig p;
  StateEstimator est(p);
  msg::StateEstimate out;
  const auto f1 = frame_at(p, 41, test::off_centre_pose());
  ASSERT_TRUE(est.update(f1, out));
  EXPECT_EQ(out.seq, 1u);
  EXPECT_EQ(out.sensor_seq, 41u);
  EXPECT_EQ(out.stamp_ns, f1.stamp_ns);
  EXPECT_EQ(out.floater_accel, f1.floater_accel);
  EXPECT_EQ(out.stator_accel, f1.stator_accel);
  ASSERT_TRUE(est.update(frame_at(p, 42, test::off_centre_pose()), out));
  EXPECT_EQ(out.seq, 2u);
  EXPECT_EQ(out.sensor_seq, 42u);
}

TEST(StateEstimatorMotion, BadConfigurationIsRejectedByName) {
  const core::PlatformConfig p;
  StateEstimatorConfig cfg;
  cfg.velocity_cutoff_hz = 0.0;
  EXPECT_THROW(
      {
        try {
          StateEstimator est(p, cfg);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("velocity_cutoff_hz"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
  cfg = {};
  cfg.psd_margin_m = -1e-3;
  EXPECT_THROW(StateEstimator(p, cfg), std::invalid_argument);
  auto bad_arms = p;
  bad_arms.psd_arms_m[1] = 0.0;
  EXPECT_THROW(StateEstimator{bad_arms}, std::invalid_argument);
}

}  // namespace
}  // namespace mvip::sensing
