#include "mvip/runtime/loop_statistics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>
#include <thread>
#include <vector>

using mvip::runtime::LatencyHistogram;
using mvip::runtime::LoopStatisticsTracker;

namespace {

constexpr std::uint64_t kPeriod = 500'000;  // 2 kHz
constexpr std::uint64_t kStart = 1'000'000'000;
constexpr std::uint64_t kCyclesPerSecond = LoopStatisticsTracker::kWindowNs / kPeriod;

std::uint64_t no_cpu() { return 0; }

// Cycle i of a perfect 2 kHz loop finishes at kStart + i periods.
void record_cycle(LoopStatisticsTracker& t, std::uint64_t i, std::uint64_t latency_ns) {
  const std::uint64_t done = kStart + i * kPeriod;
  t.record(done - latency_ns, done);
}

}  // namespace

TEST(LatencyHistogram, EveryBinHoldsItsValuesAndIsAtMostOnePointSixPercentWide) {
  for (std::uint64_t v = 0; v < (1ull << 30); v = v < 4096 ? v + 1 : v + v / 37) {
    const auto bin = LatencyHistogram::bin_of(v);
    const auto low = LatencyHistogram::bin_low_ns(bin), width = LatencyHistogram::bin_width_ns(bin);
    ASSERT_LE(low, v) << v;
    ASSERT_LT(v, low + width) << v;
    ASSERT_LE(static_cast<double>(width), std::max(1.0, static_cast<double>(low) / 64.0)) << v;
  }
  EXPECT_EQ(LatencyHistogram::bin_of(1ull << 40), LatencyHistogram::kBins - 1) << "longer than 1.07 s: the last bin";
}

TEST(LoopStatistics, CountsDeadlineMissesAgainstThePeriod) {
  LoopStatisticsTracker t(kPeriod, &no_cpu);
  for (std::uint64_t i = 0; i < 100; ++i) record_cycle(t, i, 100'000);  // 100 us latency
  record_cycle(t, 100, 600'000);                                         // 600 us: a miss
  const auto s = t.snapshot();
  EXPECT_EQ(s.cycles, 101u);
  EXPECT_EQ(s.deadline_misses, 1u);
  EXPECT_NEAR(s.latency_max_us, 600.0, 1e-9);
  EXPECT_EQ(s.last_second_end_ns, 0u) << "no second completed yet";
  EXPECT_EQ(s.last_second_cycles, 0u);
}

// Latencies drawn from a log-normal (median 200 us, long tail) over one
// second: the histogram's percentiles are within half a bin (0.8 %) of the
// exact order statistics.
TEST(LoopStatistics, LastSecondPercentilesMatchAKnownDistribution) {
  std::mt19937_64 rng(12);
  std::lognormal_distribution<double> latency_us(std::log(200.0), 0.6);
  LoopStatisticsTracker t(kPeriod, &no_cpu);
  std::vector<std::uint64_t> exact;
  for (std::uint64_t i = 0; i < kCyclesPerSecond; ++i) {
    const auto ns = static_cast<std::uint64_t>(latency_us(rng) * 1e3);
    exact.push_back(ns);
    record_cycle(t, i, ns);
  }
  record_cycle(t, kCyclesPerSecond, 1'000);  // the first cycle of the next second closes this one
  std::sort(exact.begin(), exact.end());
  auto quantile_us = [&](double p) {
    return static_cast<double>(exact[static_cast<std::size_t>(std::ceil(p * exact.size() - 1e-9)) - 1]) * 1e-3;
  };
  const auto s = t.snapshot();
  EXPECT_EQ(s.last_second_cycles, kCyclesPerSecond);
  EXPECT_EQ(s.last_second_misses, static_cast<std::uint32_t>(std::count_if(
                                      exact.begin(), exact.end(), [](std::uint64_t ns) { return ns > kPeriod; })));
  EXPECT_NEAR(s.last_second_p50_us, quantile_us(0.50), 0.008 * quantile_us(0.50));
  EXPECT_NEAR(s.last_second_p99_us, quantile_us(0.99), 0.008 * quantile_us(0.99));
  EXPECT_NEAR(s.last_second_p999_us, quantile_us(0.999), 0.008 * quantile_us(0.999));
  EXPECT_DOUBLE_EQ(s.last_second_max_us, static_cast<double>(exact.back()) * 1e-3);
  EXPECT_GT(s.last_second_p99_us, 2.0 * s.last_second_p50_us) << "the tail is seen, not averaged away";
}

TEST(LoopStatistics, TheWindowRollsOverEverySecondOfLoopTime) {
  LoopStatisticsTracker t(kPeriod, &no_cpu);
  std::uint64_t i = 0;
  for (; i < kCyclesPerSecond; ++i) record_cycle(t, i, 100'000);      // second 1: on time
  for (; i < 2 * kCyclesPerSecond; ++i) record_cycle(t, i, 600'000);  // second 2: every cycle late
  EXPECT_EQ(t.snapshot().last_second_misses, 0u) << "second 2 is not complete yet: second 1 is reported";
  EXPECT_EQ(t.snapshot().last_second_end_ns, kStart + LoopStatisticsTracker::kWindowNs);
  record_cycle(t, i++, 100'000);
  auto s = t.snapshot();
  EXPECT_EQ(s.last_second_end_ns, kStart + 2 * LoopStatisticsTracker::kWindowNs);
  EXPECT_EQ(s.last_second_cycles, kCyclesPerSecond);
  EXPECT_EQ(s.last_second_misses, kCyclesPerSecond);
  EXPECT_NEAR(s.last_second_p50_us, 600.0, 0.008 * 600.0);
  EXPECT_EQ(s.cycles, 2 * kCyclesPerSecond + 1);
  EXPECT_EQ(s.deadline_misses, kCyclesPerSecond);

  // A stall of 7 s: the next cycle closes the second that had data; the
  // windows stay on the one-second grid of the first cycle.
  const std::uint64_t after_stall = i + 7 * kCyclesPerSecond;
  record_cycle(t, after_stall, 100'000);
  s = t.snapshot();
  EXPECT_EQ(s.last_second_end_ns, kStart + 3 * LoopStatisticsTracker::kWindowNs);
  EXPECT_EQ(s.last_second_cycles, 1u);
  EXPECT_EQ(s.last_second_misses, 0u);
  for (std::uint64_t k = after_stall + 1; k <= (after_stall / kCyclesPerSecond + 1) * kCyclesPerSecond; ++k) {
    record_cycle(t, k, 100'000);
  }
  EXPECT_EQ(t.snapshot().last_second_end_ns,
            kStart + (after_stall / kCyclesPerSecond + 1) * LoopStatisticsTracker::kWindowNs);
}

namespace {
std::atomic<std::uint64_t> g_fake_cpu_ns{0};
std::uint64_t fake_cpu() { return g_fake_cpu_ns.load(); }
}  // namespace

TEST(LoopStatistics, LoopThreadCpuIsItsCpuTimeOverTheSecondOrUnknownIfTheThreadChanged) {
  g_fake_cpu_ns = 5'000'000'000;  // the thread's CPU clock at the first cycle
  LoopStatisticsTracker t(kPeriod, &fake_cpu);
  std::uint64_t i = 0;
  for (; i < kCyclesPerSecond; ++i) record_cycle(t, i, 100'000);
  g_fake_cpu_ns += 250'000'000;  // 0.25 s of CPU in that second
  record_cycle(t, i++, 100'000);
  EXPECT_NEAR(t.snapshot().loop_thread_cpu_percent, 25.0, 1e-9);

  for (; i < 2 * kCyclesPerSecond; ++i) record_cycle(t, i, 100'000);
  std::thread other([&] { record_cycle(t, i, 100'000); });  // another thread closes the window
  other.join();
  EXPECT_EQ(t.snapshot().loop_thread_cpu_percent, -1.0) << "two threads' clocks are not one loop's CPU";
}

// A writer at full speed and a reader snapshotting meanwhile: every snapshot
// must be one the writer left. Cycle i's latency is 600 us (a miss) in odd
// seconds and 100 us in even ones, so a snapshot's miss count follows from
// its cycle count, and its last second from the second before its last cycle.
// The writer runs until the reader has checked enough snapshots (bounded).
TEST(LoopStatistics, ConcurrentSnapshotsAreConsistent) {
  constexpr std::uint64_t kMinCycles = 4 * kCyclesPerSecond, kMaxCycles = 20'000 * kCyclesPerSecond;
  constexpr std::uint64_t kWantedChecks = 2000;
  auto late = [](std::uint64_t i) { return (i / kCyclesPerSecond) % 2 == 1; };
  auto misses_in_first = [&](std::uint64_t n) {
    const std::uint64_t full = n / kCyclesPerSecond, rest = n % kCyclesPerSecond;
    return full / 2 * kCyclesPerSecond + (full % 2 == 1 ? rest : 0);
  };
  LoopStatisticsTracker t(kPeriod, &no_cpu);
  std::atomic<bool> reader_started{false}, done{false}, abandon{false};
  std::atomic<std::uint64_t> with_window{0}, written{0};
  std::thread writer([&] {
    while (!reader_started) std::this_thread::yield();
    std::uint64_t i = 0;
    for (; !abandon && i < kMaxCycles && (i < kMinCycles || with_window < kWantedChecks); ++i) {
      record_cycle(t, i, late(i) ? 600'000 : 100'000);
    }
    written = i;
    done = true;
  });
  struct StopWriter {  // a failed ASSERT returns early: the writer still ends and is joined
    std::thread& writer;
    std::atomic<bool>& abandon;
    ~StopWriter() {
      abandon = true;
      if (writer.joinable()) writer.join();
    }
  } stop_writer{writer, abandon};
  reader_started = true;
  while (!done) {
    const auto s = t.snapshot();
    if (s.cycles == 0) continue;
    ASSERT_EQ(s.deadline_misses, misses_in_first(s.cycles)) << "cycles " << s.cycles;
    ASSERT_DOUBLE_EQ(s.latency_max_us, misses_in_first(s.cycles) > 0 ? 600.0 : 100.0) << "cycles " << s.cycles;
    const std::uint64_t second_of_last = (s.cycles - 1) / kCyclesPerSecond;
    if (second_of_last == 0) {
      ASSERT_EQ(s.last_second_end_ns, 0u);
      continue;
    }
    const std::uint64_t reported = second_of_last - 1;
    ASSERT_EQ(s.last_second_end_ns, kStart + (reported + 1) * LoopStatisticsTracker::kWindowNs);
    ASSERT_EQ(s.last_second_cycles, kCyclesPerSecond);
    const bool was_late = reported % 2 == 1;
    ASSERT_EQ(s.last_second_misses, was_late ? kCyclesPerSecond : 0u);
    ASSERT_NEAR(s.last_second_max_us, was_late ? 600.0 : 100.0, 1e-9);
    ASSERT_NEAR(s.last_second_p50_us, was_late ? 600.0 : 100.0, 0.008 * 600.0);
    ++with_window;
  }
  writer.join();
  EXPECT_EQ(t.snapshot().cycles, written.load());
  EXPECT_GE(with_window.load(), kWantedChecks) << "the reader must have overlapped the writer";
}

TEST(LoopStatistics, JitterIsZeroForAPerfectPeriodAndGrowsWithDeviation) {
  LoopStatisticsTracker perfect(kPeriod, &no_cpu);
  for (std::uint64_t i = 1; i <= 10; ++i) perfect.record(i * kPeriod, i * kPeriod);
  EXPECT_DOUBLE_EQ(perfect.snapshot().period_jitter_rms_us, 0.0);

  LoopStatisticsTracker jittery(kPeriod, &no_cpu);
  std::uint64_t now = 0;
  for (int i = 0; i < 10; ++i) {
    now += (i % 2) ? 510'000 : 490'000;  // +/- 10 us
    jittery.record(now, now);
  }
  EXPECT_NEAR(jittery.snapshot().period_jitter_rms_us, 10.0, 1e-6);
}

TEST(LoopStatistics, RejectsZeroPeriodAndSurvivesClockSteppingBack) {
  EXPECT_THROW(LoopStatisticsTracker(0), std::invalid_argument);
  EXPECT_THROW(LoopStatisticsTracker(kPeriod, nullptr), std::invalid_argument);
  LoopStatisticsTracker t(kPeriod, &no_cpu);
  t.record(2'000, 1'000);  // output "before" input
  EXPECT_EQ(t.snapshot().latency_max_us, 0.0);
  EXPECT_EQ(t.snapshot().cycles, 1u);
}
