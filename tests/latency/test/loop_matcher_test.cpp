#include "loop_matcher.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace mvip::latency {
namespace {

constexpr std::uint64_t kUs = 1000;
constexpr std::uint64_t kT0 = 1'000'000'000;  // an arbitrary monotonic time

LoopMatcherConfig config() { return {500 * kUs, 5000 * kUs, 64}; }

TEST(LoopMatcher, AnswerWithinThePeriodIsOnTimeAndItsLatencyIsArrivalMinusStamp) {
  LoopMatcher m(config());
  m.on_frame(7, kT0, kT0 + 20 * kUs);
  m.on_answer(7, kT0, kT0 + 120 * kUs);
  EXPECT_EQ(m.counts().on_time, 1u);
  EXPECT_EQ(m.counts().misses(), 0u);
  const auto s = m.latencies().summarize();
  EXPECT_EQ(s.count, 1u);
  EXPECT_EQ(s.max, 120 * kUs);
}

TEST(LoopMatcher, AnswerAfterThePeriodIsALateMiss) {
  LoopMatcher m(config());
  m.on_frame(1, kT0, kT0);
  m.on_answer(1, kT0, kT0 + 501 * kUs);
  EXPECT_EQ(m.counts().late, 1u);
  EXPECT_EQ(m.counts().misses(), 1u);
  EXPECT_DOUBLE_EQ(m.counts().miss_ratio(), 1.0);
}

TEST(LoopMatcher, FrameWithoutAnswerIsUnansweredOnlyAfterTheWindow) {
  LoopMatcher m(config());
  m.on_frame(1, kT0, kT0);
  m.expire(kT0 + 4999 * kUs);
  EXPECT_EQ(m.counts().unanswered, 0u);
  m.expire(kT0 + 5000 * kUs);
  EXPECT_EQ(m.counts().unanswered, 1u);
  EXPECT_EQ(m.counts().frames(), 1u);
}

TEST(LoopMatcher, AnswerReachingTheToolBeforeItsFrameStillMatches) {
  LoopMatcher m(config());
  m.on_answer(3, kT0, kT0 + 100 * kUs);
  m.on_frame(3, kT0, kT0 + 150 * kUs);
  m.expire(kT0 + 10'000 * kUs);
  EXPECT_EQ(m.counts().on_time, 1u);
  EXPECT_EQ(m.counts().answers_without_frame, 0u);
  EXPECT_EQ(m.counts().unanswered, 0u);
}

TEST(LoopMatcher, AnswerToAFrameNeverSeenIsCountedApartAndNotAMiss) {
  LoopMatcher m(config());
  m.on_answer(9, kT0, kT0 + 100 * kUs);
  m.expire(kT0 + 10'000 * kUs);
  EXPECT_EQ(m.counts().answers_without_frame, 1u);
  EXPECT_EQ(m.counts().frames(), 0u);
  EXPECT_EQ(m.latencies().size(), 1u);
}

TEST(LoopMatcher, DuplicatesAreCountedOnceAndAddNoSample) {
  LoopMatcher m(config());
  m.on_frame(1, kT0, kT0);
  m.on_frame(1, kT0, kT0 + 1);
  m.on_answer(1, kT0, kT0 + 100 * kUs);
  m.on_answer(1, kT0, kT0 + 900 * kUs);
  EXPECT_EQ(m.counts().duplicate_frames, 1u);
  EXPECT_EQ(m.counts().duplicate_answers, 1u);
  EXPECT_EQ(m.counts().on_time, 1u);
  EXPECT_EQ(m.counts().late, 0u);
  EXPECT_EQ(m.latencies().size(), 1u);
}

TEST(LoopMatcher, FinishLeavesFramesStillInTheWindowOutOfTheRatio) {
  LoopMatcher m(config());
  m.on_frame(1, kT0, kT0);
  m.on_frame(2, kT0, kT0 + 6000 * kUs);
  m.finish(kT0 + 6100 * kUs);
  EXPECT_EQ(m.counts().unanswered, 1u);
  EXPECT_EQ(m.counts().in_flight_at_end, 1u);
  EXPECT_EQ(m.counts().frames(), 1u);
}

TEST(LoopMatcher, MemoryIsBoundedByMaxEntries) {
  LoopMatcher m({500 * kUs, 5000 * kUs, 4});
  for (std::uint64_t seq = 1; seq <= 10; ++seq) m.on_frame(seq, kT0, kT0);  // all within the window
  // Six were pushed out early and decided as unanswered; four remain in flight.
  EXPECT_EQ(m.counts().unanswered, 6u);
  m.finish(kT0 + 1);
  EXPECT_EQ(m.counts().in_flight_at_end, 4u);
}

TEST(LoopMatcher, StampAfterArrivalCountsAsZeroLatency) {
  LoopMatcher m(config());
  m.on_frame(1, kT0, kT0);
  m.on_answer(1, kT0 + 10, kT0);
  EXPECT_EQ(m.latencies().summarize().max, 0u);
  EXPECT_EQ(m.counts().on_time, 1u);
}

TEST(LoopMatcher, RejectsADeadlineOutsideTheWindow) {
  EXPECT_THROW(LoopMatcher({0, 5000 * kUs, 64}), std::invalid_argument);
  EXPECT_THROW(LoopMatcher({6000 * kUs, 5000 * kUs, 64}), std::invalid_argument);
  EXPECT_THROW(LoopMatcher({500 * kUs, 5000 * kUs, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace mvip::latency
