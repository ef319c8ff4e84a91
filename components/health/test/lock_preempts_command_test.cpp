// LOCK preempts whatever executes; the preempted command FAILS naming the
// LOCK. Without full control authority LOCK clamps at once (EMERGENCY_LOCKED)
// rather than attempt a controlled return that would hit the stator.
#include <gtest/gtest.h>

#include "mode_test_support.hpp"
#include "mvip/health/mode_manager.hpp"

using namespace mvip;
using namespace mvip::health;
using msg::AckStage;
using msg::Mode;

namespace {

using namespace mvip::health::test;


}  // namespace

TEST(LockPreemptsCommand, LockDuringCalibrationFailsTheRunThenLocks) {
  ModeManager m(settle_only());
  std::uint64_t t = 0;
  m.handle(command(1, Mode::kLevitate), t);
  for (int i = 0; i < 7; ++i, t += 100 * kMs) m.update(floating(), t);
  m.handle(command(2, Mode::kCalibrate), t);

  const auto acks = m.handle(command(3, Mode::kLocked), t);
  ASSERT_EQ(acks.size(), 3u);
  EXPECT_EQ(acks[0].command_id, 2u);
  EXPECT_EQ(acks[0].stage, AckStage::kFailed);
  EXPECT_EQ(acks[0].reason, "preempted by LOCK command 3");
  EXPECT_EQ(acks[1].stage, AckStage::kAccepted);
  EXPECT_EQ(acks[2].stage, AckStage::kExecuting);
  EXPECT_EQ(acks[2].current_mode, Mode::kLocking);
  EXPECT_EQ(m.state().active_command_id, 3u);
}

TEST(LockPreemptsCommand, LockDuringLiftOffPreemptsIt) {
  ModeManager m(settle_only());
  m.handle(command(1, Mode::kLevitate), 0);
  const auto acks = m.handle(command(2, Mode::kLocked), 10);
  ASSERT_EQ(acks.size(), 3u);
  EXPECT_EQ(acks[0].command_id, 1u);
  EXPECT_EQ(acks[0].stage, AckStage::kFailed);
  EXPECT_EQ(m.mode(), Mode::kLocking);
}

TEST(LockPreemptsCommand, SecondLockPreemptsTheFirstAndTakesItsPlace) {
  ModeManager m(settle_only());
  m.handle(command(1, Mode::kLevitate), 0);
  m.update(floating(), 1);
  m.handle(command(2, Mode::kLocked), 2);
  const auto acks = m.handle(command(3, Mode::kLocked), 3);
  ASSERT_EQ(acks.size(), 3u);
  EXPECT_EQ(acks[0].command_id, 2u);
  EXPECT_EQ(acks[0].stage, AckStage::kFailed);
  PlatformObservation clamped;
  const auto done = m.update(clamped, 4);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0].command_id, 3u);
  EXPECT_EQ(done[0].stage, AckStage::kCompleted);
}

TEST(LockPreemptsCommand, LockWithoutControlAuthorityGoesStraightToEmergencyLocked) {
  ModeManager m(settle_only());
  m.handle(command(1, Mode::kLevitate), 0);
  auto o = floating();
  o.controllable = false;
  m.update(o, 1);
  const auto acks = m.handle(command(2, Mode::kLocked), 2);
  ASSERT_EQ(acks.size(), 4u);
  EXPECT_EQ(acks[1].stage, AckStage::kAccepted);
  EXPECT_EQ(acks[2].stage, AckStage::kExecuting);
  EXPECT_EQ(acks[3].stage, AckStage::kFailed);
  EXPECT_NE(acks[3].reason.find("uncontrollable"), std::string::npos);
  EXPECT_EQ(m.mode(), Mode::kEmergencyLocked);
  bool saw_locking = false;
  for (const auto& e : m.take_events()) saw_locking |= e.text.find("-> LOCKING") != std::string::npos;
  EXPECT_FALSE(saw_locking) << "never tried a controlled return";
}
