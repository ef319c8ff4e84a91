// ModeStateSequence and LogBudget: which ModeState a consumer applies (only
// the followed manager's, in sequence; a restarted manager from a clamped
// state) and the log budget every flood-exposed log line goes through.
#include <gtest/gtest.h>

#include "mvip/runtime/log_budget.hpp"
#include "mvip/runtime/mode_state_sequence.hpp"

namespace mvip::runtime {
namespace {

using msg::Mode;
using V = ModeStateSequence::Verdict;

msg::ModeState state(std::uint64_t epoch, std::uint64_t seq, Mode mode = Mode::kIsolate) {
  msg::ModeState s;
  s.epoch = epoch;
  s.seq = seq;
  s.mode = mode;
  return s;
}

TEST(ModeStateSequence, FollowsTheFirstManagerInAnyModeThenOnlyIncreasingSeq) {
  ModeStateSequence q;
  EXPECT_EQ(q.judge(state(10, 5)), V::kFollowed);  // a component started mid-flight takes ISOLATE
  EXPECT_EQ(q.judge(state(10, 6)), V::kApplied);
  EXPECT_EQ(q.judge(state(10, 9)), V::kApplied);    // gaps are fine: keep-last and the newest wins
  EXPECT_EQ(q.judge(state(10, 9)), V::kOutOfSequence);
  EXPECT_EQ(q.judge(state(10, 3)), V::kOutOfSequence);
  EXPECT_EQ(q.seq(), 9u);
  EXPECT_EQ(q.refused(), 2u);
}

TEST(ModeStateSequence, EpochZeroIsNoManagersAndIsRefused) {
  ModeStateSequence q;
  EXPECT_EQ(q.judge(state(0, 1)), V::kNoEpoch);
  EXPECT_EQ(q.epoch(), 0u);
  EXPECT_EQ(q.judge(state(4, 1)), V::kFollowed);
  EXPECT_EQ(q.judge(state(0, 99)), V::kNoEpoch);
}

TEST(ModeStateSequence, ARestartedManagerIsFollowedFromItsFirstClampedState) {
  ModeStateSequence q;
  ASSERT_EQ(q.judge(state(10, 50, Mode::kIsolate)), V::kFollowed);
  // A new epoch that does not start clamped is not followed...
  EXPECT_EQ(q.judge(state(20, 1, Mode::kLevitate)), V::kUnclampedRestart);
  EXPECT_EQ(q.epoch(), 10u);
  // ... its first LOCKED is, with its own seq from then on.
  EXPECT_EQ(q.judge(state(20, 2, Mode::kLocked)), V::kFollowed);
  EXPECT_EQ(q.judge(state(20, 3, Mode::kLevitate)), V::kApplied);
  // EMERGENCY_LOCKED starts a new epoch too.
  EXPECT_EQ(q.judge(state(30, 1, Mode::kEmergencyLocked)), V::kFollowed);
  // The replaced managers' samples are stale, whatever their seq.
  EXPECT_EQ(q.judge(state(20, 1000, Mode::kLocked)), V::kStaleEpoch);
  EXPECT_EQ(q.judge(state(10, 51, Mode::kIsolate)), V::kStaleEpoch);
  EXPECT_EQ(q.epoch(), 30u);
}

TEST(ModeStateSequence, DescribesARefusalWithWhatItFollows) {
  ModeStateSequence q;
  q.judge(state(10, 9));
  const auto s = state(10, 4);
  EXPECT_EQ(q.describe(q.judge(s), s),
            "ModeState seq 4 of epoch 10 (ISOLATE) refused: not above the last applied seq 9");
}

TEST(LogBudget, AllowsSoManyLinesASecondAndCountsTheRest) {
  LogBudget b(2);
  const std::uint64_t s = 1'000'000'000ULL;
  EXPECT_TRUE(b.allow(5 * s));
  EXPECT_TRUE(b.allow(5 * s + 1));
  EXPECT_FALSE(b.allow(5 * s + 2));
  EXPECT_FALSE(b.allow(6 * s - 1));
  EXPECT_TRUE(b.allow(6 * s));  // a new second
  EXPECT_EQ(b.take_suppressed(), 2u);
  EXPECT_EQ(b.take_suppressed(), 0u);
}

}  // namespace
}  // namespace mvip::runtime
