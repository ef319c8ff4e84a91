// Each command completes exactly when its goal is observed: LEVITATE lifted
// off and settled for the hold time, ISOLATE compensating and settled,
// CALIBRATE's run converged and the floater settled back at the centre in
// LEVITATE (an aborted run fails at once), LOCK clamped with coils off.
#include <gtest/gtest.h>

#include "mode_test_support.hpp"
#include "mvip/health/mode_manager.hpp"

using namespace mvip;
using namespace mvip::health;
using msg::AckStage;
using msg::Mode;

namespace {

using namespace mvip::health::test;


// Feeds `o` every 100 ms over [t, t + span); returns the first ack produced.
std::optional<msg::CommandAck> feed(ModeManager& m, const PlatformObservation& o, std::uint64_t& t,
                                    std::uint64_t span_ns) {
  std::optional<msg::CommandAck> first;
  for (const std::uint64_t end = t + span_ns; t < end; t += 100 * kMs) {
    auto acks = m.update(o, t);
    if (!first && !acks.empty()) first = acks.front();
  }
  return first;
}

ModeManager levitating(std::uint64_t& t) {
  ModeManager m(settle_only());
  m.handle(command(100, Mode::kLevitate), t);
  feed(m, floating(), t, 700 * kMs);
  return m;
}

}  // namespace

TEST(ModeCommandGoals, LevitateCompletesOnlyAfterTheHoldTimeSettled) {
  ModeManager m(settle_only());
  std::uint64_t t = 0;
  m.handle(command(1, Mode::kLevitate), t);
  EXPECT_FALSE(feed(m, floating(), t, 500 * kMs)) << "0.4 s settled is shorter than the 0.5 s hold";
  const auto done = feed(m, floating(), t, 100 * kMs);
  ASSERT_TRUE(done);
  EXPECT_EQ(done->stage, AckStage::kCompleted);
  EXPECT_EQ(done->command_id, 1u);
  EXPECT_EQ(m.mode(), Mode::kLevitate);
  EXPECT_EQ(m.state().active_command_id, 0u);
}

TEST(ModeCommandGoals, ClampedFloaterAtTheCentreIsNotSettled) {
  ModeManager m(settle_only());
  std::uint64_t t = 0;
  m.handle(command(1, Mode::kLevitate), t);
  PlatformObservation clamped;  // pose zero, but still on the clamps
  clamped.estimate_valid = true;
  EXPECT_FALSE(feed(m, clamped, t, 2000 * kMs));
}

TEST(ModeCommandGoals, ExcursionBeyondTheExitBandRestartsTheHold) {
  ModeManager m(settle_only());
  std::uint64_t t = 0;
  m.handle(command(1, Mode::kLevitate), t);
  feed(m, floating(), t, 400 * kMs);
  feed(m, floating(120e-6), t, 200 * kMs);  // 120 um > the 100 um exit band, for 0.1 s
  EXPECT_FALSE(feed(m, floating(40e-6), t, 500 * kMs)) << "40 um is inside; hold restarted";
  EXPECT_TRUE(feed(m, floating(40e-6), t, 100 * kMs));
}

TEST(ModeCommandGoals, OneNoisyObservationDoesNotRestartTheHold) {
  ModeManager m(settle_only());
  std::uint64_t t = 0;
  m.handle(command(1, Mode::kLevitate), t);
  feed(m, floating(), t, 300 * kMs);
  feed(m, floating(300e-6), t, 100 * kMs);  // one observation far outside
  const auto done = feed(m, floating(), t, 200 * kMs);
  ASSERT_TRUE(done) << "the hold began at 0 and lasted";
  EXPECT_EQ(done->stage, AckStage::kCompleted);
}

TEST(ModeCommandGoals, IsolateRightAfterLevitateCompletedIsAcceptedDespiteANoisySample) {
  std::uint64_t t = 0;
  ModeManager m = levitating(t);
  m.update(floating(300e-6), t);  // the noisy sample seen once in CI, right after COMPLETED
  const auto acks = m.handle(command(2, Mode::kIsolate), t);
  ASSERT_EQ(acks.size(), 2u) << acks.front().reason;
  EXPECT_EQ(acks[1].stage, AckStage::kExecuting);
}

TEST(ModeCommandGoals, IsolateIsRefusedUntilSettled) {
  std::uint64_t t = 0;
  ModeManager m = levitating(t);
  m.update(floating(1e-3), t);  // 1 mm off the centre, for longer than the 50 ms exit persistence
  m.update(floating(1e-3), t += 100 * kMs);
  const auto acks = m.handle(command(2, Mode::kIsolate), t);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].stage, AckStage::kRejected);
  EXPECT_NE(acks[0].reason.find("not settled"), std::string::npos) << acks[0].reason;
  EXPECT_EQ(m.mode(), Mode::kLevitate);
}

TEST(ModeCommandGoals, IsolateCompletesWhenCompensatingAndSettled) {
  std::uint64_t t = 0;
  ModeManager m = levitating(t);
  ASSERT_EQ(m.handle(command(2, Mode::kIsolate), t).back().stage, AckStage::kExecuting);
  EXPECT_FALSE(feed(m, floating(), t, 1000 * kMs)) << "settled but compensation not active";
  auto o = floating();
  o.compensation_active = true;
  const auto done = feed(m, o, t, 600 * kMs);
  ASSERT_TRUE(done);
  EXPECT_EQ(done->stage, AckStage::kCompleted);
  EXPECT_EQ(m.mode(), Mode::kIsolate);
}

TEST(ModeCommandGoals, CalibrationConvergedReturnsToLevitateAndCompletesOnceSettledThere) {
  std::uint64_t t = 0;
  ModeManager m = levitating(t);
  m.handle(command(2, Mode::kCalibrate), t);
  auto o = floating();
  o.calibration = CalibrationProgress::kRunning;
  EXPECT_FALSE(feed(m, o, t, 1000 * kMs));
  o = floating(0.4e-3);  // where the sweep left the floater
  o.calibration = CalibrationProgress::kConverged;
  EXPECT_TRUE(m.update(o, t).empty()) << "converged, but not back at the centre yet";
  EXPECT_EQ(m.mode(), Mode::kLevitate);
  EXPECT_EQ(m.state().active_command_id, 2u);
  EXPECT_FALSE(feed(m, floating(0.2e-3), t, 1000 * kMs));
  EXPECT_FALSE(feed(m, floating(), t, 500 * kMs)) << "back, holding";
  const auto done = feed(m, floating(), t, 100 * kMs);
  ASSERT_TRUE(done);
  EXPECT_EQ(done->command_id, 2u);
  EXPECT_EQ(done->stage, AckStage::kCompleted);
  EXPECT_EQ(done->current_mode, Mode::kLevitate);
  // The ISOLATE an operator sends next is accepted first time.
  EXPECT_EQ(m.handle(command(3, Mode::kIsolate), t).back().stage, AckStage::kExecuting);
}

TEST(ModeCommandGoals, CalibrationAbortedReturnsToLevitateAndFailsWithTheReason) {
  std::uint64_t t = 0;
  ModeManager m = levitating(t);
  m.handle(command(2, Mode::kCalibrate), t);
  auto o = floating();
  o.calibration = CalibrationProgress::kAborted;
  o.calibration_detail = "RLS diverged";
  const auto acks = m.update(o, t);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].stage, AckStage::kFailed);
  EXPECT_EQ(acks[0].reason, "calibration aborted: RLS diverged");
  EXPECT_EQ(m.mode(), Mode::kLevitate);
}

TEST(ModeCommandGoals, LockCompletesWhenClampedWithCoilsOff) {
  std::uint64_t t = 0;
  ModeManager m = levitating(t);
  m.handle(command(2, Mode::kLocked), t);
  EXPECT_EQ(m.mode(), Mode::kLocking);
  auto o = floating();
  o.clamped = true;  // clamps closed but coils still driven
  EXPECT_FALSE(feed(m, o, t, 500 * kMs));
  EXPECT_EQ(m.mode(), Mode::kLocked);  // clamped: LOCKED, which switches the coils off
  o.coils_off = true;
  o.lifted_off = false;
  const auto acks = m.update(o, t);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].stage, AckStage::kCompleted);
  EXPECT_EQ(m.mode(), Mode::kLocked);
  auto events = m.take_events();
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back().code, 100u);
  EXPECT_EQ(events.back().text, "mode LOCKING -> LOCKED");
}

TEST(ModeCommandGoals, StateSeqAdvancesOnEveryChangeOnly) {
  ModeManager m(settle_only());
  const auto s0 = m.state();
  m.update(PlatformObservation{}, 5);
  EXPECT_EQ(m.state(), s0);
  m.set_coil_health(0xFE, 10);
  EXPECT_GT(m.state().seq, s0.seq);
  EXPECT_EQ(m.state().coil_health_mask, 0xFE);
  EXPECT_EQ(m.state().stamp_ns, 10u);
}

namespace {
// The floater inertially still while the stator shakes at the worst case
// (0.1 g at 3 Hz): 2.76 mm relative swing. Observed every 10 ms, as health does.
std::optional<msg::CommandAck> feed_shaken(ModeManager& m, bool compensating, std::uint64_t& t, std::uint64_t span_ns) {
  std::optional<msg::CommandAck> first;
  for (const std::uint64_t end = t + span_ns; t < end; t += 10 * kMs) {
    auto o = swinging(0.0, 2.76e-3, 3.0, static_cast<double>(t) * 1e-9);
    o.compensation_active = compensating;
    auto acks = m.update(o, t);
    if (!first && !acks.empty()) first = acks.front();
  }
  return first;
}

ModeManagerConfig with_slow_motion_filter() {
  ModeManagerConfig c;
  c.lift_off_follow_s = 0.0;
  return c;  // motion_cutoff_hz as shipped
}
}  // namespace

// The station shakes at the worst case: the floater lifted off in LEVITATE
// swings with it, centred, and an operator must still be able to isolate.
TEST(ModeCommandGoals, LevitateThenIsolateCompleteFirstTimeOnTheWorstCaseShake) {
  ModeManager m(with_slow_motion_filter());
  std::uint64_t t = 0;
  feed_shaken(m, false, t, 2000 * kMs);  // lifted off before the command: the filter has the swing
  m.handle(command(1, Mode::kLevitate), t);
  const auto levitated = feed_shaken(m, false, t, 10000 * kMs);
  ASSERT_TRUE(levitated);
  EXPECT_EQ(levitated->stage, AckStage::kCompleted) << levitated->reason;
  const auto accepted = m.handle(command(2, Mode::kIsolate), t);
  ASSERT_EQ(accepted.size(), 2u) << accepted.front().reason;
  EXPECT_EQ(accepted[1].stage, AckStage::kExecuting);
  const auto isolated = feed_shaken(m, true, t, 10000 * kMs);
  ASSERT_TRUE(isolated);
  EXPECT_EQ(isolated->stage, AckStage::kCompleted) << isolated->reason;
  EXPECT_EQ(m.mode(), Mode::kIsolate);
}
