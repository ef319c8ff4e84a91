// Channel validity: frame bits, physical range, held pose and accelerations.
#include <gtest/gtest.h>

#include <limits>

#include "frames.hpp"

namespace mvip::sensing {
namespace {

using test::frame_at;

class StateEstimatorValidity : public ::testing::Test {
 protected:
  // One good frame at the off-centre pose, moving, so that held values are recognisable.
  void SetUp() override {
    ASSERT_TRUE(est.update(frame_at(p, 1, core::Vec6::Zero()), good));
    ASSERT_TRUE(est.update(frame_at(p, 2, test::off_centre_pose()), good));
    ASSERT_FALSE(good.velocity.isZero());
  }
  msg::SensorFrame next(const core::Vec6& pose) { return frame_at(p, ++seq, pose); }

  core::PlatformConfig p;
  StateEstimator est{p};
  msg::StateEstimate good;
  std::uint64_t seq = 2;
};

TEST_F(StateEstimatorValidity, ClearedFrameBitHoldsPoseAndVelocityAndIsReported) {
  auto f = next(core::Vec6::Constant(1e-3));
  f.valid_mask &= static_cast<std::uint16_t>(~(1u << 4));  // p2z
  msg::StateEstimate out;
  ASSERT_TRUE(est.update(f, out));
  EXPECT_EQ(out.pose, good.pose);
  EXPECT_EQ(out.velocity, good.velocity);
  EXPECT_EQ(out.valid_mask, kAllChannelBits & ~(1u << 4));
  EXPECT_EQ(est.counters().pose_held, 1u);
}

TEST_F(StateEstimatorValidity, PsdBeyondStrokePlusMarginIsRejected) {
  // y channels: max(stroke x, stroke y) + 1 mm = 6 mm; z channels: 4 mm + 1 mm.
  EXPECT_DOUBLE_EQ(est.psd_limit_m(0), 0.006);
  EXPECT_DOUBLE_EQ(est.psd_limit_m(5), 0.005);
  auto f = next(test::off_centre_pose());
  f.psd(0) = 0.006;  // exactly at the limit: possible
  EXPECT_EQ(est.range_mask(f) & 1u, 1u);
  f.psd(0) = 0.0061;
  f.psd(5) = -0.0051;
  msg::StateEstimate out;
  ASSERT_TRUE(est.update(f, out));
  EXPECT_EQ(out.valid_mask, kAllChannelBits & ~((1u << 0) | (1u << 5)));
  EXPECT_EQ(out.pose, good.pose);
}

TEST_F(StateEstimatorValidity, NonFinitePsdIsRejectedAndNeverReachesThePose) {
  auto f = next(test::off_centre_pose());
  f.psd(2) = std::numeric_limits<double>::quiet_NaN();
  msg::StateEstimate out;
  ASSERT_TRUE(est.update(f, out));
  EXPECT_EQ(out.valid_mask & kPsdBits, kPsdBits & ~(1u << 2));
  EXPECT_TRUE(out.pose.allFinite());
  EXPECT_TRUE(out.velocity.allFinite());
  EXPECT_EQ(out.pose, good.pose);
}

TEST_F(StateEstimatorValidity, AccelerationAtFullScaleIsRejectedAndHeld) {
  auto f = next(test::off_centre_pose());
  f.floater_accel(1) = p.sensors.accel_range_mps2;  // clipped ADC code
  f.stator_accel(2) = std::numeric_limits<double>::infinity();
  msg::StateEstimate out;
  ASSERT_TRUE(est.update(f, out));
  EXPECT_EQ(out.valid_mask, kAllChannelBits & ~((1u << 7) | (1u << 11)));
  EXPECT_EQ(out.floater_accel(1), good.floater_accel(1));
  EXPECT_EQ(out.stator_accel(2), good.stator_accel(2));
  EXPECT_EQ(out.floater_accel(0), f.floater_accel(0));  // good channels still pass through
  EXPECT_EQ(out.pose, good.pose);                        // PSD fine: pose not held...
  EXPECT_EQ(est.counters().pose_held, 0u);
}

TEST_F(StateEstimatorValidity, PoseResumesWhenThePsdChannelsRecover) {
  auto bad = next(core::Vec6::Constant(2e-3));
  bad.valid_mask = 0;
  msg::StateEstimate out;
  ASSERT_TRUE(est.update(bad, out));
  EXPECT_EQ(out.valid_mask, 0u);
  core::Vec6 moved = test::off_centre_pose();
  moved(core::kX) += 1e-3;
  ASSERT_TRUE(est.update(next(moved), out));
  EXPECT_LT((out.pose - moved).norm(), 1e-15);
  EXPECT_EQ(out.valid_mask, kAllChannelBits);
}

TEST(StateEstimatorValidityStart, NoGoodFrameYetGivesTheCentredPoseFlaggedInvalid) {
  const core::PlatformConfig p;
  StateEstimator est(p);
  auto f = frame_at(p, 1, test::off_centre_pose());
  f.psd(3) = 1.0;
  msg::StateEstimate out;
  ASSERT_TRUE(est.update(f, out));
  EXPECT_FALSE(est.has_good_pose());
  EXPECT_TRUE(out.pose.isZero());
  EXPECT_EQ(out.valid_mask & kPsdBits, kPsdBits & ~(1u << 3));
}

}  // namespace
}  // namespace mvip::sensing
