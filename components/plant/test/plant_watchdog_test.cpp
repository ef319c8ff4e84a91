// The coil drivers' hardware watchdog: no CoilCurrents for the timeout while
// levitated -> coils off, lock engaged, reported; held until a lock mode.
#include <gtest/gtest.h>

#include "plant_fixture.hpp"

namespace mvip::plant {
namespace {

using test::currents;
using test::run_answered;

void run_silent(PlantSimulator& sim, int frames) {
  for (int i = 0; i < frames; ++i) sim.next_frame();
}

// 20 ms at 2 kHz = 40 periods.
constexpr int kTimeoutFrames = 40;

class PlantWatchdog : public ::testing::Test {
 protected:
  PlantWatchdog() : sim(core::PlatformConfig{}, PlantSimulatorConfig{}) {
    sim.set_mode(msg::Mode::kLevitate);
    sim.apply(currents(core::Vec8::Constant(0.2)));
  }
  PlantSimulator sim;
};

TEST_F(PlantWatchdog, DoesNotTripBeforeTheTimeout) {
  run_silent(sim, kTimeoutFrames - 1);  // 19.5 ms without currents
  const auto st = sim.status();
  EXPECT_FALSE(st.watchdog_tripped);
  EXPECT_FALSE(st.locked);
  EXPECT_GT(sim.truth().applied_currents_a.minCoeff(), 0.19);
  EXPECT_TRUE(test::events_with_code(sim, kEventWatchdog).empty());
}

TEST_F(PlantWatchdog, ZeroesTheCoilsAndLocksAtTheTimeoutAndReportsIt) {
  run_silent(sim, kTimeoutFrames);
  const auto st = sim.status();
  EXPECT_TRUE(st.watchdog_tripped);
  EXPECT_TRUE(st.locked);
  EXPECT_EQ(sim.truth().applied_currents_a, core::Vec8::Zero());
  EXPECT_NE(st.fault_bits & kFaultWatchdog, 0u);
  const auto events = test::events_with_code(sim, kEventWatchdog);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].severity, msg::Severity::kCritical);
  EXPECT_EQ(events[0].text.rfind("watchdog", 0), 0u) << events[0].text;
}

TEST_F(PlantWatchdog, CurrentsArrivingInTimeKeepItQuiet) {
  run_answered(sim, 4 * kTimeoutFrames, core::Vec8::Constant(0.2));
  sim.apply(test::currents(core::Vec8::Constant(0.2)));  // the last one, at t = 80 ms
  run_silent(sim, kTimeoutFrames - 1);
  EXPECT_FALSE(sim.status().watchdog_tripped);
}

TEST_F(PlantWatchdog, HoldsTheCoilsOffUntilALockModeReArmsIt) {
  run_silent(sim, kTimeoutFrames);
  sim.set_mode(msg::Mode::kLevitate);  // a repeated ModeState must not undo the trip
  run_answered(sim, 5, core::Vec8::Constant(0.5));
  EXPECT_TRUE(sim.status().locked);
  EXPECT_EQ(sim.truth().applied_currents_a, core::Vec8::Zero());
  sim.set_mode(msg::Mode::kEmergencyLocked);
  EXPECT_FALSE(sim.status().watchdog_tripped);
  sim.set_mode(msg::Mode::kLevitate);
  run_answered(sim, 5, core::Vec8::Constant(0.5));
  EXPECT_FALSE(sim.status().locked);
  EXPECT_GT(sim.truth().applied_currents_a.minCoeff(), 0.49);
}

TEST(PlantWatchdogLocked, NeverTripsWhileLocked) {
  PlantSimulator sim(core::PlatformConfig{}, PlantSimulatorConfig{});
  run_silent(sim, 2000);
  EXPECT_FALSE(sim.status().watchdog_tripped);
}

TEST(PlantWatchdogLocked, CountsFromTheReleaseWhenNothingCameBefore) {
  PlantSimulator sim(core::PlatformConfig{}, PlantSimulatorConfig{});
  run_silent(sim, 200);  // locked, no allocator yet
  sim.set_mode(msg::Mode::kLevitate);
  run_silent(sim, kTimeoutFrames - 1);
  EXPECT_FALSE(sim.status().watchdog_tripped);
  run_silent(sim, 1);
  EXPECT_TRUE(sim.status().watchdog_tripped);
}

TEST(PlantWatchdogConfig, TimeoutIsConfigurableAndValidated) {
  PlantSimulatorConfig c;
  c.watchdog_timeout_s = 0.005;  // 10 periods
  PlantSimulator sim(core::PlatformConfig{}, c);
  sim.set_mode(msg::Mode::kLevitate);
  run_silent(sim, 9);
  EXPECT_FALSE(sim.status().watchdog_tripped);
  run_silent(sim, 1);
  EXPECT_TRUE(sim.status().watchdog_tripped);

  c.watchdog_timeout_s = 0.0;
  try {
    PlantSimulator bad(core::PlatformConfig{}, c);
    FAIL() << "a zero watchdog timeout was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("watchdog_timeout_s"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mvip::plant
