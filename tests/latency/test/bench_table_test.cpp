#include "bench_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

namespace mvip::latency {
namespace {

using nlohmann::json;

json summary(std::uint64_t p50) {
  return {{"count", 1000}, {"p50_ns", p50}, {"p99_ns", 2 * p50}, {"p99_9_ns", 3 * p50}, {"max_ns", 4 * p50}};
}

json loop_result() {
  return {{"kind", "loop"},
          {"latency", summary(100'000)},
          {"miss_ratio", 0.0123},
          {"cpu", json::array({{{"name", "plant"}, {"percent", 30.4}}, {{"name", "control"}, {"percent", 20.0}}})},
          {"tags", {{"stack", "fast"}, {"placement", "split"}, {"scheduling", "fifo"}, {"transport", "shm"}}}};
}

json ping_result() {
  return {{"kind", "ping"}, {"layer", "bare"}, {"round_trip", summary(40'000)},
          {"tags", {{"stack", "cyclone"}, {"transport", "udp"}}}};
}

TEST(BenchTable, OneRowPerResultWithEveryColumn) {
  const std::string md = markdown_tables({loop_result(), ping_result()});
  EXPECT_NE(md.find("| fast | split | fifo | shm | 1000 | 100 | 200 | 300 | 400 | 1.2e-02 | plant 30, control 20 | 50 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| mvip-latency pingpong bare | cyclone | udp | 40.0 | 80.0 | 120.0 | 160.0 | 20.0 |"), std::string::npos)
      << md;
  // every row of a table has as many cells as its header
  std::istringstream lines(md);
  std::string line;
  std::size_t header_cells = 0;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] != '|') {
      header_cells = 0;
      continue;
    }
    const auto cells = static_cast<std::size_t>(std::count(line.begin(), line.end(), '|'));
    if (header_cells == 0) header_cells = cells;
    EXPECT_EQ(cells, header_cells) << line;
  }
}

TEST(BenchTable, AFailedConfigurationKeepsItsRowAndSaysWhy) {
  json failed = {{"kind", "loop"}, {"error", "loop: no CoilCurrents | within 20000 ms"}, {"tags", loop_result()["tags"]}};
  const std::string md = markdown_tables({failed});
  EXPECT_NE(md.find("| fast | split | fifo | shm | 0 | failed | failed | failed | failed | failed | loop: no CoilCurrents / within"),
            std::string::npos)
      << md;
}

TEST(BenchTable, AnIncompleteResultIsRefusedNamingTheField) {
  json r = loop_result();
  r["tags"].erase("transport");
  try {
    markdown_tables({r});
    FAIL() << "accepted a loop result without a transport tag";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'transport'"), std::string::npos) << e.what();
  }
  r = loop_result();
  r["cpu"] = json::array();
  EXPECT_THROW(markdown_tables({r}), std::invalid_argument);
  EXPECT_THROW(markdown_tables({ping_result()}), std::invalid_argument);  // no loop row at all
}

TEST(BenchTable, DdsperfOutputIsSummarisedByMedianOfSeconds) {
  const std::string out =
      "[9203] 4.000  rss:9.3MB vcsw:13133 ivcsw:13717 recvUC:20%+30%\n"
      "[9203] 5.000  vm:9188 size 4 mean 18.0us min 11.3us 50% 16.0us 90% 18.7us 99% 37.0us max 2147.0us cnt 100\n"
      "[9203] 6.000  vm:9188 size 4 mean 18.8us min 11.3us 50% 20.0us 90% 24.5us 99% 43.0us max 4131.0us cnt 200\n"
      "[9203] 7.000  vm:9188 size 4 mean 18.8us min 11.3us 50% 18.0us 90% 24.5us 99% 40.0us max 100.0us cnt 300\n";
  const json s = ddsperf_summary(out);
  EXPECT_EQ(s["kind"], "ddsperf");
  EXPECT_EQ(s["round_trip"]["p50_ns"], 18'000u);
  EXPECT_EQ(s["round_trip"]["p99_ns"], 40'000u);
  EXPECT_EQ(s["round_trip"]["max_ns"], 4'131'000u);
  EXPECT_EQ(s["round_trip"]["count"], 600u);
  EXPECT_THROW(ddsperf_summary("ddsperf: no peers\n"), std::invalid_argument);
}

TEST(BenchTable, DdsperfRowShowsNoInventedPercentile) {
  json d = ddsperf_summary("50% 16.0us 90% 18.7us 99% 37.0us max 2147.0us cnt 100\n");
  d["tags"] = {{"stack", "cyclone"}, {"transport", "udp"}};
  const std::string md = markdown_tables({loop_result(), d});
  EXPECT_NE(md.find("| `ddsperf ping`/`pong` | cyclone | udp | 16.0 | 37.0 | n/a | 2147.0 | 8.0 |"), std::string::npos) << md;
}

}  // namespace
}  // namespace mvip::latency
