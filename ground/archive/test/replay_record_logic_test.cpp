// The DDS-free parts of record and replay: topic selection, the bounded
// queue, the replay schedule and the timing summary.
#include <gtest/gtest.h>

#include "mvip/archive/record_queue.hpp"
#include "mvip/archive/replayer.hpp"
#include "mvip/archive/typed_topics.hpp"

namespace mvip::archive {
namespace {

TEST(SelectTopics, EmptyMeansAllAndShortNamesWork) {
  EXPECT_EQ(select_topics("").size(), bus::topics::kAll.size());
  const auto chosen = select_topics("event,mvip/mode_state,event");
  ASSERT_EQ(chosen.size(), 2u);
  EXPECT_EQ(chosen[0].name, "mvip/event");
  EXPECT_EQ(chosen[1].name, "mvip/mode_state");
}

TEST(SelectTopics, UnknownNameListsTheValidOnes) {
  try {
    select_topics("event,telemetry");
    FAIL();
  } catch (const ArchiveError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown topic 'telemetry'; valid topics are mvip/sensor_frame,"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("mvip/calibration_result"), std::string::npos) << e.what();
  }
}

TEST(RecordQueue, OverflowIsCountedAndCloseEndsTheConsumer) {
  RecordQueue queue(2);
  EXPECT_TRUE(queue.push(Record{}));
  EXPECT_TRUE(queue.push(Record{}));
  EXPECT_FALSE(queue.push(Record{}));
  EXPECT_EQ(queue.overflowed(), 1u);
  std::vector<Record> batch;
  EXPECT_TRUE(queue.pop_all(batch, std::chrono::milliseconds(10)));
  EXPECT_EQ(batch.size(), 2u);
  queue.close();
  EXPECT_FALSE(queue.push(Record{}));
  EXPECT_FALSE(queue.pop_all(batch, std::chrono::milliseconds(10)));
}

TEST(ReplaySchedule, ScalesRecordedOffsetsByTheRate) {
  const ReplaySchedule twice(1'000, 2.0);
  EXPECT_EQ(twice.due(1'000).count(), 0);
  EXPECT_EQ(twice.due(3'001'000).count(), 1'500'000);
  const ReplaySchedule max(1'000, std::nullopt);
  EXPECT_EQ(max.due(9'000'000).count(), 0);
  EXPECT_THROW(ReplaySchedule(0, 0.0), ArchiveError);
  EXPECT_THROW(ReplaySchedule(0, -1.0), ArchiveError);
}

TEST(ReplaySchedule, AStallShiftsTheRestInsteadOfBurstingIt) {
  using std::chrono::milliseconds;
  ReplaySchedule s(0, 1.0);
  s.sent_late(milliseconds(2));  // within kMaxLag: catch up, nothing moves
  EXPECT_EQ(s.due(10'000'000), milliseconds(10));
  EXPECT_EQ(s.slips(), 0u);
  s.sent_late(milliseconds(31));  // a stall: the following samples keep their spacing, 31 ms later
  EXPECT_EQ(s.due(10'000'000), milliseconds(41));
  EXPECT_EQ(s.due(10'500'000) - s.due(10'000'000), std::chrono::microseconds(500));
  EXPECT_EQ(s.slips(), 1u);
  EXPECT_EQ(s.slipped(), milliseconds(31));
  ReplaySchedule max(0, std::nullopt);  // as fast as possible: nothing is ever late
  max.sent_late(milliseconds(100));
  EXPECT_EQ(max.due(10'000'000).count(), 0);
  EXPECT_EQ(max.slips(), 0u);
}

TEST(TimingSummary, NearestRankPercentilesInMicroseconds) {
  std::vector<std::int64_t> errors;
  for (int i = 1; i <= 100; ++i) errors.push_back(i * 1000);
  const auto s = summarize(errors);
  EXPECT_DOUBLE_EQ(s.p50_us, 51);
  EXPECT_DOUBLE_EQ(s.p99_us, 99);
  EXPECT_DOUBLE_EQ(s.max_us, 100);
  EXPECT_DOUBLE_EQ(summarize({}).max_us, 0);
}

}  // namespace
}  // namespace mvip::archive

namespace mvip::archive {
namespace {
TEST(TopicList, XMacroNamesEveryTopicOfKAllInOrder) {
  std::vector<std::string_view> listed;
#define MVIP_TEST_LIST_TOPIC(K) listed.push_back(bus::topics::K.spec.name);
  MVIP_TOPIC_LIST(MVIP_TEST_LIST_TOPIC)
#undef MVIP_TEST_LIST_TOPIC
  ASSERT_EQ(listed.size(), bus::topics::kAll.size());
  for (std::size_t i = 0; i < listed.size(); ++i) EXPECT_EQ(listed[i], bus::topics::kAll[i].name);
}
}  // namespace
}  // namespace mvip::archive
