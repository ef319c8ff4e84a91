// Sequence handling: repeats and older frames are ignored, gaps counted,
// a restarted source accepted.
#include <gtest/gtest.h>

#include "frames.hpp"

namespace mvip::sensing {
namespace {

using test::frame_at;

TEST(StateEstimatorSequence, RepeatedSeqIsIgnoredAndChangesNothing) {
  const core::PlatformConfig p;
  StateEstimator est(p);
  msg::StateEstimate out;
  ASSERT_TRUE(est.update(frame_at(p, 1, core::Vec6::Zero()), out));
  ASSERT_TRUE(est.update(frame_at(p, 2, test::off_centre_pose()), out));
  const msg::StateEstimate before = out;
  auto resent = frame_at(p, 2, core::Vec6::Constant(3e-3));  // same seq, other data
  resent.stamp_ns += 1;
  EXPECT_FALSE(est.update(resent, out));
  EXPECT_EQ(out, before);
  EXPECT_EQ(est.counters().ignored, 1u);
  EXPECT_EQ(est.counters().accepted, 2u);
  // The next new frame continues from the state before the repeat.
  ASSERT_TRUE(est.update(frame_at(p, 3, test::off_centre_pose()), out));
  EXPECT_EQ(out.seq, before.seq + 1);
  EXPECT_LT((out.pose - test::off_centre_pose()).norm(), 1e-15);
}

TEST(StateEstimatorSequence, OlderSeqIsIgnored) {
  const core::PlatformConfig p;
  StateEstimator est(p);
  msg::StateEstimate out;
  ASSERT_TRUE(est.update(frame_at(p, 10, test::off_centre_pose()), out));
  EXPECT_FALSE(est.update(frame_at(p, 9, core::Vec6::Zero()), out));
  EXPECT_FALSE(est.update(frame_at(p, 1, core::Vec6::Zero()), out));
  EXPECT_EQ(out.sensor_seq, 10u);
  EXPECT_EQ(est.counters().ignored, 2u);
}

TEST(StateEstimatorSequence, GapsAreCountedWithTheFramesTheySkip) {
  const core::PlatformConfig p;
  StateEstimator est(p);
  msg::StateEstimate out;
  for (std::uint64_t seq : {1, 2, 5, 6, 10}) ASSERT_TRUE(est.update(frame_at(p, seq, core::Vec6::Zero()), out));
  EXPECT_EQ(est.counters().gaps, 2u);
  EXPECT_EQ(est.counters().missed, 5u);
}

TEST(StateEstimatorSequence, ADropBeyondTheRestartWindowIsARestartedSource) {
  const core::PlatformConfig p;
  StateEstimatorConfig cfg;
  cfg.restart_window = 100;
  StateEstimator est(p, cfg);
  msg::StateEstimate out;
  ASSERT_TRUE(est.update(frame_at(p, 500, test::off_centre_pose()), out));
  EXPECT_FALSE(est.update(frame_at(p, 400, core::Vec6::Zero()), out));  // within the window: a stale frame
  ASSERT_TRUE(est.update(frame_at(p, 1, core::Vec6::Zero()), out));      // beyond: the source restarted
  EXPECT_EQ(est.counters().restarts, 1u);
  EXPECT_TRUE(out.pose.isZero());
  EXPECT_TRUE(out.velocity.isZero());  // the filter restarted too: no difference across the restart
  EXPECT_EQ(out.seq, 2u);              // our own seq never goes back
}

}  // namespace
}  // namespace mvip::sensing
