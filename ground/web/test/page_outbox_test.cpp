// A page's outbox (page_outbox.hpp): what waits while a write is under way
// leaves as one message with every point in order, at most 1 s of batches
// waits (older ones dropped and counted), the panel is newest-wins and goes
// before the points, and each message carries the server's write time.
#include "page_outbox.hpp"

#include <gtest/gtest.h>

namespace mvip::ground::web {
namespace {

using nlohmann::json;

// The points of pump `n`: `count` points stamped n * 20 ms.
PointBatch pump(int n, int count = 3) {
  json points = json::array();
  for (int i = 0; i < count; ++i) points.push_back({{"id", "k" + std::to_string(i)}, {"timestamp", n * 20.0}, {"value", i}});
  return PointBatch::of(points);
}

TEST(PageOutbox, APageThatKeepsUpGetsEachPumpAsOneMessageStampedWithTheWriteTime) {
  PageOutbox box;
  EXPECT_TRUE(box.take(1.0).empty());
  box.add_points(pump(1));
  const auto m = json::parse(box.take(1234.5));
  EXPECT_EQ(m["type"], "points");
  EXPECT_DOUBLE_EQ(m["sent"].get<double>(), 1234.5);
  ASSERT_EQ(m["points"].size(), 3u);
  EXPECT_EQ(m["points"][2]["id"], "k2");
  EXPECT_DOUBLE_EQ(m["points"][2]["timestamp"].get<double>(), 20.0);
  EXPECT_TRUE(box.empty());
  EXPECT_TRUE(box.take(2.0).empty());
}

TEST(PageOutbox, PumpsThatWaitedForAWriteLeaveTogetherInOneMessageInOrder) {
  PageOutbox box;
  for (int n = 1; n <= 4; ++n) box.add_points(pump(n));
  const auto m = json::parse(box.take(0));
  ASSERT_EQ(m["points"].size(), 12u);
  for (int i = 0; i < 12; ++i) EXPECT_DOUBLE_EQ(m["points"][i]["timestamp"].get<double>(), (1 + i / 3) * 20.0) << i;
  EXPECT_EQ(box.dropped_points(), 0u);
  EXPECT_TRUE(box.empty());
}

TEST(PageOutbox, AtMostOneSecondOfPumpsWaitsAndTheOlderPointsAreDroppedAndCounted) {
  PageOutbox box;
  const int extra = 7;
  for (int n = 0; n < static_cast<int>(PageOutbox::kMaxPendingBatches) + extra; ++n) box.add_points(pump(n));
  EXPECT_EQ(box.dropped_points(), 3u * extra);
  const auto m = json::parse(box.take(0));
  ASSERT_EQ(m["points"].size(), 3u * PageOutbox::kMaxPendingBatches);
  EXPECT_DOUBLE_EQ(m["points"][0]["timestamp"].get<double>(), extra * 20.0);  // the newest kept, oldest first
  EXPECT_DOUBLE_EQ(m["points"].back()["timestamp"].get<double>(), (PageOutbox::kMaxPendingBatches + extra - 1) * 20.0);
}

TEST(PageOutbox, OnlyTheNewestPanelIsSentAndBeforeThePointsThatWait) {
  PageOutbox box;
  box.add_points(pump(1));
  box.set_panel(std::make_shared<const std::string>(R"({"type":"panel","panel":{"mode":"LEVITATE"}})"));
  box.set_panel(std::make_shared<const std::string>(R"({"type":"panel","panel":{"mode":"ISOLATE"}})"));
  const auto first = json::parse(box.take(0));
  EXPECT_EQ(first["panel"]["mode"], "ISOLATE");
  EXPECT_EQ(json::parse(box.take(0))["type"], "points");
  EXPECT_TRUE(box.take(0).empty());
}

TEST(PageOutbox, AnEmptyPumpSendsNothing) {
  PageOutbox box;
  box.add_points(PointBatch::of(json::array()));
  EXPECT_TRUE(box.empty());
  EXPECT_TRUE(box.take(0).empty());
}

}  // namespace
}  // namespace mvip::ground::web
