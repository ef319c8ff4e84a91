// CalibrationNode on a real Fast DDS participant in this process (domain 15):
// with CALIBRATE on mvip/mode_state, commands and estimates of a floater that
// leaves the envelope end the run with a converged = false result on
// mvip/calibration_result and an Event 800 on mvip/event; the 2 kHz readers
// exist only in CALIBRATE.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "mvip/bus/topics.hpp"
#include "mvip/calibration/calibration_node.hpp"
#include "mvip/runtime/clock.hpp"
#include "mvip/runtime/test_participant.hpp"
#include "run_fixture.hpp"

namespace mvip::calibration {
namespace {

using namespace std::chrono_literals;

// Runs the node's housekeeping at its 100 Hz until `done` holds or 5 s pass.
template <class Pred>
bool housekeep_until(CalibrationNode& node, Pred done) {
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (!done() && std::chrono::steady_clock::now() < deadline) {
    node.housekeeping(runtime::monotonic_ns());
    std::this_thread::sleep_for(10ms);
  }
  return done();
}

TEST(CalibrationNodeOnBus, AnEnvelopeExitPublishesAnAbortedResultAndEvent800) {
  auto participant = runtime::make_test_participant("calibration_bus_test", 15);
  const auto platform = test::platform();
  CalibrationNode node(runtime::NodeContext{*participant, platform, "calibration_bus_test"}, test::fast_config());
  auto modes = participant->create_writer(bus::topics::kModeState);
  auto commands = participant->create_writer(bus::topics::kWrenchCommand);
  auto estimates = participant->create_writer(bus::topics::kStateEstimate);
  auto results = participant->create_reader(bus::topics::kCalibrationResult);
  auto events = participant->create_reader(bus::topics::kEvent);
  ASSERT_TRUE(modes->wait_for_readers(1, 5s));
  ASSERT_TRUE(results->wait_for_writers(1, 5s));
  ASSERT_TRUE(events->wait_for_writers(1, 5s));
  modes->write(test::mode_state(msg::Mode::kCalibrate, runtime::monotonic_ns()));
  ASSERT_TRUE(housekeep_until(node, [&] { return commands->matched_readers() == 1 && estimates->matched_readers() == 1; }));

  // Keep sending out-of-envelope estimates (new seq each) until the result
  // arrives, bounded: the mode state may land after the first ones.
  test::SyntheticLoop loop(test::true_coupling(), platform);
  std::vector<msg::CalibrationResult> got;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (got.empty() && std::chrono::steady_clock::now() < deadline) {
    auto e = loop.estimate();
    e.pose(0) = 3e-3;
    estimates->write(e);
    const auto c = loop.command();
    commands->write(c);
    loop.apply(c);
    if (results->wait(50ms)) results->take_data(got);
  }
  ASSERT_EQ(got.size(), 1u);
  EXPECT_FALSE(got.front().converged);
  EXPECT_EQ(got.front().run_id, 1u);
  std::vector<msg::Event> seen;
  for (int i = 0; i < 50 && seen.empty(); ++i) {
    if (events->wait(100ms)) events->take_data(seen);
  }
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.front().code, 800u);
  EXPECT_EQ(seen.front().severity, msg::Severity::kWarning);
  EXPECT_NE(seen.front().text.find("safe envelope"), std::string::npos) << seen.front().text;
  node.housekeeping(runtime::monotonic_ns());
  node.stop(runtime::monotonic_ns());
}

// Outside CALIBRATE nobody at 2 kHz sends to calibration: its loop readers
// appear when housekeeping sees CALIBRATE and are gone when it sees the mode
// leave, on the bus too (the writers unmatch).
TEST(CalibrationNodeOnBus, ReadsTheLoopTopicsOnlyDuringCalibrate) {
  auto participant = runtime::make_test_participant("calibration_bus_readers", 15);
  const auto platform = test::platform();
  CalibrationNode node(runtime::NodeContext{*participant, platform, "calibration_bus_readers"}, test::fast_config());
  auto modes = participant->create_writer(bus::topics::kModeState);
  auto commands = participant->create_writer(bus::topics::kWrenchCommand);
  auto estimates = participant->create_writer(bus::topics::kStateEstimate);
  ASSERT_TRUE(modes->wait_for_readers(1, 5s));
  modes->write(test::mode_state(msg::Mode::kLevitate, runtime::monotonic_ns()));
  for (int i = 0; i < 20; ++i) {  // 200 ms of housekeeping in LEVITATE
    node.housekeeping(runtime::monotonic_ns());
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_FALSE(node.loop_readers_open());
  EXPECT_EQ(commands->matched_readers(), 0);
  EXPECT_EQ(estimates->matched_readers(), 0);

  modes->write(test::mode_state(msg::Mode::kCalibrate, runtime::monotonic_ns()));
  ASSERT_TRUE(housekeep_until(node, [&] { return commands->matched_readers() == 1 && estimates->matched_readers() == 1; }));
  EXPECT_TRUE(node.loop_readers_open());

  modes->write(test::mode_state(msg::Mode::kLevitate, runtime::monotonic_ns()));
  ASSERT_TRUE(housekeep_until(node, [&] { return commands->matched_readers() == 0 && estimates->matched_readers() == 0; }));
  EXPECT_FALSE(node.loop_readers_open());
  node.stop(runtime::monotonic_ns());
}

}  // namespace
}  // namespace mvip::calibration
