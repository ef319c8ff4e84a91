// HealthNode on a real Fast DDS participant in this process (domain 13): a
// burst of commands is judged a bounded number per step, so that a flood
// cannot stretch the step that also runs FDIR; none is lost on the way.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "../src/health_node.hpp"
#include "mvip/bus/topics.hpp"
#include "mvip/runtime/clock.hpp"
#include "mvip/runtime/test_participant.hpp"

namespace mvip::health {
namespace {

using namespace std::chrono_literals;

msg::ModeCommand junk(std::uint64_t id) {
  msg::ModeCommand c;
  c.command_id = id;
  c.requested_mode = static_cast<msg::Mode>(77);  // no mode: rejected, but received and counted
  c.issuer = "ground";
  c.issued_ns = runtime::monotonic_ns();
  return c;
}

TEST(HealthNodeOnBus, JudgesABoundedNumberOfCommandsPerStepAndLosesNone) {
  auto participant = runtime::make_test_participant("health_bus_test", 13);
  const core::PlatformConfig platform{};
  HealthOptions options;
  options.mode_state_period_s = 1e-6;  // a ModeState (with the counters) after every step
  options.intake.max_commands_per_step = 8;
  HealthNode node(runtime::NodeContext{*participant, platform, "health_bus_test"}, options);
  auto commands = participant->create_writer(bus::topics::kModeCommand);
  auto states = participant->create_reader(bus::topics::kModeState);
  ASSERT_TRUE(commands->wait_for_readers(1, 5s));
  ASSERT_TRUE(states->wait_for_writers(1, 5s));
  constexpr std::uint64_t kBurst = 20;
  for (std::uint64_t id = 1; id <= kBurst; ++id) commands->write(junk(id));
  std::this_thread::sleep_for(300ms);  // the whole burst in health's reader before its first step

  std::uint64_t received = 0, largest_step = 0;
  for (int step = 0; step < 50 && received < kBurst; ++step) {
    node.housekeeping(runtime::monotonic_ns());
    std::vector<msg::ModeState> got;
    for (auto until = std::chrono::steady_clock::now() + 2s; got.empty() && std::chrono::steady_clock::now() < until;) {
      if (states->wait(100ms)) states->take_data(got);
    }
    ASSERT_FALSE(got.empty()) << "no ModeState after step " << step;
    largest_step = std::max(largest_step, got.back().commands_received - received);
    received = got.back().commands_received;
  }
  EXPECT_EQ(received, kBurst) << "commands lost";
  EXPECT_EQ(largest_step, 8u) << "commands judged in one step";
  node.stop(runtime::monotonic_ns());
}

TEST(HealthNodeOnBus, ABudgetOfNoCommandsIsRefused) {
  auto participant = runtime::make_test_participant("health_bus_budget_test", 13);
  const core::PlatformConfig platform{};
  HealthOptions options;
  options.intake.max_commands_per_step = 0;
  try {
    HealthNode node(runtime::NodeContext{*participant, platform, "health_bus_budget_test"}, options);
    FAIL() << "a health that never takes a command started";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_commands_per_step"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mvip::health
