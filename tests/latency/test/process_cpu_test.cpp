#include "process_cpu.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>

#include "latency_samples.hpp"

namespace mvip::latency {
namespace {

TEST(ProcessCpu, TicksAreUserPlusSystemCountedAfterTheCommandName) {
  // a command name with a space and a ')' must not shift the fields
  const std::string stat = "4242 (mvip host) x) S 1 4242 4242 0 -1 4194560 1 0 0 0 120 35 0 0 20 0 9 0 100 0 0";
  EXPECT_EQ(cpu_ticks_from_stat(stat), 155u);
  EXPECT_FALSE(cpu_ticks_from_stat("no parenthesis here").has_value());
  EXPECT_FALSE(cpu_ticks_from_stat("1 (x) S 1 2 3").has_value());  // too short
}

TEST(ProcessCpu, MeasuresABusyProcessAndReportsAGoneOne) {
  ProcessCpuMeter meter;
  meter.watch("self=" + std::to_string(::getpid()));
  meter.watch("gone=999999999");
  meter.start();
  const auto start = std::chrono::steady_clock::now();
  volatile double sink = 0;
  while (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(300)) sink = sink + 1.0;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto cpu = meter.stop(seconds);
  ASSERT_EQ(cpu.size(), 2u);
  EXPECT_EQ(cpu[0].name, "self");
  EXPECT_GT(cpu[0].percent_of_one_core, 10.0);  // it spun the whole time (a loaded machine still gives it some)
  EXPECT_LT(cpu[0].percent_of_one_core, 110.0);
  EXPECT_LT(cpu[1].percent_of_one_core, 0.0);
}

TEST(ProcessCpu, MalformedWatchIsRefused) {
  ProcessCpuMeter meter;
  for (const char* bad : {"plant", "=12", "plant=", "plant=12x", "plant=-3"}) {
    EXPECT_THROW(meter.watch(bad), std::invalid_argument) << bad;
  }
}

TEST(LatencyCdf, EndsAtTheMaximumAndKeepsTheTail) {
  std::vector<std::uint64_t> sorted;
  for (std::uint64_t i = 1; i <= 100'000; ++i) sorted.push_back(i);
  const auto points = cdf(sorted, 100);
  ASSERT_FALSE(points.empty());
  EXPECT_EQ(points.back().ns, 100'000u);
  EXPECT_DOUBLE_EQ(points.back().fraction, 1.0);
  EXPECT_LT(points.size(), 100u + 100u + 2u);  // ~100 by rank + the last 0.1 % (100 samples)
  for (std::size_t i = 1; i < points.size(); ++i) EXPECT_GT(points[i].fraction, points[i - 1].fraction);
  EXPECT_TRUE(cdf({}, 100).empty());
}

}  // namespace
}  // namespace mvip::latency
