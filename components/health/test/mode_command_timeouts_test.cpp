// A command whose goal is not reached by its deadline FAILS with the reason,
// and the platform falls back to the nearest safe mode.
#include <gtest/gtest.h>

#include "mode_test_support.hpp"
#include "mvip/health/mode_manager.hpp"

using namespace mvip;
using namespace mvip::health;
using msg::AckStage;
using msg::Mode;

namespace {

using namespace mvip::health::test;

constexpr std::uint64_t kS = 1'000'000'000;

ModeManager levitating(std::uint64_t& t) {
  ModeManager m(settle_only());
  m.handle(command(100, Mode::kLevitate), t);
  for (int i = 0; i < 7; ++i, t += 100 * kMs) m.update(floating(), t);
  return m;
}

}  // namespace

TEST(ModeCommandTimeouts, DefaultTimeoutsAreTheDocumentedOnes) {
  const ModeTimeouts d;
  EXPECT_EQ(d.levitate_s, 10.0);
  EXPECT_EQ(d.isolate_s, 10.0);
  EXPECT_EQ(d.calibrate_s, 300.0);
  EXPECT_EQ(d.lock_s, 10.0);
  EXPECT_EQ(d.max_timeout_s, 600.0);
  ModeManager m(settle_only());
  m.handle(command(1, Mode::kLevitate), 5 * kS);
  EXPECT_EQ(m.deadline_ns(), 15 * kS);
}

TEST(ModeCommandTimeouts, LevitateFailsAtItsDeadlineThenLocksUnderControl) {
  ModeManager m(settle_only());
  m.handle(command(1, Mode::kLevitate, 2.0), 0);
  const PlatformObservation still_clamped;
  EXPECT_TRUE(m.update(still_clamped, 2 * kS - 1).empty());
  const auto acks = m.update(still_clamped, 2 * kS);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].stage, AckStage::kFailed);
  EXPECT_NE(acks[0].reason.find("LEVITATE goal not reached within 2 s"), std::string::npos) << acks[0].reason;
  EXPECT_NE(acks[0].reason.find("lifted off: no"), std::string::npos) << acks[0].reason;
  EXPECT_EQ(m.mode(), Mode::kLocking);
  EXPECT_EQ(m.state().active_command_id, 0u);
  // The uncommanded LOCKING ends LOCKED as soon as the clamps hold (they already do).
  EXPECT_TRUE(m.update(still_clamped, 2 * kS + 1).empty());
  EXPECT_EQ(m.mode(), Mode::kLocked);
}

TEST(ModeCommandTimeouts, IsolateTimeoutFallsBackToLevitate) {
  std::uint64_t t = 0;
  ModeManager m = levitating(t);
  m.handle(command(2, Mode::kIsolate, 1.0), t);
  const auto acks = m.update(floating(), t + kS);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].stage, AckStage::kFailed);
  EXPECT_NE(acks[0].reason.find("compensation: no"), std::string::npos) << acks[0].reason;
  EXPECT_EQ(m.mode(), Mode::kLevitate);
}

TEST(ModeCommandTimeouts, CalibrateTimeoutAbortsTheRunToLevitate) {
  std::uint64_t t = 0;
  ModeManager m = levitating(t);
  m.handle(command(2, Mode::kCalibrate), t);
  auto o = floating();
  o.calibration = CalibrationProgress::kRunning;
  EXPECT_TRUE(m.update(o, t + 300 * kS - 1).empty());
  const auto acks = m.update(o, t + 300 * kS);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].stage, AckStage::kFailed);
  EXPECT_EQ(m.mode(), Mode::kLevitate);
}

TEST(ModeCommandTimeouts, LockTimeoutClampsAsAnEmergency) {
  std::uint64_t t = 0;
  ModeManager m = levitating(t);
  m.handle(command(2, Mode::kLocked, 3.0), t);
  m.take_events();
  const auto acks = m.update(floating(), t + 3 * kS);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].stage, AckStage::kFailed);
  EXPECT_EQ(m.mode(), Mode::kEmergencyLocked);
  const auto events = m.take_events();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1].code, 400u);
  EXPECT_EQ(events[1].severity, msg::Severity::kCritical);
}

TEST(ModeCommandTimeouts, UncommandedLockingThatNeverClampsEndsEmergencyLocked) {
  ModeManager m(settle_only());
  m.handle(command(1, Mode::kLevitate, 1.0), 0);
  m.update(floating(1e-3), kS);  // never settles: FAILED, LOCKING
  ASSERT_EQ(m.mode(), Mode::kLocking);
  EXPECT_EQ(m.deadline_ns(), kS + 10 * kS);
  m.update(floating(1e-3), 11 * kS - 1);
  EXPECT_EQ(m.mode(), Mode::kLocking);
  m.update(floating(1e-3), 11 * kS);
  EXPECT_EQ(m.mode(), Mode::kEmergencyLocked);
}

TEST(ModeCommandTimeouts, GoalReachedAtTheDeadlineCompletes) {
  ModeManager m(settle_only());
  m.handle(command(1, Mode::kLevitate, 0.5), 0);
  std::vector<msg::CommandAck> acks;
  for (std::uint64_t t = 0; t <= 500 * kMs; t += 100 * kMs) acks = m.update(floating(), t);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].stage, AckStage::kCompleted);
}
