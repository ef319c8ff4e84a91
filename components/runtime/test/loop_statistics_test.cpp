#include "mvip/runtime/loop_statistics.hpp"

#include <gtest/gtest.h>

using mvip::runtime::LoopStatisticsTracker;

TEST(LoopStatistics, CountsDeadlineMissesAgainstThePeriod) {
  LoopStatisticsTracker t(500'000);  // 2 kHz
  std::uint64_t now = 1'000'000;
  for (int i = 0; i < 100; ++i, now += 500'000) t.record(now - 100'000, now);  // 100 us latency
  t.record(now - 600'000, now);                                                 // 600 us: a miss
  const auto s = t.snapshot();
  EXPECT_EQ(s.cycles, 101u);
  EXPECT_EQ(s.deadline_misses, 1u);
  EXPECT_NEAR(s.latency_p50_us, 100.0, 1e-3);
  EXPECT_NEAR(s.latency_max_us, 600.0, 1e-3);
}

TEST(LoopStatistics, PercentilesFollowTheDistribution) {
  LoopStatisticsTracker t(500'000);
  for (std::uint64_t i = 1; i <= 1000; ++i) t.record(0, i * 1000);  // latencies 1..1000 us
  const auto s = t.snapshot();
  EXPECT_NEAR(s.latency_p50_us, 500.0, 1e-3);
  EXPECT_NEAR(s.latency_p99_us, 990.0, 1e-3);
}

TEST(LoopStatistics, JitterIsZeroForAPerfectPeriodAndGrowsWithDeviation) {
  LoopStatisticsTracker perfect(500'000);
  for (std::uint64_t i = 1; i <= 10; ++i) perfect.record(i * 500'000, i * 500'000);
  EXPECT_DOUBLE_EQ(perfect.snapshot().period_jitter_rms_us, 0.0);

  LoopStatisticsTracker jittery(500'000);
  std::uint64_t now = 0;
  for (int i = 0; i < 10; ++i) {
    now += (i % 2) ? 510'000 : 490'000;  // +/- 10 us
    jittery.record(now, now);
  }
  EXPECT_NEAR(jittery.snapshot().period_jitter_rms_us, 10.0, 1e-6);
}

TEST(LoopStatistics, RejectsZeroPeriodAndSurvivesClockSteppingBack) {
  EXPECT_THROW(LoopStatisticsTracker(0), std::invalid_argument);
  LoopStatisticsTracker t(500'000);
  t.record(2'000, 1'000);  // output "before" input
  EXPECT_EQ(t.snapshot().latency_max_us, 0.0);
}
