// ControlNode on a real Fast DDS participant in this process (domain 13):
// with LEVITATE on mvip/mode_state, an estimate on mvip/state_estimate comes
// back as a WrenchCommand carrying its trace, and telemetry follows once
// housekeeping runs.
#include <gtest/gtest.h>

#include <chrono>

#include "law_fixture.hpp"
#include "mvip/control/control_node.hpp"
#include "mvip/runtime/clock.hpp"
#include "mvip/runtime/test_participant.hpp"

namespace mvip::control {
namespace {

using namespace std::chrono_literals;

TEST(ControlNodeOnBus, AnswersAnEstimateWithTheGravityFeedForwardAndTelemetry) {
  auto participant = runtime::make_test_participant("control_bus_test", 13);
  const auto platform = test::tuned_platform(/*gravity_on=*/true);
  ControlNode node(runtime::NodeContext{*participant, platform, "control_bus_test"});
  auto modes = participant->create_writer(bus::topics::kModeState);
  auto estimates = participant->create_writer(bus::topics::kStateEstimate);
  auto commands = participant->create_reader(bus::topics::kWrenchCommand);
  auto telemetry = participant->create_reader(bus::topics::kPlatformTelemetry);
  ASSERT_TRUE(modes->wait_for_readers(1, 5s));
  ASSERT_TRUE(estimates->wait_for_readers(1, 5s));
  ASSERT_TRUE(commands->wait_for_writers(1, 5s));
  ASSERT_TRUE(telemetry->wait_for_writers(1, 5s));
  modes->write(test::mode_state(msg::Mode::kLevitate));

  // Resend (new seq) until a command made in LEVITATE arrives, bounded: the
  // mode state may land after the first estimates (those give locked zeros).
  std::vector<msg::WrenchCommand> got;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  std::uint64_t k = 0;
  auto levitating = [&] { return !got.empty() && got.back().mode == msg::Mode::kLevitate; };
  while (!levitating() && std::chrono::steady_clock::now() < deadline) {
    estimates->write(test::estimate(k++));
    if (commands->wait(100ms)) commands->take_data(got);
  }
  ASSERT_TRUE(levitating());
  const auto& out = got.back();
  EXPECT_NEAR(out.wrench(core::kZ), platform.mass_kg * platform.gravity_mps2, 1e-9);
  EXPECT_GE(out.sensor_seq, 100u);  // the fixture's sensor_seq = k + 100
  // Telemetry leaves from housekeeping (never from the loop thread).
  std::vector<msg::PlatformTelemetry> t;
  const auto telemetry_deadline = std::chrono::steady_clock::now() + 2s;
  while (t.empty() && std::chrono::steady_clock::now() < telemetry_deadline) {
    estimates->write(test::estimate(k++));
    node.housekeeping(runtime::monotonic_ns());
    if (telemetry->wait(10ms)) telemetry->take_data(t);
  }
  EXPECT_FALSE(t.empty());
  node.stop(runtime::monotonic_ns());
}

}  // namespace
}  // namespace mvip::control
