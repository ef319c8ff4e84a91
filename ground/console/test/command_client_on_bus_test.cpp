// CommandClient on a real Fast DDS bus in this process (domain 18, a private
// partition) against FakeHealth: the outcomes of a completed, a rejected, a
// failed and an unfinished command, and the error when no health answers.
#include <gtest/gtest.h>

#include "fake_health.hpp"
#include "mvip/ground/command_client.hpp"
#include "mvip/runtime/test_participant.hpp"

namespace mvip::ground {
namespace {

using namespace std::chrono_literals;
constexpr std::uint32_t kDomain = 18;

std::vector<msg::AckStage> stages_of(const CommandOutcome& o) {
  std::vector<msg::AckStage> s;
  for (const auto& a : o.stages) s.push_back(a.stage);
  return s;
}

class CommandClientOnBus : public ::testing::Test {
 protected:
  std::unique_ptr<bus::Participant> health_bus_ = runtime::make_test_participant("console_client", kDomain);
  std::unique_ptr<bus::Participant> console_bus_ = runtime::make_test_participant("console_client", kDomain);
  test::FakeHealth health_{*health_bus_};
  CommandClient client_{*console_bus_, "console-test"};
};

TEST_F(CommandClientOnBus, LevitateCompletesThroughEveryStage) {
  std::vector<msg::AckStage> seen;
  const auto out = client_.command_mode(msg::Mode::kLevitate, 0.0, 5s,
                                        [&](const msg::CommandAck& a) { seen.push_back(a.stage); });
  EXPECT_FALSE(out.timed_out) << out.reason;
  EXPECT_EQ(out.final_stage, msg::AckStage::kCompleted);
  const std::vector<msg::AckStage> expected{msg::AckStage::kAccepted, msg::AckStage::kExecuting, msg::AckStage::kCompleted};
  EXPECT_EQ(stages_of(out), expected);
  EXPECT_EQ(seen, expected);
  EXPECT_EQ(out.stages.back().command_id, client_.last_command_id());
  EXPECT_EQ(out.stages.back().issuer, "console-test");
}

TEST_F(CommandClientOnBus, IsolateFromLockedIsRejectedWithHealthsReason) {
  const auto out = client_.command_mode(msg::Mode::kIsolate, 0.0, 5s);
  EXPECT_FALSE(out.timed_out) << out.reason;
  EXPECT_EQ(out.final_stage, msg::AckStage::kRejected);
  EXPECT_EQ(out.reason, test::kIsolateRefusal);
  EXPECT_EQ(stages_of(out), std::vector<msg::AckStage>{msg::AckStage::kRejected});
}

TEST_F(CommandClientOnBus, ASecondCommandIgnoresTheFirstOnesAcks) {
  const auto first = client_.command_mode(msg::Mode::kIsolate, 0.0, 5s);
  const auto second = client_.command_mode(msg::Mode::kCalibrate, 2.0, 5s);
  EXPECT_EQ(first.final_stage, msg::AckStage::kRejected);
  EXPECT_EQ(second.final_stage, msg::AckStage::kFailed);
  EXPECT_EQ(second.reason, "run 1 ended without converging");
  for (const auto& a : second.stages) EXPECT_EQ(a.command_id, client_.last_command_id());
  EXPECT_EQ(health_.commands_answered(), 2);
}

TEST_F(CommandClientOnBus, NoFinalAckWithinTheWaitIsATimeout) {
  const auto out = client_.command_mode(msg::Mode::kLocked, 0.0, 1500ms);
  EXPECT_TRUE(out.timed_out);
  EXPECT_EQ(stages_of(out), (std::vector<msg::AckStage>{msg::AckStage::kAccepted, msg::AckStage::kExecuting}));
  EXPECT_NE(out.reason.find("last stage seen: EXECUTING"), std::string::npos) << out.reason;
}

TEST(CommandClientAlone, WithoutHealthTheCommandIsNotSentAndTheErrorSaysWhy) {
  auto bus = runtime::make_test_participant("console_nobody", kDomain);
  CommandClient client(*bus, "console-test");
  client.set_match_timeout(300ms);
  try {
    client.command_mode(msg::Mode::kLevitate, 0.0, 1s);
    ADD_FAILURE() << "no error without health";
  } catch (const NoHealthError& e) {
    EXPECT_NE(std::string(e.what()).find("mvip/mode_command"), std::string::npos) << e.what();
  }
  EXPECT_EQ(client.last_command_id(), 0u);
}

}  // namespace
}  // namespace mvip::ground
