// Every cell of the mode x command table of docs/operations.md ("Modes"):
// the acks a command produces in each mode, the mode it leaves the platform
// in, and that a rejected command changes nothing.
#include <gtest/gtest.h>

#include "mode_test_support.hpp"
#include "mvip/health/mode_manager.hpp"

using namespace mvip;
using namespace mvip::health;
using msg::AckStage;
using msg::Mode;

namespace {

using namespace mvip::health::test;


// Brings a fresh manager into `mode` with no command executing (except in
// CALIBRATE and LOCKING, which always carry one), at time *t.
ModeManager manager_in(Mode mode, std::uint64_t& t) {
  ModeManager m(settle_only());
  t = 0;
  auto settle = [&](PlatformObservation o) {
    for (int i = 0; i <= 6; ++i, t += 100 * kMs) m.update(o, t);
  };
  if (mode == Mode::kLocked) return m;
  if (mode == Mode::kEmergencyLocked) {
    m.order_emergency_lock("test fault", t);
    m.update(PlatformObservation{}, t += kMs);  // fault cleared
    return m;
  }
  m.handle(command(900, Mode::kLevitate), t);
  settle(floating());
  if (mode == Mode::kIsolate) {
    m.handle(command(901, Mode::kIsolate), t);
    auto o = floating();
    o.compensation_active = true;
    settle(o);
  }
  if (mode == Mode::kCalibrate) m.handle(command(902, Mode::kCalibrate), t);
  if (mode == Mode::kLocking) m.handle(command(903, Mode::kLocked), t);
  return m;
}

struct Cell {
  Mode from;
  Mode command;
  std::vector<AckStage> stages;  // of the new command
  Mode after;
};

std::string cell_name(const testing::TestParamInfo<Cell>& info) {
  const char* cmd = info.param.command == Mode::kLocked ? "LOCK" : msg::to_string(info.param.command);
  return std::string(msg::to_string(info.param.from)) + "_" + cmd;
}

const std::vector<AckStage> kRun{AckStage::kAccepted, AckStage::kExecuting};
const std::vector<AckStage> kDone{AckStage::kAccepted, AckStage::kExecuting, AckStage::kCompleted};
const std::vector<AckStage> kNo{AckStage::kRejected};

class ModeTransitionTable : public testing::TestWithParam<Cell> {};

}  // namespace

TEST_P(ModeTransitionTable, CommandGivesTheTabulatedAcksAndMode) {
  const Cell& c = GetParam();
  std::uint64_t t = 0;
  ModeManager m = manager_in(c.from, t);
  ASSERT_EQ(m.mode(), c.from);
  const msg::ModeState before = m.state();

  const auto acks = m.handle(command(1, c.command), t);
  std::vector<AckStage> stages;
  for (const auto& a : acks) {
    if (a.command_id == 1) stages.push_back(a.stage);
  }
  EXPECT_EQ(stages, c.stages);
  EXPECT_EQ(m.mode(), c.after);
  if (c.stages == kNo) {
    ASSERT_EQ(acks.size(), 1u);
    EXPECT_EQ(m.state(), before) << "a rejected command must change nothing";
    EXPECT_NE(acks[0].reason.find(std::string("mode ") + msg::to_string(c.from)), std::string::npos)
        << acks[0].reason;
    EXPECT_NE(acks[0].reason.find("accepts: "), std::string::npos) << acks[0].reason;
    EXPECT_EQ(acks[0].current_mode, c.from);
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryCell, ModeTransitionTable,
    testing::Values(
        Cell{Mode::kLocked, Mode::kLevitate, kRun, Mode::kLevitate},
        Cell{Mode::kLocked, Mode::kIsolate, kNo, Mode::kLocked},
        Cell{Mode::kLocked, Mode::kCalibrate, kNo, Mode::kLocked},
        Cell{Mode::kLocked, Mode::kLocked, kDone, Mode::kLocked},
        Cell{Mode::kLevitate, Mode::kLevitate, kNo, Mode::kLevitate},
        Cell{Mode::kLevitate, Mode::kIsolate, kRun, Mode::kIsolate},
        Cell{Mode::kLevitate, Mode::kCalibrate, kRun, Mode::kCalibrate},
        Cell{Mode::kLevitate, Mode::kLocked, kRun, Mode::kLocking},
        Cell{Mode::kIsolate, Mode::kLevitate, kRun, Mode::kLevitate},
        Cell{Mode::kIsolate, Mode::kIsolate, kNo, Mode::kIsolate},
        Cell{Mode::kIsolate, Mode::kCalibrate, kNo, Mode::kIsolate},
        Cell{Mode::kIsolate, Mode::kLocked, kRun, Mode::kLocking},
        Cell{Mode::kCalibrate, Mode::kLevitate, kNo, Mode::kCalibrate},
        Cell{Mode::kCalibrate, Mode::kIsolate, kNo, Mode::kCalibrate},
        Cell{Mode::kCalibrate, Mode::kCalibrate, kNo, Mode::kCalibrate},
        Cell{Mode::kCalibrate, Mode::kLocked, kRun, Mode::kLocking},
        Cell{Mode::kLocking, Mode::kLevitate, kNo, Mode::kLocking},
        Cell{Mode::kLocking, Mode::kIsolate, kNo, Mode::kLocking},
        Cell{Mode::kLocking, Mode::kCalibrate, kNo, Mode::kLocking},
        Cell{Mode::kLocking, Mode::kLocked, kRun, Mode::kLocking},
        Cell{Mode::kEmergencyLocked, Mode::kLevitate, kNo, Mode::kEmergencyLocked},  // ack-fault first
        Cell{Mode::kEmergencyLocked, Mode::kIsolate, kNo, Mode::kEmergencyLocked},
        Cell{Mode::kEmergencyLocked, Mode::kCalibrate, kNo, Mode::kEmergencyLocked},
        Cell{Mode::kEmergencyLocked, Mode::kLocked, kDone, Mode::kEmergencyLocked}),
    cell_name);

// The non-commandable and unknown values are rejected in every mode.
TEST(ModeTransitionTable, NonCommandModesAreRejectedInEveryModeAndChangeNothing) {
  for (Mode from : {Mode::kLocked, Mode::kLevitate, Mode::kIsolate, Mode::kCalibrate, Mode::kLocking,
                    Mode::kEmergencyLocked}) {
    for (Mode bad : {Mode::kLocking, Mode::kEmergencyLocked, static_cast<Mode>(6), static_cast<Mode>(0xFFFFFFFF)}) {
      std::uint64_t t = 0;
      ModeManager m = manager_in(from, t);
      const msg::ModeState before = m.state();
      const auto acks = m.handle(command(1, bad), t);
      ASSERT_EQ(acks.size(), 1u);
      EXPECT_EQ(acks[0].stage, AckStage::kRejected) << msg::to_string(from);
      EXPECT_EQ(m.state(), before);
    }
  }
}

// ACK_FAULT is accepted in EMERGENCY_LOCKED alone (emergency_lock_test.cpp);
// anywhere else it is rejected, naming the mode, and changes nothing.
TEST(ModeTransitionTable, AckFaultOutsideAnEmergencyLockIsRejectedInEveryMode) {
  for (Mode from : {Mode::kLocked, Mode::kLevitate, Mode::kIsolate, Mode::kCalibrate, Mode::kLocking}) {
    std::uint64_t t = 0;
    ModeManager m = manager_in(from, t);
    const msg::ModeState before = m.state();
    const auto acks = m.handle(ack_fault(1), t);
    ASSERT_EQ(acks.size(), 1u);
    EXPECT_EQ(acks[0].stage, AckStage::kRejected) << msg::to_string(from);
    EXPECT_EQ(acks[0].kind, msg::CommandKind::kAckFault);
    EXPECT_EQ(m.state(), before);
  }
}

TEST(ModeTransitionTable, UnknownCommandKindsAreRejectedInEveryModeAndChangeNothing) {
  for (Mode from : {Mode::kLocked, Mode::kLevitate, Mode::kIsolate, Mode::kCalibrate, Mode::kLocking,
                    Mode::kEmergencyLocked}) {
    std::uint64_t t = 0;
    ModeManager m = manager_in(from, t);
    const msg::ModeState before = m.state();
    auto cmd = command(1, Mode::kLocked);
    cmd.kind = static_cast<msg::CommandKind>(2);
    const auto acks = m.handle(cmd, t);
    ASSERT_EQ(acks.size(), 1u);
    EXPECT_EQ(acks[0].stage, AckStage::kRejected);
    EXPECT_NE(acks[0].reason.find("unknown command kind value 2"), std::string::npos) << acks[0].reason;
    EXPECT_EQ(m.state(), before);
  }
}
