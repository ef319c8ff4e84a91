// An emergency lock from FDIR preempts any command (which FAILS with the
// reason) and clamps at once; EMERGENCY_LOCKED is left only by the operator's
// ACK_FAULT (to LOCKED), and only after an observation shows the fault cleared.
#include <gtest/gtest.h>

#include "mode_test_support.hpp"
#include "mvip/health/mode_manager.hpp"

using namespace mvip;
using namespace mvip::health;
using msg::AckStage;
using msg::Mode;

namespace {

using namespace mvip::health::test;

PlatformObservation with_fault(const std::string& reason) {
  PlatformObservation o;
  o.fault_active = true;
  o.fault_reason = reason;
  return o;
}

}  // namespace

TEST(EmergencyLock, PreemptsTheExecutingCommandWhichFailsWithTheReason) {
  ModeManager m(settle_only());
  m.handle(command(1, Mode::kLevitate), 0);
  const auto acks = m.order_emergency_lock("lost control: no heartbeat", 5);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].command_id, 1u);
  EXPECT_EQ(acks[0].stage, AckStage::kFailed);
  EXPECT_EQ(acks[0].reason, "emergency lock: lost control: no heartbeat");
  EXPECT_EQ(m.mode(), Mode::kEmergencyLocked);
  EXPECT_EQ(m.state().active_command_id, 0u);
  const auto events = m.take_events();
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back().code, 400u);
  EXPECT_EQ(events.back().text, "emergency lock: lost control: no heartbeat");
}

TEST(EmergencyLock, RepeatedOrdersChangeNothingMore) {
  ModeManager m(settle_only());
  m.order_emergency_lock("near stroke", 1);
  m.take_events();
  const auto s = m.state();
  EXPECT_TRUE(m.order_emergency_lock("near stroke", 2).empty());
  EXPECT_EQ(m.state(), s);
  EXPECT_TRUE(m.take_events().empty());
}

TEST(EmergencyLock, LevitateIsRefusedUntilTheOperatorAcknowledges) {
  ModeManager m(settle_only());
  m.order_emergency_lock("coils 1 and 5 failed", 1);
  m.update(PlatformObservation{}, 2);  // the fault has cleared: that alone no longer unlocks
  const auto acks = m.handle(command(1, Mode::kLevitate), 3);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].stage, AckStage::kRejected);
  EXPECT_NE(acks[0].reason.find("emergency lock not acknowledged"), std::string::npos) << acks[0].reason;
  EXPECT_NE(acks[0].reason.find("locked because: coils 1 and 5 failed"), std::string::npos) << acks[0].reason;
  EXPECT_NE(acks[0].reason.find("mode EMERGENCY_LOCKED accepts: LOCK, ACK_FAULT"), std::string::npos)
      << acks[0].reason;
  EXPECT_EQ(m.mode(), Mode::kEmergencyLocked);
}

TEST(EmergencyLock, AckFaultIsRefusedWhileTheFaultHolds) {
  ModeManager m(settle_only());
  m.order_emergency_lock("coils 1 and 5 failed", 1);
  // No observation since the order: not yet known to be clear.
  auto acks = m.handle(ack_fault(1), 2);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].stage, AckStage::kRejected);
  EXPECT_NE(acks[0].reason.find("fault still active"), std::string::npos) << acks[0].reason;

  m.update(with_fault("coils 1 and 5 failed"), 3);
  acks = m.handle(ack_fault(2), 4);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].stage, AckStage::kRejected);
  EXPECT_NE(acks[0].reason.find("fault still active: coils 1 and 5 failed"), std::string::npos) << acks[0].reason;
  EXPECT_EQ(m.mode(), Mode::kEmergencyLocked);
}

TEST(EmergencyLock, AckFaultOnceClearedGoesToLockedAndLevitateIsThenAccepted) {
  ModeManager m(settle_only());
  m.order_emergency_lock("sensing lost", 1);
  m.update(with_fault("sensing lost"), 2);
  m.update(PlatformObservation{}, 3);
  m.take_events();
  auto acks = m.handle(ack_fault(1), 4);
  ASSERT_EQ(acks.size(), 3u);
  EXPECT_EQ(acks[0].stage, AckStage::kAccepted);
  EXPECT_EQ(acks[1].stage, AckStage::kExecuting);
  EXPECT_EQ(acks[2].stage, AckStage::kCompleted);
  for (const auto& a : acks) EXPECT_EQ(a.kind, msg::CommandKind::kAckFault);
  EXPECT_EQ(m.mode(), Mode::kLocked);
  const auto events = m.take_events();
  ASSERT_GE(events.size(), 2u);
  EXPECT_EQ(events[0].code, kFaultAcknowledgedEvent);
  EXPECT_NE(events[0].text.find("locked because: sensing lost"), std::string::npos) << events[0].text;
  EXPECT_EQ(events[1].text, "mode EMERGENCY_LOCKED -> LOCKED");

  acks = m.handle(command(2, Mode::kLevitate), 5);
  ASSERT_EQ(acks.size(), 2u);
  EXPECT_EQ(acks[1].stage, AckStage::kExecuting);
  EXPECT_EQ(m.mode(), Mode::kLevitate);
}

TEST(EmergencyLock, EveryNewEmergencyLockNeedsItsOwnAcknowledgement) {
  ModeManager m(settle_only());
  m.order_emergency_lock("first", 1);
  m.update(PlatformObservation{}, 2);
  ASSERT_EQ(m.handle(ack_fault(1), 3).back().stage, AckStage::kCompleted);
  m.order_emergency_lock("second", 4);  // from LOCKED: on record again
  m.update(PlatformObservation{}, 5);
  const auto acks = m.handle(command(2, Mode::kLevitate), 6);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_NE(acks[0].reason.find("locked because: second"), std::string::npos) << acks[0].reason;
  EXPECT_EQ(m.handle(ack_fault(3), 7).back().stage, AckStage::kCompleted);
  const auto again = m.handle(ack_fault(4), 8);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].stage, AckStage::kRejected) << "nothing left to acknowledge";
  EXPECT_NE(again[0].reason.find("no emergency lock to acknowledge (mode LOCKED)"), std::string::npos) << again[0].reason;
}

TEST(EmergencyLock, ClearedAndAcknowledgedButUncontrollableStillRefusesLevitate) {
  ModeManager m(settle_only());
  m.order_emergency_lock("coils lost", 1);
  m.update(PlatformObservation{}, 2);
  ASSERT_EQ(m.handle(ack_fault(1), 3).back().stage, AckStage::kCompleted);
  PlatformObservation o;
  o.controllable = false;
  m.update(o, 4);
  const auto acks = m.handle(command(2, Mode::kLevitate), 5);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_NE(acks[0].reason.find("cannot produce all six wrench directions"), std::string::npos);
}

TEST(EmergencyLock, OnlyAckFaultOrLockAreAccepted) {
  ModeManager m(settle_only());
  m.order_emergency_lock("x", 1);
  m.update(PlatformObservation{}, 2);
  EXPECT_EQ(m.handle(command(1, Mode::kIsolate), 3)[0].stage, AckStage::kRejected);
  EXPECT_EQ(m.handle(command(2, Mode::kCalibrate), 3)[0].stage, AckStage::kRejected);
  EXPECT_EQ(m.handle(command(3, Mode::kLocked), 3).back().stage, AckStage::kCompleted);
  EXPECT_EQ(m.mode(), Mode::kEmergencyLocked) << "LOCK does not clear the emergency";
}
