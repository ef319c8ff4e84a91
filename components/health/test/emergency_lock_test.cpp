// An emergency lock from FDIR preempts any command (which FAILS with the
// reason) and clamps at once; EMERGENCY_LOCKED is left only by LEVITATE and
// only after an observation shows the fault cleared.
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
  ModeManager m;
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
  ModeManager m;
  m.order_emergency_lock("near stroke", 1);
  m.take_events();
  const auto s = m.state();
  EXPECT_TRUE(m.order_emergency_lock("near stroke", 2).empty());
  EXPECT_EQ(m.state(), s);
  EXPECT_TRUE(m.take_events().empty());
}

TEST(EmergencyLock, LevitateIsRefusedWhileTheFaultHolds) {
  ModeManager m;
  m.order_emergency_lock("coils 1 and 5 failed", 1);
  // No observation since the order: not yet known to be clear.
  auto acks = m.handle(command(1, Mode::kLevitate), 2);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].stage, AckStage::kRejected);
  EXPECT_NE(acks[0].reason.find("fault not cleared"), std::string::npos);
  EXPECT_NE(acks[0].reason.find("mode EMERGENCY_LOCKED accepts: LEVITATE, LOCK"), std::string::npos)
      << acks[0].reason;

  m.update(with_fault("coils 1 and 5 failed"), 3);
  acks = m.handle(command(2, Mode::kLevitate), 4);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].stage, AckStage::kRejected);
  EXPECT_NE(acks[0].reason.find("fault not cleared: coils 1 and 5 failed"), std::string::npos) << acks[0].reason;
  EXPECT_EQ(m.mode(), Mode::kEmergencyLocked);
}

TEST(EmergencyLock, LevitateIsAcceptedOnceAnObservationShowsTheFaultCleared) {
  ModeManager m;
  m.order_emergency_lock("sensing lost", 1);
  m.update(with_fault("sensing lost"), 2);
  m.update(PlatformObservation{}, 3);
  const auto acks = m.handle(command(1, Mode::kLevitate), 4);
  ASSERT_EQ(acks.size(), 2u);
  EXPECT_EQ(acks[1].stage, AckStage::kExecuting);
  EXPECT_EQ(m.mode(), Mode::kLevitate);
}

TEST(EmergencyLock, ClearedButUncontrollableStillRefusesLevitate) {
  ModeManager m;
  m.order_emergency_lock("coils lost", 1);
  PlatformObservation o;
  o.controllable = false;
  m.update(o, 2);
  const auto acks = m.handle(command(1, Mode::kLevitate), 3);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_NE(acks[0].reason.find("cannot produce all six wrench directions"), std::string::npos);
}

TEST(EmergencyLock, OnlyLevitateOrLockLeaveOrConfirmIt) {
  ModeManager m;
  m.order_emergency_lock("x", 1);
  m.update(PlatformObservation{}, 2);
  EXPECT_EQ(m.handle(command(1, Mode::kIsolate), 3)[0].stage, AckStage::kRejected);
  EXPECT_EQ(m.handle(command(2, Mode::kCalibrate), 3)[0].stage, AckStage::kRejected);
  EXPECT_EQ(m.handle(command(3, Mode::kLocked), 3).back().stage, AckStage::kCompleted);
  EXPECT_EQ(m.mode(), Mode::kEmergencyLocked) << "LOCK does not clear the emergency";
}
