// The control loop thread neither allocates nor takes a lock: 100,000
// estimates in ISOLATE through ControlNode on the in-memory bus, with coil
// currents arriving in their mailbox and housekeeping (telemetry, health)
// alongside at 100 Hz, counted by the probes on the loop thread only.
#include <gtest/gtest.h>

#include "law_fixture.hpp"
#include "mvip/bus/topics.hpp"
#include "mvip/control/control_node.hpp"
#include "mvip/runtime/testing/fake_bus.hpp"
#include "mvip/runtime/testing/loop_drive.hpp"
#include "mvip/runtime/testing/loop_probe.hpp"

namespace mvip::control {
namespace {

TEST(ControlLoopThread, HundredThousandCyclesWithoutAllocationOrLock) {
  runtime::testing::FakeParticipant bus;
  runtime::testing::LoopProbe probe;
  const auto platform = test::tuned_platform(/*gravity_on=*/true);
  auto modes = bus.create_writer(bus::topics::kModeState);
  auto currents = bus.create_writer(bus::topics::kCoilCurrentsMonitor);
  auto estimates = bus.create_writer(bus::topics::kStateEstimate);
  auto commands = bus.create_reader(bus::topics::kWrenchCommand);
  auto telemetry = bus.create_reader(bus::topics::kPlatformTelemetry);
  auto monitor = bus.create_reader(bus::topics::kWrenchCommandMonitor);
  ControlNode node(runtime::NodeContext{bus, platform, "control"});
  modes->write(test::mode_state(msg::Mode::kIsolate));

  core::Vec6 pose = core::Vec6::Zero();
  pose(core::kX) = 0.2e-3;
  bool isolating = true;
  const std::uint64_t done = runtime::testing::drive_loop(
      node, *estimates, *commands, {},
      [&](std::uint64_t k) {
        // ModeState as health sends it (at least every second): the run
        // outlasts the supervisor watch's 3 s on a loaded machine.
        if (k % 1000 == 0) modes->write(test::mode_state(msg::Mode::kIsolate));
        if (k % 20 == 0) {
          msg::CoilCurrents c;
          c.sensor_seq = k;
          c.current.setConstant(0.1);
          currents->write(c);
        }
        return test::estimate(k, pose);
      },
      [&](const msg::WrenchCommand& c, std::uint64_t k) {
        if (c.sensor_seq != k + 100) return false;
        isolating = isolating && c.mode == msg::Mode::kIsolate;
        return true;
      });
  const auto counts = probe.counts();
  node.stop(runtime::monotonic_ns());

  EXPECT_EQ(done, 100'000u);
  EXPECT_TRUE(isolating);
  EXPECT_EQ(counts.probed_threads, 1u);
  EXPECT_EQ(counts.allocations, 0u);
  EXPECT_EQ(counts.mutex_locks, 0u);
  std::vector<msg::PlatformTelemetry> t;
  telemetry->take_data(t);
  ASSERT_FALSE(t.empty());  // the 50 Hz telemetry hand-off ran
  EXPECT_GT(t.back().loop.cycles, 0u);  // with housekeeping's loop statistics
  EXPECT_GT(t.back().power_w, 0.0);     // and the currents from their mailbox
  std::vector<msg::WrenchCommand> decimated;
  monitor->take_data(decimated);
  EXPECT_FALSE(decimated.empty());
}

}  // namespace
}  // namespace mvip::control
