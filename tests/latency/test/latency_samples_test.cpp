#include "latency_samples.hpp"

#include <gtest/gtest.h>

namespace mvip::latency {
namespace {

TEST(LatencySamples, NearestRankPercentilesOfOneToThousand) {
  LatencySamples s;
  for (std::uint64_t v = 1000; v >= 1; --v) s.add(v);  // order must not matter
  const auto r = s.summarize();
  EXPECT_EQ(r.count, 1000u);
  EXPECT_EQ(r.p50, 500u);
  EXPECT_EQ(r.p90, 900u);
  EXPECT_EQ(r.p99, 990u);
  EXPECT_EQ(r.p999, 999u);
  EXPECT_EQ(r.max, 1000u);
  EXPECT_DOUBLE_EQ(r.mean, 500.5);
}

TEST(LatencySamples, OneOutlierShowsOnlyInTheTail) {
  LatencySamples s;
  for (int i = 0; i < 999; ++i) s.add(10);
  s.add(1'000'000);
  const auto r = s.summarize();
  EXPECT_EQ(r.p99, 10u);
  EXPECT_EQ(r.p999, 10u);
  EXPECT_EQ(r.max, 1'000'000u);
}

TEST(LatencySamples, EmptyIsAllZero) {
  const auto r = LatencySamples().summarize();
  EXPECT_EQ(r.count, 0u);
  EXPECT_EQ(r.p50, 0u);
  EXPECT_EQ(r.max, 0u);
}

TEST(LatencySamples, SingleSampleIsEveryPercentile) {
  LatencySamples s;
  s.add(42);
  const auto r = s.summarize();
  EXPECT_EQ(r.p50, 42u);
  EXPECT_EQ(r.p999, 42u);
  EXPECT_EQ(r.max, 42u);
}

}  // namespace
}  // namespace mvip::latency
