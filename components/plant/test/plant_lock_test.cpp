// The mechanical lock follows the mode: engaged at start and in LOCKED /
// EMERGENCY_LOCKED, engaged in LOCKING once the floater has been held inside
// the capture window (pose and velocity) for its dwell, released
// by any floating mode; a released floater obeys
// the physics (cable in orbit, gravity on the ground).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "plant_fixture.hpp"

namespace mvip::plant {
namespace {

using test::frames_for;
using test::run_answered;

PlantSimulatorConfig ground_test_shaken() {
  PlantSimulatorConfig c;
  c.gravity = true;
  c.excitation = "sine:x:0.98:3";
  return c;
}

TEST(PlantLock, HoldsTheFloaterAtTheCentreWhileLockedDespiteGravityShakeAndCurrents) {
  PlantSimulator sim(core::PlatformConfig{}, ground_test_shaken());
  const auto frames = run_answered(sim, frames_for(sim, 0.45), core::Vec8::Constant(1.0));
  const auto st = sim.status();
  EXPECT_TRUE(st.locked);
  EXPECT_FALSE(st.lifted_off);
  EXPECT_LT(st.relative.as_vector().norm(), 1e-12);
  // The stator did move: 0.98 m/s^2 at 3 Hz is 2.76 mm amplitude, 2.2 mm at t = 0.45 s.
  EXPECT_GT(std::abs(sim.truth().stator.position.x()), 2e-3);
  for (const auto& f : frames) EXPECT_LT(f.psd.cwiseAbs().maxCoeff(), 1e-6);  // 100 nm noise, 10 sigma
  EXPECT_EQ(st.contacts, 0u);
}

TEST(PlantLock, ReleasedInOrbitWithZeroCurrentsStaysNearTheCentre) {
  PlantSimulatorConfig c;
  c.gravity = false;
  PlantSimulator sim(core::PlatformConfig{}, c);
  sim.set_mode(msg::Mode::kLevitate);
  run_answered(sim, frames_for(sim, 1.0));
  const auto st = sim.status();
  EXPECT_FALSE(st.locked);
  EXPECT_TRUE(st.lifted_off);
  EXPECT_FALSE(st.watchdog_tripped);
  EXPECT_LT(st.relative.as_vector().norm(), 1e-9);
  EXPECT_EQ(st.contacts, 0u);
}

TEST(PlantLock, ReleasedWithGravityFallsOntoTheLowerStopAndRaisesAContactEvent) {
  PlantSimulatorConfig c;
  c.gravity = true;
  PlantSimulator sim(core::PlatformConfig{}, c);
  sim.set_mode(msg::Mode::kLevitate);
  // Free fall through the 4 mm stroke takes sqrt(2 * 0.004 / 9.81) = 29 ms.
  run_answered(sim, frames_for(sim, 0.025));
  EXPECT_EQ(sim.status().contacts, 0u);
  run_answered(sim, frames_for(sim, 0.1));
  const auto st = sim.status();
  EXPECT_GE(st.contacts, 1u);
  EXPECT_NE(st.fault_bits & kFaultContact, 0u);
  EXPECT_FALSE(st.lifted_off);
  EXPECT_LT(st.relative.position.z(), -0.0039);
  const auto events = test::events_with_code(sim, kEventContact);
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front().severity, msg::Severity::kError);
  EXPECT_NE(events.front().text.find("on z (- stop)"), std::string::npos) << events.front().text;
}

TEST(PlantLock, LockedOrEmergencyLockedEngageItWherever) {
  for (const auto lock_mode : {msg::Mode::kLocked, msg::Mode::kEmergencyLocked}) {
    PlantSimulatorConfig c;
    c.gravity = true;
    PlantSimulator sim(core::PlatformConfig{}, c);
    sim.set_mode(msg::Mode::kIsolate);
    run_answered(sim, frames_for(sim, 0.1));  // fallen onto the lower stop
    ASSERT_FALSE(sim.status().locked);
    sim.set_mode(lock_mode);
    run_answered(sim, 1);
    EXPECT_TRUE(sim.status().locked);
  }
}

TEST(PlantLock, LockingClosesTheClampsOnlyInsideTheCaptureEnvelope) {
  PlantSimulatorConfig c;
  c.gravity = true;
  PlantSimulator sim(core::PlatformConfig{}, c);
  sim.set_mode(msg::Mode::kLevitate);
  run_answered(sim, frames_for(sim, 0.1));  // 4 mm down, on the stop: far outside 0.2 mm
  sim.set_mode(msg::Mode::kLocking);
  run_answered(sim, frames_for(sim, 0.1));
  EXPECT_FALSE(sim.status().locked);

  PlantSimulatorConfig orbit;
  orbit.gravity = false;
  PlantSimulator centred(core::PlatformConfig{}, orbit);
  centred.set_mode(msg::Mode::kLevitate);
  run_answered(centred, 10);  // floats at the centre
  ASSERT_FALSE(centred.status().locked);
  centred.set_mode(msg::Mode::kLocking);
  run_answered(centred, frames_for(centred, 0.19));  // inside, but not yet for the 0.2 s dwell
  EXPECT_FALSE(centred.status().locked);
  run_answered(centred, frames_for(centred, 0.02));
  EXPECT_TRUE(centred.status().locked);
}

// The cause of LOCK completing 20 ms after EXECUTING against a shaken
// stator: the floater, inertially still, crosses the pose window twice per
// period at the stator's 52 mm/s. The velocity window keeps the clamps open.
TEST(PlantLock, LockingNeverClampsAFloaterMovingRelativeToTheStator) {
  PlantSimulatorConfig c;
  c.gravity = false;
  c.excitation = "sine:x:0.98:3";
  PlantSimulator sim(core::PlatformConfig{}, c);
  sim.set_mode(msg::Mode::kLevitate);
  run_answered(sim, frames_for(sim, 0.5));
  sim.set_mode(msg::Mode::kLocking);
  double crossed = 1.0;
  for (int i = 0; i < frames_for(sim, 2.0); ++i) {
    run_answered(sim, 1);
    crossed = std::min(crossed, std::abs(sim.status().relative.position.x()));
  }
  EXPECT_LT(crossed, 0.2e-3) << "the floater never crossed the pose window: the test proves nothing";
  EXPECT_FALSE(sim.status().locked);
}

TEST(PlantLock, LeavingLockingRestartsTheDwell) {
  PlantSimulatorConfig orbit;
  orbit.gravity = false;
  PlantSimulator sim(core::PlatformConfig{}, orbit);
  sim.set_mode(msg::Mode::kLevitate);
  run_answered(sim, 10);
  sim.set_mode(msg::Mode::kLocking);
  run_answered(sim, frames_for(sim, 0.15));
  sim.set_mode(msg::Mode::kLevitate);  // out of LOCKING for one frame
  run_answered(sim, 1);
  sim.set_mode(msg::Mode::kLocking);
  run_answered(sim, frames_for(sim, 0.15));
  EXPECT_FALSE(sim.status().locked);
}

TEST(PlantLock, LockingNeverOpensClosedClamps) {
  PlantSimulatorConfig c;
  c.gravity = true;
  PlantSimulator sim(core::PlatformConfig{}, c);  // starts locked
  sim.set_mode(msg::Mode::kLocking);               // a LOCK command while LOCKED
  run_answered(sim, frames_for(sim, 0.1));
  EXPECT_TRUE(sim.status().locked);
  EXPECT_LT(sim.status().relative.as_vector().norm(), 1e-12);
}

TEST(PlantLock, ReleaseClearsTheContactBitOfThePreviousLevitation) {
  PlantSimulatorConfig c;
  c.gravity = true;
  PlantSimulator sim(core::PlatformConfig{}, c);
  sim.set_mode(msg::Mode::kLevitate);
  run_answered(sim, frames_for(sim, 0.1));
  ASSERT_NE(sim.status().fault_bits & kFaultContact, 0u);
  sim.set_mode(msg::Mode::kLocked);
  EXPECT_NE(sim.status().fault_bits & kFaultContact, 0u);  // still this levitation's record
  sim.set_mode(msg::Mode::kLevitate);
  EXPECT_EQ(sim.status().fault_bits & kFaultContact, 0u);
}

}  // namespace
}  // namespace mvip::plant
