// Invalid commands are REJECTED with a reason and change nothing: the
// reserved id, unknown values, bad timeouts, commands while another
// executes. Bad configuration is refused up front. (Duplicate ids, freshness
// and rates are the intake's: command_gate_test.cpp, command_intake_test.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mode_test_support.hpp"
#include "mvip/health/mode_manager.hpp"

using namespace mvip;
using namespace mvip::health;
using msg::AckStage;
using msg::Mode;

namespace {

using namespace mvip::health::test;

// Expects exactly one REJECTED ack whose reason contains `why`, and no state change.
void expect_rejected(ModeManager& m, const msg::ModeCommand& c, const std::string& why) {
  const msg::ModeState before = m.state();
  const auto acks = m.handle(c, 1000);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].stage, AckStage::kRejected);
  EXPECT_EQ(acks[0].command_id, c.command_id);
  EXPECT_NE(acks[0].reason.find(why), std::string::npos) << acks[0].reason;
  EXPECT_EQ(m.state(), before);
}

}  // namespace

TEST(ModeCommandValidation, UnknownModeValueIsRejectedNamingTheValue) {
  ModeManager m(settle_only());
  expect_rejected(m, command(1, static_cast<Mode>(42)), "unknown mode value 42");
}

TEST(ModeCommandValidation, ManagerOnlyModesAreNotCommands) {
  ModeManager m(settle_only());
  expect_rejected(m, command(1, Mode::kLocking), "LOCKING is entered by the mode manager");
  expect_rejected(m, command(2, Mode::kEmergencyLocked), "EMERGENCY_LOCKED is entered by the mode manager");
}

TEST(ModeCommandValidation, LevitateNeedsTheFlightLoopRunning) {
  ModeManager m(settle_only());
  PlatformObservation idle;
  idle.loop_running = false;
  idle.loop_idle_reason = "coil_currents never heard";
  m.update(idle, 1);
  expect_rejected(m, command(1, Mode::kLevitate), "the flight loop is not running (coil_currents never heard)");
  EXPECT_EQ(m.mode(), Mode::kLocked);
  m.update(PlatformObservation{}, 2);
  EXPECT_EQ(m.handle(command(2, Mode::kLevitate), 3).back().stage, AckStage::kExecuting);
}

TEST(ModeCommandValidation, CommandIdZeroIsReserved) {
  ModeManager m(settle_only());
  expect_rejected(m, command(0, Mode::kLevitate), "command id 0 is reserved");
}

TEST(ModeCommandValidation, UnknownKindValueIsRejectedNamingTheValue) {
  ModeManager m(settle_only());
  msg::ModeCommand c = command(1, Mode::kLevitate);
  c.kind = static_cast<msg::CommandKind>(7);
  expect_rejected(m, c, "unknown command kind value 7");
}

// The ack echoes the values as sent: CommandAck carries them as numbers, so
// an out-of-range one is representable on both stacks (mode.idl).
TEST(ModeCommandValidation, RejectionAckEchoesTheOutOfRangeValueAndItsSlot) {
  ModeManager m(settle_only());
  const auto acks = m.handle(command(200, static_cast<Mode>(9)), 5);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(static_cast<std::uint32_t>(acks[0].requested_mode), 9u);
  EXPECT_EQ(acks[0].ack_slot, 200 % msg::kAckSlots);
}

TEST(ModeCommandValidation, NegativeNonFiniteOrAbsurdTimeoutsAreRejected) {
  ModeManager m(settle_only());
  std::uint64_t id = 1;
  for (double t : {-1.0, -1e-9, std::nan(""), std::numeric_limits<double>::infinity(), 600.001, 1e12}) {
    expect_rejected(m, command(id++, Mode::kLevitate, t), "timeout_s");
  }
  EXPECT_EQ(m.handle(command(id, Mode::kLevitate, 600.0), 0).back().stage, AckStage::kExecuting);
}

TEST(ModeCommandValidation, CommandWhileAnotherExecutesIsRejectedNamingIt) {
  ModeManager m(settle_only());
  m.handle(command(1, Mode::kLevitate), 0);
  expect_rejected(m, command(2, Mode::kIsolate), "busy: command 1 (LEVITATE) is executing");
  expect_rejected(m, command(3, Mode::kCalibrate), "only LOCK preempts it");
  expect_rejected(m, command(4, Mode::kLevitate), "accepts: LOCK");
  EXPECT_EQ(m.state().active_command_id, 1u);
}

TEST(ModeCommandValidation, AckStringsStayWithinTheirIdlBounds) {
  ModeManager m(settle_only());
  msg::ModeCommand c = command(1, Mode::kCalibrate);
  c.issuer = std::string(100, 'g');
  const auto acks = m.handle(c, 0);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].issuer.size(), msg::kIssuerMax);
  EXPECT_LE(acks[0].reason.size(), msg::kReasonMax);
}

TEST(ModeManagerConfigCheck, BadConfigurationThrowsNamingTheField) {
  auto expect_throw_naming = [](ModeManagerConfig c, const std::string& field) {
    try {
      ModeManager m(c);
      ADD_FAILURE() << "accepted a bad " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  ModeManagerConfig c;
  c.timeouts.lock_s = 0.0;
  expect_throw_naming(c, "timeouts.lock_s");
  c = {};
  c.timeouts.calibrate_s = 700.0;
  expect_throw_naming(c, "timeouts.calibrate_s");
  c = {};
  c.settled.position_m = -1.0;
  expect_throw_naming(c, "settled.position_m");
}
