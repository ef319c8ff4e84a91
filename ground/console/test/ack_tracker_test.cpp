// AckTracker: which acks belong to a command, their order, repeats, the end.
#include <gtest/gtest.h>

#include <stdexcept>

#include "mvip/ground/ack_tracker.hpp"

namespace mvip::ground {
namespace {

using msg::AckStage;

msg::CommandAck ack(std::uint64_t id, AckStage stage, std::string reason = {}) {
  msg::CommandAck a;
  a.command_id = id;
  a.stage = stage;
  a.requested_mode = msg::Mode::kLevitate;
  a.reason = std::move(reason);
  return a;
}

TEST(AckTracker, FollowsAcceptedExecutingCompletedInOrder) {
  AckTracker t(7);
  EXPECT_TRUE(t.offer(ack(7, AckStage::kAccepted)));
  EXPECT_FALSE(t.finished());
  EXPECT_TRUE(t.offer(ack(7, AckStage::kExecuting)));
  EXPECT_FALSE(t.finished());
  EXPECT_TRUE(t.offer(ack(7, AckStage::kCompleted)));
  EXPECT_TRUE(t.finished());
  const auto out = t.outcome(1.0);
  EXPECT_FALSE(out.timed_out);
  EXPECT_EQ(out.final_stage, AckStage::kCompleted);
  ASSERT_EQ(out.stages.size(), 3u);
  EXPECT_EQ(out.stages[1].stage, AckStage::kExecuting);
}

TEST(AckTracker, IgnoresOtherCommands) {
  AckTracker t(7);
  EXPECT_FALSE(t.offer(ack(8, AckStage::kCompleted)));
  EXPECT_FALSE(t.offer(ack(0, AckStage::kRejected)));
  EXPECT_TRUE(t.stages().empty());
  EXPECT_FALSE(t.finished());
}

TEST(AckTracker, IgnoresRepeatsAndStagesOlderThanOneSeen) {
  AckTracker t(7);
  EXPECT_TRUE(t.offer(ack(7, AckStage::kExecuting)));  // ACCEPTED replaced before it was taken
  EXPECT_FALSE(t.offer(ack(7, AckStage::kExecuting)));
  EXPECT_FALSE(t.offer(ack(7, AckStage::kAccepted)));
  EXPECT_EQ(t.stages().size(), 1u);
  EXPECT_TRUE(t.offer(ack(7, AckStage::kFailed, "preempted by LOCK command 9")));
  EXPECT_FALSE(t.offer(ack(7, AckStage::kFailed, "again")));
  EXPECT_FALSE(t.offer(ack(7, AckStage::kCompleted)));  // nothing after the end
  const auto out = t.outcome(1.0);
  EXPECT_EQ(out.final_stage, AckStage::kFailed);
  EXPECT_EQ(out.reason, "preempted by LOCK command 9");
  EXPECT_EQ(out.stages.size(), 2u);
}

TEST(AckTracker, ARejectionAloneIsFinal) {
  AckTracker t(7);
  EXPECT_TRUE(t.offer(ack(7, AckStage::kRejected, "ISOLATE is not allowed from LOCKED")));
  EXPECT_TRUE(t.finished());
  const auto out = t.outcome(0.1);
  EXPECT_EQ(out.final_stage, AckStage::kRejected);
  EXPECT_EQ(out.reason, "ISOLATE is not allowed from LOCKED");
}

TEST(AckTracker, WithoutAFinalStageTheOutcomeIsATimeoutNamingTheLastStage) {
  AckTracker t(7);
  auto none = t.outcome(2.0);
  EXPECT_TRUE(none.timed_out);
  EXPECT_NE(none.reason.find("last stage seen: none"), std::string::npos) << none.reason;
  t.offer(ack(7, AckStage::kAccepted));
  t.offer(ack(7, AckStage::kExecuting));
  const auto out = t.outcome(2.0);
  EXPECT_TRUE(out.timed_out);
  EXPECT_EQ(out.stages.size(), 2u);
  EXPECT_NE(out.reason.find("command 7 within 2.0 s"), std::string::npos) << out.reason;
  EXPECT_NE(out.reason.find("EXECUTING"), std::string::npos) << out.reason;
}

TEST(AckTracker, RefusesTheReservedIdZero) { EXPECT_THROW(AckTracker(0), std::invalid_argument); }

TEST(AckStages, OnlyCompletedFailedAndRejectedAreFinal) {
  EXPECT_FALSE(is_final(AckStage::kAccepted));
  EXPECT_FALSE(is_final(AckStage::kExecuting));
  EXPECT_TRUE(is_final(AckStage::kCompleted));
  EXPECT_TRUE(is_final(AckStage::kFailed));
  EXPECT_TRUE(is_final(AckStage::kRejected));
}

}  // namespace
}  // namespace mvip::ground
