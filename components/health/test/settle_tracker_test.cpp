// Settled with hysteresis (docs/operations.md, "Settled"): a hold starts in
// the entry band, lasts while the floater stays in the exit band (2x), and
// ends only after 50 ms beyond it; one noisy sample never restarts it.
#include <gtest/gtest.h>

#include "mode_test_support.hpp"
#include "mvip/health/settle_tracker.hpp"

using namespace mvip;
using namespace mvip::health;

namespace {

using namespace mvip::health::test;

constexpr std::uint64_t kStep = 10 * kMs;  // health observes at 100 Hz

// Feeds `o` every 10 ms over [t, t + span); returns settled() after the last.
bool feed(SettleTracker& s, const PlatformObservation& o, std::uint64_t& t, std::uint64_t span_ns) {
  for (const std::uint64_t end = t + span_ns; t < end; t += kStep) s.observe(o, t);
  return s.settled();
}

PlatformObservation moving(double v_mps) {
  auto o = floating();
  o.velocity(0) = v_mps;
  return o;
}

}  // namespace

TEST(SettleTracker, SettlesAfterTheHoldInsideTheEntryBand) {
  SettleTracker s{SettledThresholds{}};
  std::uint64_t t = 0;
  EXPECT_FALSE(feed(s, floating(), t, 490 * kMs));
  EXPECT_TRUE(feed(s, floating(), t, 20 * kMs));
}

TEST(SettleTracker, TheExitBandAloneDoesNotStartAHold) {
  SettleTracker s{SettledThresholds{}};
  std::uint64_t t = 0;
  EXPECT_FALSE(feed(s, floating(80e-6), t, 2000 * kMs)) << "80 um: inside the exit band, outside the entry band";
}

TEST(SettleTracker, OneNoisySampleDoesNotRestartTheHold) {
  SettleTracker s{SettledThresholds{}};
  std::uint64_t t = 0;
  feed(s, floating(), t, 300 * kMs);
  s.observe(moving(5e-3), t);  // one velocity sample 25x its bound, far outside the exit band
  t += kStep;
  EXPECT_TRUE(feed(s, floating(), t, 200 * kMs)) << "the hold ran on from its start";
}

TEST(SettleTracker, ANoisySampleAfterSettlingKeepsItSettled) {
  SettleTracker s{SettledThresholds{}};
  std::uint64_t t = 0;
  ASSERT_TRUE(feed(s, floating(), t, 600 * kMs));
  EXPECT_TRUE(s.observe(moving(5e-3), t));
  EXPECT_TRUE(feed(s, floating(), t, 10 * kMs));
}

TEST(SettleTracker, WanderingInsideTheExitBandKeepsTheHold) {
  SettleTracker s{SettledThresholds{}};
  std::uint64_t t = 0;
  feed(s, floating(), t, 200 * kMs);
  EXPECT_TRUE(feed(s, floating(90e-6), t, 400 * kMs)) << "90 um < 100 um exit band: the hold lasts";
}

TEST(SettleTracker, AnExcursionBeyondTheExitBandForThePersistenceEndsTheHold) {
  SettleTracker s{SettledThresholds{}};
  std::uint64_t t = 0;
  ASSERT_TRUE(feed(s, floating(), t, 600 * kMs));
  EXPECT_TRUE(feed(s, floating(150e-6), t, 50 * kMs)) << "40 ms beyond: not yet persistent";
  EXPECT_FALSE(feed(s, floating(150e-6), t, 10 * kMs)) << "50 ms beyond: the hold ends";
  EXPECT_FALSE(feed(s, floating(), t, 490 * kMs)) << "a fresh hold from the return";
  EXPECT_TRUE(feed(s, floating(), t, 20 * kMs));
}

TEST(SettleTracker, AnInvalidEstimateCountsAsOutside) {
  SettleTracker s{SettledThresholds{}};
  std::uint64_t t = 0;
  ASSERT_TRUE(feed(s, floating(), t, 600 * kMs));
  PlatformObservation blind = floating();
  blind.estimate_valid = false;
  EXPECT_FALSE(feed(s, blind, t, 60 * kMs));
}

TEST(SettleTracker, AClockStepBackRestartsTheHold) {
  SettleTracker s{SettledThresholds{}};
  std::uint64_t t = 1000 * kMs;
  ASSERT_TRUE(feed(s, floating(), t, 600 * kMs));
  t = 0;
  EXPECT_FALSE(feed(s, floating(), t, 100 * kMs));
}

TEST(SettleTracker, WithoutHysteresisOneSampleRestartsAsBefore) {
  SettledThresholds strict;
  strict.exit_factor = 1.0;
  strict.exit_persist_s = 0.0;
  SettleTracker s{strict};
  std::uint64_t t = 0;
  feed(s, floating(), t, 300 * kMs);
  s.observe(floating(60e-6), t);
  t += kStep;
  EXPECT_FALSE(feed(s, floating(), t, 200 * kMs));
}
