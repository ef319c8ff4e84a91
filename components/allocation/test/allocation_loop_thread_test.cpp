// The allocation loop thread neither allocates nor takes a lock: 100,000
// commands in ISOLATE through AllocationNode on the in-memory bus, with
// housekeeping alongside at 100 Hz, counted by the probes on the loop thread.
#include <gtest/gtest.h>

#include "mvip/allocation/allocation_node.hpp"
#include "mvip/bus/topics.hpp"
#include "mvip/runtime/testing/fake_bus.hpp"
#include "mvip/runtime/testing/loop_drive.hpp"
#include "mvip/runtime/testing/loop_probe.hpp"
#include "stage_fixture.hpp"

namespace mvip::allocation {
namespace {

TEST(AllocationLoopThread, HundredThousandCyclesWithoutAllocationOrLock) {
  runtime::testing::FakeParticipant bus;
  runtime::testing::LoopProbe probe;
  const auto platform = test::shipped_platform();
  auto modes = bus.create_writer(bus::topics::kModeState);
  auto commands = bus.create_writer(bus::topics::kWrenchCommand);
  auto currents = bus.create_reader(bus::topics::kCoilCurrents);
  auto monitor = bus.create_reader(bus::topics::kCoilCurrentsMonitor);
  AllocationNode node(runtime::NodeContext{bus, platform, "allocation"});
  modes->write(test::mode_state(msg::Mode::kIsolate));

  bool allocated = true;
  const std::uint64_t done = runtime::testing::drive_loop(
      node, *commands, *currents, {},
      [](std::uint64_t k) { return test::command(k + 1, test::moderate_wrench(), test::off_centre_pose()); },
      [&](const msg::CoilCurrents& c, std::uint64_t k) {
        if (c.wrench_seq != k + 1) return false;
        allocated = allocated && c.current.norm() > 0.0;  // computed in ISOLATE, not zeros
        return true;
      });
  const auto counts = probe.counts();
  node.stop(runtime::monotonic_ns());

  EXPECT_EQ(done, 100'000u);
  EXPECT_TRUE(allocated);
  EXPECT_EQ(counts.probed_threads, 1u);
  EXPECT_EQ(counts.allocations, 0u);
  EXPECT_EQ(counts.mutex_locks, 0u);
  std::vector<msg::CoilCurrents> decimated;
  monitor->take_data(decimated);
  EXPECT_FALSE(decimated.empty());
}

}  // namespace
}  // namespace mvip::allocation
