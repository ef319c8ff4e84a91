// EstimateDelayLine: estimates come out in frame order, a few frames late,
// without repeats, whatever order they arrived in.
#include "mvip/calibration/estimate_delay_line.hpp"

#include <gtest/gtest.h>

namespace mvip::calibration {
namespace {

msg::StateEstimate frame(std::uint64_t seq) {
  msg::StateEstimate e;
  e.sensor_seq = seq;
  e.seq = seq;
  return e;
}

std::vector<std::uint64_t> seqs(const std::vector<msg::StateEstimate>& v) {
  std::vector<std::uint64_t> out;
  for (const auto& e : v) out.push_back(e.sensor_seq);
  return out;
}

TEST(EstimateDelayLine, ReleasesInFrameOrderDelayFramesBehindTheNewest) {
  EstimateDelayLine line(3);
  std::vector<msg::StateEstimate> out;
  for (std::uint64_t s : {1, 3, 2, 4, 6, 5, 7}) line.push(frame(s), out);
  EXPECT_EQ(seqs(out), (std::vector<std::uint64_t>{1, 2, 3, 4}));
  EXPECT_EQ(line.held(), 3u);
}

TEST(EstimateDelayLine, DropsRepeatsOfAHeldFrame) {
  EstimateDelayLine line(2);
  std::vector<msg::StateEstimate> out;
  for (std::uint64_t s : {1, 1, 2, 2, 3, 4}) line.push(frame(s), out);
  EXPECT_EQ(seqs(out), (std::vector<std::uint64_t>{1, 2}));
}

TEST(EstimateDelayLine, AGapReleasesEverythingOlderAtOnce) {
  EstimateDelayLine line(4);
  std::vector<msg::StateEstimate> out;
  for (std::uint64_t s : {1, 2, 3}) line.push(frame(s), out);
  EXPECT_TRUE(out.empty());
  line.push(frame(100), out);  // frames lost in between
  EXPECT_EQ(seqs(out), (std::vector<std::uint64_t>{1, 2, 3}));
}

}  // namespace
}  // namespace mvip::calibration
