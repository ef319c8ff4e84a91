// The clamp driver without a mode manager: after its silence bound it locks
// by itself the way LOCKING does (the clamps close only on a centred, still
// floater, so never off centre), then holds the coils off, since no manager
// is left to order LOCKED; a ModeState again hands the platform back. And
// SafetyState, the typed facts it publishes, on change and at 10 Hz.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "mvip/plant/plant_node.hpp"
#include "mvip/runtime/clock.hpp"
#include "mvip/runtime/test_participant.hpp"
#include "plant_fixture.hpp"

namespace mvip::plant {
namespace {

using test::frames_for;
using test::run_answered;
using namespace std::chrono_literals;

PlantSimulatorConfig in_orbit() {
  PlantSimulatorConfig c;
  c.gravity = false;
  return c;
}

TEST(ClampDriver, UnsupervisedItClampsACentredFloaterThenHoldsTheCoilsOff) {
  PlantSimulator sim(core::PlatformConfig{}, in_orbit());
  sim.set_mode(msg::Mode::kIsolate);
  run_answered(sim, 10);  // floating at the centre
  ASSERT_TRUE(sim.status().lifted_off);
  sim.set_supervisor_lost(true, 3000.0);
  sim.set_mode(msg::Mode::kLocking);  // the watch's fallback for a floating mode
  const auto lost = test::events_with_code(sim, kEventSupervisorLost);
  ASSERT_EQ(lost.size(), 1u);
  EXPECT_EQ(lost[0].severity, msg::Severity::kWarning);
  EXPECT_NE(lost[0].text.find("no ModeState for 3000 ms: locking by itself"), std::string::npos) << lost[0].text;
  run_answered(sim, frames_for(sim, 0.25));  // past the 0.2 s dwell in the capture window
  ASSERT_TRUE(sim.status().locked);
  const auto clamped = test::events_with_code(sim, kEventDriverClamped);
  ASSERT_EQ(clamped.size(), 1u);
  EXPECT_NE(clamped[0].text.find("clamps closed at the centre"), std::string::npos) << clamped[0].text;
  // Control, unsupervised too, still drives the coils: the driver holds them off.
  run_answered(sim, 10, core::Vec8::Constant(1.0));
  const auto st = sim.status();
  EXPECT_FALSE(st.coils_energised);
  EXPECT_LT(st.relative.position.norm(), 0.2e-3) << "clamped inside the capture window";
  const auto s = safety_state(st);
  EXPECT_TRUE(s.clamps_engaged);
  EXPECT_FALSE(s.coils_energised);
  EXPECT_FALSE(s.lifted_off);
  EXPECT_TRUE(s.supervisor_lost);
}

TEST(ClampDriver, UnsupervisedItNeverClampsAFloaterOffCentre) {
  PlantSimulatorConfig c;
  c.gravity = true;
  PlantSimulator sim(core::PlatformConfig{}, c);
  sim.set_mode(msg::Mode::kLevitate);
  run_answered(sim, frames_for(sim, 0.1));  // fallen 4 mm onto the lower stop
  sim.set_supervisor_lost(true, 3000.0);
  sim.set_mode(msg::Mode::kLocking);
  run_answered(sim, frames_for(sim, 1.0));
  const auto st = sim.status();
  EXPECT_FALSE(st.locked);
  EXPECT_TRUE(st.contact);
  EXPECT_FALSE(safety_state(st).lifted_off);
  EXPECT_TRUE(safety_state(st).contact);
  EXPECT_TRUE(test::events_with_code(sim, kEventDriverClamped).empty());
}

TEST(ClampDriver, AModeStateAgainHandsTheCoilsBackToTheModeManager) {
  PlantSimulator sim(core::PlatformConfig{}, in_orbit());  // starts clamped
  sim.set_supervisor_lost(true, 3000.0);
  sim.set_mode(msg::Mode::kLocked);  // the fallback keeps a clamped platform clamped
  const auto lost = test::events_with_code(sim, kEventSupervisorLost);
  ASSERT_EQ(lost.size(), 1u);
  EXPECT_NE(lost[0].text.find("clamps kept engaged, coils off"), std::string::npos) << lost[0].text;
  run_answered(sim, 5, core::Vec8::Constant(0.5));
  EXPECT_FALSE(sim.status().coils_energised);
  sim.set_supervisor_lost(false);
  sim.set_mode(msg::Mode::kLocked);
  run_answered(sim, 5, core::Vec8::Constant(0.5));
  EXPECT_TRUE(sim.status().coils_energised) << "a supervised plant applies what allocation sends";
  EXPECT_FALSE(safety_state(sim.status()).supervisor_lost);
  EXPECT_TRUE(test::events_with_code(sim, kEventSupervisorLost).empty()) << "once per silence";
}

// The whole path on a real bus: ModeState LEVITATE, then silence; the node's
// watch trips after its bound, the clamps close at the centre, and
// SafetyState and the events say so.
TEST(ClampDriver, OnTheBusSilenceAfterTheBoundLocksTheFloaterAndSafetyStateSaysSo) {
  auto participant = runtime::make_test_participant("plant_clamp_driver_test", 14);
  const core::PlatformConfig platform;
  auto modes = participant->create_writer(bus::topics::kModeState);
  auto safety = participant->create_reader(bus::topics::kSafetyState);
  auto events = participant->create_reader(bus::topics::kEvent);
  PlantOptions options;
  options.gravity = "off";
  options.watchdog_ms = 600000.0;  // nobody answers with currents here: the watchdog is not under test
  options.supervisor_silence_ms = 300.0;
  PlantNode node(runtime::NodeContext{*participant, platform, "plant"}, options);
  ASSERT_TRUE(modes->wait_for_readers(1, 10s));
  msg::ModeState levitate;
  levitate.epoch = 1;
  levitate.seq = 1;
  levitate.mode = msg::Mode::kLevitate;
  modes->write(levitate);

  std::vector<msg::SafetyState> states;
  std::vector<msg::Event> got;
  bool floated = false, locked_unsupervised = false;
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (!locked_unsupervised && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
    node.housekeeping(runtime::monotonic_ns());
    states.clear();
    safety->take_data(states);
    events->take_data(got);
    for (const auto& s : states) {
      if (s.lifted_off && !s.clamps_engaged) floated = true;
      if (floated && s.clamps_engaged && s.supervisor_lost && !s.coils_energised) locked_unsupervised = true;
    }
  }
  node.stop(runtime::monotonic_ns());
  EXPECT_TRUE(floated) << "LEVITATE never released the clamps";
  EXPECT_TRUE(locked_unsupervised) << "the clamp driver did not lock by itself";
  bool said_lost = false, said_clamped = false;
  for (const auto& e : got) {
    said_lost = said_lost || (e.code == kEventSupervisorLost && e.text.find("300 ms") != std::string::npos);
    said_clamped = said_clamped || e.code == kEventDriverClamped;
  }
  EXPECT_TRUE(said_lost);
  EXPECT_TRUE(said_clamped);
}

}  // namespace
}  // namespace mvip::plant
