// SensingNode on a real Fast DDS participant in this process (domain 12):
// a frame written on mvip/sensor_frame comes back on mvip/state_estimate.
#include <gtest/gtest.h>

#include <chrono>

#include "frames.hpp"
#include "mvip/runtime/clock.hpp"
#include "mvip/runtime/test_participant.hpp"
#include "mvip/sensing/sensing_node.hpp"

namespace mvip::sensing {
namespace {

using namespace std::chrono_literals;

TEST(SensingNodeOnBus, PublishesTheEstimateOfAFrame) {
  auto participant = runtime::make_test_participant("sensing_bus_test", 12);
  const core::PlatformConfig platform;
  SensingNode node(runtime::NodeContext{*participant, platform, "sensing_bus_test"});
  auto frames = participant->create_writer(bus::topics::kSensorFrame);
  auto estimates = participant->create_reader(bus::topics::kStateEstimate);
  ASSERT_TRUE(frames->wait_for_readers(1, 5s));
  ASSERT_TRUE(estimates->wait_for_writers(1, 5s));

  // Best effort: resend (with a new seq) until an estimate arrives, bounded.
  std::vector<msg::StateEstimate> got;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  std::uint64_t seq = 0;
  while (got.empty() && std::chrono::steady_clock::now() < deadline) {
    auto f = test::frame_at(platform, ++seq, test::off_centre_pose());
    f.stamp_ns = runtime::monotonic_ns();
    frames->write(f);
    if (estimates->wait(100ms)) estimates->take_data(got);
  }
  ASSERT_FALSE(got.empty());
  EXPECT_GE(got.back().sensor_seq, 1u);
  EXPECT_LE(got.back().sensor_seq, seq);
  EXPECT_LT((got.back().pose - test::off_centre_pose()).norm(), 1e-15);
  EXPECT_EQ(got.back().valid_mask, kAllChannelBits);
  node.housekeeping(runtime::monotonic_ns());
  node.stop(runtime::monotonic_ns());
}

}  // namespace
}  // namespace mvip::sensing
