// PlantNode on a real Fast DDS participant in this process (domain 14), in
// lock-step: the test plays allocation, answering each frame with currents
// for its seq, and the plant advances one frame per answer.
#include <gtest/gtest.h>

#include <chrono>

#include "mvip/plant/plant_node.hpp"
#include "mvip/runtime/clock.hpp"
#include "mvip/runtime/test_participant.hpp"

namespace mvip::plant {
namespace {

using namespace std::chrono_literals;

TEST(PlantNodeOnBus, LockstepAdvancesOneFramePerAnswer) {
  auto participant = runtime::make_test_participant("plant_bus_test", 14);
  const core::PlatformConfig platform;
  auto frames = participant->create_reader(bus::topics::kSensorFrame);
  auto currents = participant->create_writer(bus::topics::kCoilCurrents);
  PlantOptions options;
  options.pacing = "lockstep";
  PlantNode node(runtime::NodeContext{*participant, platform, "plant"}, options);

  std::vector<msg::SensorFrame> got;
  std::uint64_t answered = 0;
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (answered < 20 && std::chrono::steady_clock::now() < deadline) {
    if (!frames->wait(100ms)) continue;
    const std::size_t before = got.size();
    frames->take_data(got);
    for (std::size_t i = before; i < got.size(); ++i) {
      if (got[i].seq < answered) continue;  // an old resend; a resend of the last one is answered again (lost answer)
      msg::CoilCurrents c;
      c.sensor_seq = got[i].seq;
      c.stamp_ns = runtime::monotonic_ns();
      currents->write(c);
      answered = got[i].seq;
    }
  }
  node.housekeeping(runtime::monotonic_ns());
  node.stop(runtime::monotonic_ns());
  EXPECT_EQ(answered, 20u);
  // No frame was skipped: each new seq is the previous one plus one.
  std::uint64_t last = 0;
  for (const auto& f : got) {
    if (f.seq <= last) continue;
    EXPECT_EQ(f.seq, last + 1);
    last = f.seq;
  }
}

}  // namespace
}  // namespace mvip::plant
