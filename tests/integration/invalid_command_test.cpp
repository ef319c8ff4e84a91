// Commands that are not allowed are rejected with a reason over the bus and
// change nothing; every accepted command ends COMPLETED or FAILED.
#include <gtest/gtest.h>

#include "system_test_support.hpp"

namespace mvip::integration {
namespace {

TEST(InvalidCommands, AreRejectedWithAReasonAndChangeNothing) {
  FlightSystemSpec spec;
  spec.domain = 38;
  RunningSystem s(spec);
  ASSERT_TRUE(ready(s));
  for (const auto mode : {msg::Mode::kIsolate, msg::Mode::kCalibrate}) {
    const auto outcome = s.command(mode, 10s);
    EXPECT_FALSE(outcome.timed_out);
    EXPECT_EQ(outcome.final_stage, msg::AckStage::kRejected);
    EXPECT_NE(outcome.reason.find("LOCKED"), std::string::npos) << outcome.reason;
    ASSERT_EQ(outcome.stages.size(), 1u);
  }
  EXPECT_EQ(s.probe.mode_state()->mode, msg::Mode::kLocked);
  // Still commandable: nothing was left half-done by the rejections.
  ASSERT_TRUE(s.completes(msg::Mode::kLevitate));
  const auto again = s.command(msg::Mode::kLevitate, 10s);
  EXPECT_EQ(again.final_stage, msg::AckStage::kRejected) << "LEVITATE while LEVITATE: " << again.reason;
  EXPECT_EQ(s.probe.mode_state()->mode, msg::Mode::kLevitate);
}

}  // namespace
}  // namespace mvip::integration
