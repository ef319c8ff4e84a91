// LEVITATE waits for the lift-off's stator following to fade out: control
// releases the floater following the stator and fades that out over
// lift_off_follow_s (core::kLiftOffFollowFadeS); LEVITATE completes only once
// the floater has been lifted off that long and has then been settled for the
// hold, so ISOLATE and CALIBRATE, which start from a completed LEVITATE, never
// inherit the following (docs/operations.md, "Lift-off").
#include <gtest/gtest.h>

#include "mode_test_support.hpp"
#include "mvip/core/lift_off.hpp"
#include "mvip/health/mode_manager.hpp"

using namespace mvip;
using namespace mvip::health;
using namespace mvip::health::test;
using msg::AckStage;
using msg::Mode;

namespace {

// Feeds `o` every 10 ms (health's rate) until an ack or `end_ns`; returns the time of the first ack.
std::optional<std::uint64_t> first_ack(ModeManager& m, const PlatformObservation& o, std::uint64_t& t,
                                       std::uint64_t end_ns) {
  for (; t < end_ns; t += 10 * kMs) {
    if (!m.update(o, t).empty()) return t;
  }
  return std::nullopt;
}

// At `expected_ns`, or the next observation (the seconds are doubles).
void expect_at(std::uint64_t got_ns, std::uint64_t expected_ns) {
  EXPECT_GE(got_ns, expected_ns);
  EXPECT_LE(got_ns, expected_ns + 10 * kMs);
}

}  // namespace

TEST(LiftOffFollow, TheDefaultWaitIsControlsFade) {
  EXPECT_EQ(ModeManagerConfig{}.lift_off_follow_s, core::kLiftOffFollowFadeS);
  EXPECT_EQ(core::kLiftOffFollowFadeS, 3.0) << "docs/operations.md and docs/algorithms/control.md give 3 s";
}

TEST(LiftOffFollow, LevitateCompletesAHoldAfterTheFadeNotBefore) {
  ModeManager m;
  std::uint64_t t = 0;
  m.handle(command(1, Mode::kLevitate), t);
  const auto done = first_ack(m, floating(), t, 10'000 * kMs);
  ASSERT_TRUE(done);
  // Settled from the first observation, yet the hold counts from the end of the fade.
  expect_at(*done, 3500 * kMs);
  EXPECT_EQ(m.mode(), Mode::kLevitate);
}

TEST(LiftOffFollow, TheWaitCountsFromTheObservedLiftOffNotFromTheCommand) {
  ModeManager m;
  std::uint64_t t = 0;
  m.handle(command(1, Mode::kLevitate), t);
  PlatformObservation clamped = floating();
  clamped.clamped = true;
  clamped.lifted_off = false;
  ASSERT_FALSE(first_ack(m, clamped, t, 1000 * kMs)) << "still on the clamps";
  const auto done = first_ack(m, floating(), t, 10'000 * kMs);
  ASSERT_TRUE(done);
  expect_at(*done, 4500 * kMs);  // lifted off at 1 s: 3 s fade, 0.5 s hold
}

TEST(LiftOffFollow, TouchingDownRestartsTheWait) {
  ModeManager m;
  std::uint64_t t = 0;
  m.handle(command(1, Mode::kLevitate), t);
  ASSERT_FALSE(first_ack(m, floating(), t, 2000 * kMs));
  PlatformObservation contact = floating();
  contact.lifted_off = false;  // on an end stop: not lifted off
  m.update(contact, t);
  t += 10 * kMs;
  const auto done = first_ack(m, floating(), t, 10'000 * kMs);
  ASSERT_TRUE(done);
  expect_at(*done, 2010 * kMs + 3500 * kMs);
}

// Control fades the following out over frames, not wall time: in lock-step
// simulation on a loaded machine the platform runs at a fraction of real
// time, and a wait timed by health's clock ended while control still followed.
TEST(LiftOffFollow, TheWaitRunsOnThePlatformsClockNotHealths) {
  ModeManager m;
  std::uint64_t t = 0;
  m.handle(command(1, Mode::kLevitate, 30.0), t);
  PlatformObservation o = floating();
  std::optional<std::uint64_t> done;
  for (; t < 20'000 * kMs && !done; t += 10 * kMs) {
    o.platform_s = static_cast<double>(t) * 1e-9 / 3.0;  // a third of real time
    if (!m.update(o, t).empty()) done = t;
  }
  ASSERT_TRUE(done);
  expect_at(*done, 9000 * kMs + 500 * kMs);  // 3 s of platform time = 9 s of wall time, then the 0.5 s hold
}

TEST(LiftOffFollow, ATimedOutLevitateSaysTheFollowingHadNotFaded) {
  ModeManager m;
  std::uint64_t t = 0;
  m.handle(command(1, Mode::kLevitate, 2.0), t);
  std::vector<msg::CommandAck> acks;
  for (; t <= 2000 * kMs && acks.empty(); t += 10 * kMs) acks = m.update(floating(), t);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].stage, AckStage::kFailed);
  EXPECT_NE(acks[0].reason.find("lift-off following faded: no"), std::string::npos) << acks[0].reason;
}

TEST(LiftOffFollow, ANegativeWaitIsRefused) {
  ModeManagerConfig c;
  c.lift_off_follow_s = -1.0;
  EXPECT_THROW(ModeManager{c}, std::invalid_argument);
}
