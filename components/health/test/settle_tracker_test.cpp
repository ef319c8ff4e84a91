// Settled with hysteresis (docs/operations.md, "Settled"): a hold starts in
// the entry band, lasts while the floater stays in the exit band (2x), and
// ends only after 50 ms beyond it; one noisy sample never restarts it. On a
// quiet stator the bands apply to the motion as measured; on a shaken one to
// the slow motion (below 0.4 Hz): a floater swinging with the worst-case shake
// around the centre settles, one swinging around an offset, drifting, or
// swinging near the stroke guard does not.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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

// The hysteresis alone, without the slow-motion filter.
SettledThresholds instant() {
  SettledThresholds t;
  t.motion_cutoff_hz = 0.0;
  return t;
}

enum class Stator { kQuiet, kShaking };

// Relative motion x = offset + amplitude sin(2 pi f t) along x, fed every 10
// ms over [t, t + span). kShaking: the swing is the stator's under an
// inertially still floater, and its accelerometers read that shake.
bool feed_swing(SettleTracker& s, double offset_m, double amplitude_m, double f_hz, std::uint64_t& t,
                std::uint64_t span_ns, Stator stator = Stator::kShaking) {
  for (const std::uint64_t end = t + span_ns; t < end; t += kStep) {
    s.observe(swinging(offset_m, amplitude_m, f_hz, static_cast<double>(t) * 1e-9, stator == Stator::kShaking), t);
  }
  return s.settled();
}

// `o` at time t on a stator shaking at 50 Hz, +-10 mm/s^2 (4x the threshold).
PlatformObservation on_shaken_stator(PlatformObservation o, std::uint64_t t) {
  o.stator_accel(0) = (t / kStep) % 2 ? 0.01 : -0.01;
  return o;
}

// Feeds `o` on a shaking stator every 10 ms over [t, t + span); returns settled() after the last.
bool feed_shaken(SettleTracker& s, const PlatformObservation& o, std::uint64_t& t, std::uint64_t span_ns) {
  for (const std::uint64_t end = t + span_ns; t < end; t += kStep) s.observe(on_shaken_stator(o, t), t);
  return s.settled();
}

constexpr double kShakeM = 2.76e-3;  // 0.1 g at 3 Hz, relative to an inertially still floater
constexpr double kShakeHz = 3.0;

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
  SettleTracker s{instant()};
  std::uint64_t t = 0;
  feed(s, floating(), t, 300 * kMs);
  s.observe(moving(5e-3), t);  // one velocity sample 25x its bound, far outside the exit band
  t += kStep;
  EXPECT_TRUE(feed(s, floating(), t, 200 * kMs)) << "the hold ran on from its start";
}

TEST(SettleTracker, ANoisySampleAfterSettlingKeepsItSettled) {
  SettleTracker s{instant()};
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
  SettleTracker s{instant()};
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
  SettledThresholds strict = instant();
  strict.exit_factor = 1.0;
  strict.exit_persist_s = 0.0;
  SettleTracker s{strict};
  std::uint64_t t = 0;
  feed(s, floating(), t, 300 * kMs);
  s.observe(floating(60e-6), t);
  t += kStep;
  EXPECT_FALSE(feed(s, floating(), t, 200 * kMs));
}

TEST(SettleTracker, OnAQuietStatorTheMotionIsJudgedAsMeasured) {
  SettleTracker s{SettledThresholds{}};
  std::uint64_t t = 0;
  ASSERT_TRUE(feed(s, floating(), t, 600 * kMs));
  EXPECT_FALSE(feed(s, floating(150e-6), t, 60 * kMs)) << "50 ms beyond the exit band ends the hold, unfiltered";
  EXPECT_FALSE(s.judging_slow_motion());
}

TEST(SettleTracker, OnAShakenStatorAnOffsetThatLastsEndsTheHoldOnceTheSlowMotionLeavesTheExitBand) {
  SettleTracker s{SettledThresholds{}};
  std::uint64_t t = 0;
  ASSERT_TRUE(feed_shaken(s, floating(), t, 600 * kMs));
  EXPECT_TRUE(s.judging_slow_motion());
  // 150 um through three 0.4 Hz stages: ~20 um after 0.5 s, past 100 um after ~1.3 s.
  EXPECT_TRUE(feed_shaken(s, floating(150e-6), t, 500 * kMs)) << "a half-second offset is smoothed";
  EXPECT_FALSE(feed_shaken(s, floating(150e-6), t, 1500 * kMs)) << "an offset that lasts is not settled";
}

TEST(SettleTracker, TheWorstCaseShakeAroundTheCentreSettlesAndStaysSettled) {
  SettleTracker s{SettledThresholds{}};
  std::uint64_t t = 0;
  // The filter starts at the first sample (52 mm/s): it takes ~5 s to shed that.
  EXPECT_TRUE(feed_swing(s, 0.0, kShakeM, kShakeHz, t, 8000 * kMs));
  for (int i = 0; i < 500; ++i) {  // 5 s more, settled at every step
    ASSERT_TRUE(feed_swing(s, 0.0, kShakeM, kShakeHz, t, kStep)) << "unsettled at " << t * 1e-9 << " s";
  }
}

TEST(SettleTracker, TheShakeAroundAnOffsetNeverSettles) {
  SettleTracker s{SettledThresholds{}};
  std::uint64_t t = 0;
  EXPECT_FALSE(feed_swing(s, 0.2e-3, kShakeM, kShakeHz, t, 15000 * kMs));
}

TEST(SettleTracker, ADriftBelowTheCutoffNeverSettles) {
  SettleTracker s{SettledThresholds{}};
  std::uint64_t t = 0;
  EXPECT_FALSE(feed_swing(s, 0.0, 0.3e-3, 0.1, t, 20000 * kMs));
}

TEST(SettleTracker, ASwingNearTheStrokeGuardNeverSettles) {
  SettleTracker s{SettledThresholds{}};
  std::uint64_t t = 0;
  // 3.8 mm at 3 Hz: beyond the 3.5 mm margin for ~40 ms of each half swing,
  // shorter than the exit persistence, yet never settled.
  EXPECT_FALSE(feed_swing(s, 0.0, 3.8e-3, kShakeHz, t, 15000 * kMs));
}

TEST(SettleTracker, WithoutTheFilterTheShakeNeverSettles) {
  SettleTracker s{instant()};
  std::uint64_t t = 0;
  EXPECT_FALSE(feed_swing(s, 0.0, kShakeM, kShakeHz, t, 15000 * kMs)) << "the test's shake would prove nothing";
}

TEST(SlowMotionFilter, StartsAtTheFirstSampleNotAtZero) {
  SlowMotionFilter f(0.4);
  EXPECT_DOUBLE_EQ(f.filter(floating(1e-3), 0).pose(0), 1e-3) << "an off-centre floater never looks centred";
  EXPECT_NEAR(f.filter(floating(1e-3), 10 * kMs).pose(0), 1e-3, 1e-12);
}

TEST(SlowMotionFilter, AttenuatesTheWorstCaseShakeByThreeStages) {
  SlowMotionFilter f(0.4);
  const double w = 2.0 * std::numbers::pi * kShakeHz;
  double peak = 0.0;
  for (std::uint64_t t = 0; t < 30000 * kMs; t += kStep) {
    const double x = kShakeM * std::sin(w * static_cast<double>(t) * 1e-9);
    const double slow = f.filter(floating(x), t).pose(0);
    if (t > 20000 * kMs) peak = std::max(peak, std::abs(slow));
  }
  // |H(3 Hz)| = (1 + (3 / 0.4)^2)^(-3/2) = 1/433: 6.4 um (discrete, 100 Hz: a little more).
  EXPECT_NEAR(peak, kShakeM / 433.0, 1.5e-6);
}

TEST(SettleTracker, OnAShakenStatorTheVelocityEstimatesNoiseIsNotJudgedItsSlowPositionIs) {
  SettleTracker s{SettledThresholds{}};
  std::uint64_t t = 0;
  for (int i = 0; i < 100; ++i, t += kStep) s.observe(on_shaken_stator(moving(i % 2 ? 2e-3 : -2e-3), t), t);
  EXPECT_TRUE(s.settled()) << "a centred floater with a noisy (+-2 mm/s) velocity estimate";
}

TEST(SettleTracker, OnAQuietStatorTheLoopsRingingIsSeenInFull) {
  SettleTracker s{SettledThresholds{}};
  std::uint64_t t = 0;
  // 120 um at 0.6 Hz: past the 100 um exit band, as measured (filtered it would read ~20 um).
  EXPECT_FALSE(feed_swing(s, 0.0, 120e-6, 0.6, t, 15000 * kMs, Stator::kQuiet));
}

TEST(SettleTracker, OnAShakenStatorTheLoopsRingingAtItsCrossoverIsSeenAttenuated) {
  SettleTracker s{SettledThresholds{}};
  std::uint64_t t = 0;
  // 0.6 Hz passes the 0.4 Hz stages at 1/5.9: a 0.8 mm ringing reads ~136 um,
  // past the exit band (the price of settling on a shaken stator: a ringing
  // under ~0.6 mm at the crossover keeps a hold, small against the stroke).
  // The accelerometers read a stator shaking with 0.1 g at 3 Hz meanwhile.
  const double w = 2.0 * std::numbers::pi * 0.6, ws = 2.0 * std::numbers::pi * kShakeHz;
  for (const std::uint64_t end = 15000 * kMs; t < end; t += kStep) {
    const double ts = static_cast<double>(t) * 1e-9;
    auto o = floating(0.8e-3 * std::sin(w * ts));
    o.stator_accel(0) = kShakeM * ws * ws * std::sin(ws * ts);
    s.observe(o, t);
  }
  EXPECT_TRUE(s.judging_slow_motion());
  EXPECT_FALSE(s.settled());
}

TEST(StatorShakeDetector, TheWorstCaseShakesTheMicroVibrationAndTheQuantisationDoNot) {
  const auto shaken_after = [](double accel_amplitude, double f_hz) {
    StatorShakeDetector d{SettledThresholds{}.shaken_accel_rms_mps2, SettledThresholds{}.shake_window_s};
    const double w = 2.0 * std::numbers::pi * f_hz;
    for (std::uint64_t t = 0; t < 5000 * kMs; t += kStep)
      d.observe(core::Vec3(accel_amplitude * std::sin(w * static_cast<double>(t) * 1e-9), 0, 0), t);
    return d.shaken();
  };
  EXPECT_TRUE(shaken_after(0.981, 3.0)) << "0.1 g at 3 Hz";
  EXPECT_FALSE(shaken_after(1.96e-3, 3.0)) << "0.2 mg at 3 Hz, the cycling test's vibration";
  EXPECT_FALSE(shaken_after(3e-4, 40.0)) << "the accelerometers' quantisation";
}

TEST(StatorShakeDetector, AConstantAccelerationIsNotAShake) {
  StatorShakeDetector d{SettledThresholds{}.shaken_accel_rms_mps2, SettledThresholds{}.shake_window_s};
  for (std::uint64_t t = 0; t < 5000 * kMs; t += kStep) d.observe(core::Vec3(0, 0, 9.81), t);  // a ground test
  EXPECT_FALSE(d.shaken());
  const double w = 2.0 * std::numbers::pi * 3.0;
  for (std::uint64_t t = 5000 * kMs; t < 8000 * kMs; t += kStep)
    d.observe(core::Vec3(0.981 * std::sin(w * static_cast<double>(t) * 1e-9), 0, 9.81), t);
  EXPECT_TRUE(d.shaken()) << "the worst case on top of 1 g";
}
