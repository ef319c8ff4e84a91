// The plant loop thread neither allocates nor takes a lock: 100,000
// lock-step frames through PlantNode on the in-memory bus (the test answers
// each with currents), housekeeping alongside at 100 Hz, counted by the
// probes on the loop thread only. Lock-step rather than real time so that
// 100,000 cycles take seconds, not 50 s; the paced path differs only in its
// clock_nanosleep.
#include <gtest/gtest.h>

#include "mvip/bus/topics.hpp"
#include "mvip/plant/plant_node.hpp"
#include "mvip/runtime/testing/fake_bus.hpp"
#include "mvip/runtime/testing/loop_probe.hpp"

namespace mvip::plant {
namespace {

TEST(PlantLoopThread, HundredThousandLockstepCyclesWithoutAllocationOrLock) {
  runtime::testing::FakeParticipant bus;
  runtime::testing::LoopProbe probe;
  const core::PlatformConfig platform;
  auto frames = bus.create_reader(bus::topics::kSensorFrame);
  auto currents = bus.create_writer(bus::topics::kCoilCurrents);
  PlantOptions options;
  options.pacing = "lockstep";
  PlantNode node(runtime::NodeContext{bus, platform, "plant"}, options);

  constexpr std::uint64_t kCycles = 100'000;
  std::vector<bus::Sample<msg::SensorFrame>> got;
  got.reserve(64);
  std::uint64_t answered = 0;
  const std::uint64_t until = runtime::monotonic_ns() + 50'000'000'000ull;
  while (answered < kCycles && runtime::monotonic_ns() < until) {
    if (!frames->wait(std::chrono::milliseconds(10))) continue;
    got.clear();
    frames->take(got, 64);
    for (const auto& s : got) {
      if (s.data.seq <= answered) continue;  // a resend of one already answered
      msg::CoilCurrents c;
      c.sensor_seq = s.data.seq;
      c.stamp_ns = runtime::monotonic_ns();
      currents->write(c);
      answered = s.data.seq;
      if (answered % 20 == 0) node.housekeeping(runtime::monotonic_ns());
    }
  }
  const auto counts = probe.counts();
  node.stop(runtime::monotonic_ns());

  EXPECT_EQ(answered, kCycles);
  EXPECT_EQ(counts.probed_threads, 1u);
  EXPECT_EQ(counts.allocations, 0u);
  EXPECT_EQ(counts.mutex_locks, 0u);
}

}  // namespace
}  // namespace mvip::plant
