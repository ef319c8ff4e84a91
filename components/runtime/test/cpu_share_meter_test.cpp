// The process CPU share every HealthStatus carries (process_cpu_percent).
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "mvip/runtime/clock.hpp"
#include "mvip/runtime/health_reporter.hpp"

using mvip::runtime::CpuShareMeter;

namespace {
constexpr std::uint64_t kS = 1'000'000'000;
}

TEST(CpuShareMeter, IsUnknownUntilTwoSamplesAPeriodApartThenTheShareOfOneCore) {
  CpuShareMeter m(kS);
  EXPECT_EQ(m.sample(10 * kS, 3 * kS), -1.0) << "one sample says nothing";
  EXPECT_EQ(m.sample(10 * kS + kS / 2, 3 * kS + kS / 4), -1.0) << "half a period is too short";
  EXPECT_DOUBLE_EQ(m.sample(11 * kS, 3 * kS + kS / 4), 25.0);
  EXPECT_DOUBLE_EQ(m.sample(12 * kS, 4 * kS + 3 * kS / 4), 150.0) << "two threads busy: above 100 %";
  EXPECT_DOUBLE_EQ(m.sample(12 * kS + 1, 5 * kS), 150.0) << "between periods the last figure stands";
}

TEST(CpuShareMeter, AClockGoingBackRestartsTheMeasurementInsteadOfWrapping) {
  CpuShareMeter m(kS);
  m.sample(10 * kS, 3 * kS);
  EXPECT_DOUBLE_EQ(m.sample(11 * kS, 3 * kS + kS / 2), 50.0);
  EXPECT_DOUBLE_EQ(m.sample(5 * kS, 4 * kS), 50.0) << "wall clock back: no figure from it";
  EXPECT_DOUBLE_EQ(m.sample(6 * kS, 4 * kS + kS / 10), 10.0);
}

// Burns 100 ms of this process's CPU (bounded by 10 s of wall time, so the
// test always ends), then the share is that CPU over the wall time it took.
TEST(CpuShareMeter, MeasuresThisProcessBurningCpu) {
  using mvip::runtime::monotonic_ns;
  using mvip::runtime::process_cpu_ns;
  CpuShareMeter m(kS / 100);
  const std::uint64_t wall0 = monotonic_ns(), cpu0 = process_cpu_ns();
  m.sample(wall0, cpu0);
  volatile double sink = 0;
  while (process_cpu_ns() - cpu0 < kS / 10 && monotonic_ns() - wall0 < 10 * kS) sink = sink + 1.0;
  const std::uint64_t wall1 = monotonic_ns(), cpu1 = process_cpu_ns();
  ASSERT_GE(cpu1 - cpu0, kS / 10) << "the process CPU clock advances while it computes";
  const double share = m.sample(wall1, cpu1);
  EXPECT_NEAR(share, 100.0 * static_cast<double>(cpu1 - cpu0) / static_cast<double>(wall1 - wall0), 1e-9);
  EXPECT_GT(share, 0.0);
  EXPECT_LE(share, 100.0 * std::thread::hardware_concurrency() * 1.05) << "no more than every core";
}
