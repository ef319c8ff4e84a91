// LatestValue and SpscRing: what the loop thread relies on to hand values
// across threads without waiting.
#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>

#include "mvip/runtime/latest_value.hpp"
#include "mvip/runtime/spsc_ring.hpp"

namespace mvip::runtime {
namespace {

TEST(LatestValue, TakeGivesEachPublishedValueOnceAndLatestKeepsIt) {
  LatestValue<int> cell(7);
  EXPECT_EQ(cell.take(), nullptr);
  EXPECT_EQ(cell.latest(), 7);  // the initial value before any publish
  cell.publish(1);
  cell.publish(2);  // overwrites 1: only the newest counts
  const int* v = cell.take();
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(*v, 2);
  EXPECT_EQ(cell.take(), nullptr);
  EXPECT_EQ(cell.latest(), 2);
}

// Pairs written as one value are never seen torn, and the consumer never
// sees a value older than one it already saw.
TEST(LatestValue, ConcurrentReaderSeesWholeValuesInOrder) {
  struct Pair {
    std::uint64_t a = 0;
    std::uint64_t b = 0;
  };
  LatestValue<Pair> cell;
  std::atomic<bool> done{false};
  std::thread producer([&] {
    for (std::uint64_t i = 1; i <= 200'000; ++i) cell.publish(Pair{i, ~i});
    done = true;
  });
  std::uint64_t last = 0;
  bool torn = false, backwards = false;
  while (!done || last < 200'000) {
    if (const Pair* p = cell.take()) {
      torn = torn || p->b != ~p->a;
      backwards = backwards || p->a < last;
      last = p->a;
    }
  }
  producer.join();
  EXPECT_FALSE(torn);
  EXPECT_FALSE(backwards);
  EXPECT_EQ(last, 200'000u);
}

TEST(SpscRing, KeepsOrderRefusesWhenFullAndCountsTheRefusals) {
  SpscRing<int, 4> ring;
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(ring.push(i));
  EXPECT_FALSE(ring.push(99));  // full: refused, not waited for
  EXPECT_EQ(ring.dropped(), 1u);
  int v = -1;
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(ring.pop(v));
    EXPECT_EQ(v, i);
  }
  EXPECT_FALSE(ring.pop(v));
  EXPECT_TRUE(ring.empty());
}

TEST(SpscRing, MovesOwningValuesThroughAcrossThreads) {
  SpscRing<std::string, 8> ring;
  constexpr int kN = 50'000;
  std::thread producer([&] {
    for (int i = 0; i < kN;) {
      if (ring.push(std::string(40, 'a' + i % 26) + std::to_string(i))) ++i;
    }
  });
  int next = 0;
  bool ordered = true;
  std::string s;
  while (next < kN) {
    if (!ring.pop(s)) continue;
    ordered = ordered && s == std::string(40, 'a' + next % 26) + std::to_string(next);
    ++next;
  }
  producer.join();
  EXPECT_TRUE(ordered);
}

}  // namespace
}  // namespace mvip::runtime
