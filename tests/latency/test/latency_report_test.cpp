#include "latency_report.hpp"

#include <gtest/gtest.h>

namespace mvip::latency {
namespace {

LatencySummary summary(std::uint64_t p50, std::uint64_t p99) {
  LatencySummary s;
  s.count = 100;
  s.p50 = p50;
  s.p90 = p50;
  s.p99 = p99;
  s.p999 = p99;
  s.max = p99;
  return s;
}

TEST(LatencyReport, OneWayIsHalfTheRoundTrip) {
  PingReport r;
  r.round_trip = summary(100'000, 300'000);
  EXPECT_EQ(r.one_way().p50, 50'000u);
  EXPECT_EQ(r.one_way().p99, 150'000u);
  EXPECT_EQ(r.one_way().count, 100u);
}

TEST(LatencyReport, OverheadIsSeamOverBareAndLoopIsComparedWithFourBareHops) {
  LoopReport loop;
  loop.latency = summary(240'000, 480'000);
  PingReport seam, bare;
  seam.round_trip = summary(120'000, 300'000);  // one-way 60 / 150 us
  bare.round_trip = summary(100'000, 200'000);  // one-way 50 / 100 us
  const Comparison c = compare(loop, seam, bare);
  EXPECT_DOUBLE_EQ(c.overhead_p50, 1.2);
  EXPECT_DOUBLE_EQ(c.overhead_p99, 1.5);
  EXPECT_DOUBLE_EQ(c.loop_vs_hops_p50, 240.0 / (4 * 50.0));
  EXPECT_DOUBLE_EQ(c.loop_vs_hops_p99, 480.0 / (4 * 100.0));
}

TEST(LatencyReport, NoBareSamplesGiveZeroRatiosNotInfinity) {
  const Comparison c = compare(LoopReport{}, PingReport{}, PingReport{});
  EXPECT_EQ(c.overhead_p50, 0.0);
  EXPECT_EQ(c.loop_vs_hops_p99, 0.0);
}

TEST(LatencyReport, JsonCarriesMissesAndTheRatio) {
  LoopReport loop;
  loop.counts.on_time = 9'999;
  loop.counts.unanswered = 1;
  const auto j = to_json(loop);
  EXPECT_EQ(j["deadline_misses"], 1);
  EXPECT_DOUBLE_EQ(j["miss_ratio"].get<double>(), 1e-4);
  EXPECT_NE(format(loop).find("1 unanswered"), std::string::npos) << format(loop);
}

}  // namespace
}  // namespace mvip::latency
