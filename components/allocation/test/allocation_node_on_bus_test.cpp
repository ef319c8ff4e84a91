// AllocationNode on a real Fast DDS participant in this process (domain 12):
// with ISOLATE on mvip/mode_state, a command on mvip/wrench_command comes back
// as currents on mvip/coil_currents. Skipped when the backend cannot create a
// participant here.
#include <gtest/gtest.h>

#include <chrono>

#include "mvip/allocation/allocation_node.hpp"
#include "mvip/runtime/clock.hpp"
#include "mvip/runtime/test_participant.hpp"
#include "stage_fixture.hpp"

namespace mvip::allocation {
namespace {

using namespace std::chrono_literals;

TEST(AllocationNodeOnBus, PublishesTheCurrentsOfACommand) {
  auto participant = runtime::make_test_participant("allocation_bus_test", 12);
  const auto platform = test::shipped_platform();
  AllocationNode node(runtime::NodeContext{*participant, platform, "allocation_bus_test"});
  auto modes = participant->create_writer(bus::topics::kModeState);
  auto commands = participant->create_writer(bus::topics::kWrenchCommand);
  auto currents = participant->create_reader(bus::topics::kCoilCurrents);
  ASSERT_TRUE(modes->wait_for_readers(1, 5s));
  ASSERT_TRUE(commands->wait_for_readers(1, 5s));
  ASSERT_TRUE(currents->wait_for_writers(1, 5s));
  modes->write(test::mode_state(msg::Mode::kIsolate));

  // Resend (new seq) until currents computed in ISOLATE arrive, bounded: the
  // mode state may land after the first commands (those give locked zeros).
  std::vector<msg::CoilCurrents> got;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  std::uint64_t seq = 0;
  auto allocated = [&] { return !got.empty() && !got.back().current.isZero(); };
  while (!allocated() && std::chrono::steady_clock::now() < deadline) {
    auto c = test::command(++seq, test::moderate_wrench(), test::off_centre_pose());
    c.stamp_ns = runtime::monotonic_ns();
    commands->write(c);
    if (currents->wait(100ms)) currents->take_data(got);
  }
  ASSERT_TRUE(allocated());
  const auto& out = got.back();
  AllocationStage reference(platform);
  EXPECT_LT((test::produced_wrench(reference, platform, test::off_centre_pose(), out.current) - test::moderate_wrench()).norm(), 1e-9);
  EXPECT_EQ(out.sensor_seq, 1000 + out.wrench_seq);
  EXPECT_EQ(out.healthy_mask, 0xFF);
  node.housekeeping(runtime::monotonic_ns());
  node.stop(runtime::monotonic_ns());
}

}  // namespace
}  // namespace mvip::allocation
