#include "mvip/control/control_law.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "law_fixture.hpp"

namespace mvip::control {
namespace {

using msg::Mode;
using test::estimate;
using test::mode_state;
using test::tuned_platform;

TEST(ControlLaw, ZeroWrenchBeforeAnyModeStateAndWhileLocked) {
  ControlLaw law(tuned_platform(/*gravity_on=*/true));
  core::Vec6 offset = core::Vec6::Zero();
  offset(core::kZ) = -1e-3;
  msg::WrenchCommand out;
  std::uint64_t k = 0;
  EXPECT_EQ(law.step(estimate(k++, offset), 5, out), StepOutcome::kZeroLocked);  // no ModeState yet
  EXPECT_TRUE(out.wrench.isZero(0.0));
  for (Mode m : {Mode::kLocked, Mode::kEmergencyLocked}) {
    law.set_mode_state(mode_state(m));
    for (int i = 0; i < 100; ++i) {
      ASSERT_EQ(law.step(estimate(k++, offset), 5, out), StepOutcome::kZeroLocked);
      ASSERT_TRUE(out.wrench.isZero(0.0)) << msg::to_string(m);
    }
    EXPECT_EQ(out.mode, m);
  }
}

TEST(ControlLaw, GravityIsFedForwardAtTheCentreWithGravityOn) {
  const auto platform = tuned_platform(/*gravity_on=*/true);
  ControlLaw law(platform);
  law.set_mode_state(mode_state(Mode::kLevitate));
  msg::WrenchCommand out;
  ASSERT_EQ(law.step(estimate(0), 5, out), StepOutcome::kCommanded);
  core::Vec6 expected = core::Vec6::Zero();
  expected(core::kZ) = platform.mass_kg * platform.gravity_mps2;  // 78.48 N up, nothing else
  EXPECT_TRUE(out.wrench.isApprox(expected, 1e-12)) << out.wrench.transpose();
}

TEST(ControlLaw, NoGravityFeedForwardInOrbit) {
  ControlLaw law(tuned_platform(/*gravity_on=*/false));
  law.set_mode_state(mode_state(Mode::kLevitate));
  msg::WrenchCommand out;
  ASSERT_EQ(law.step(estimate(0), 5, out), StepOutcome::kCommanded);
  EXPECT_TRUE(out.wrench.isZero(1e-12)) << out.wrench.transpose();
}

TEST(ControlLaw, LiftOffFromAnOffCentreClampedPoseIsBumpless) {
  const auto platform = tuned_platform(true);
  ControlLaw law(platform);
  core::Vec6 clamped = core::Vec6::Zero();
  clamped << 0.4e-3, -0.3e-3, -1e-3, 2e-3, -1e-3, 0.5e-3;
  msg::WrenchCommand out;
  law.set_mode_state(mode_state(Mode::kLocked));
  std::uint64_t k = 0;
  for (; k < 50; ++k) law.step(estimate(k, clamped), 5, out);
  law.set_mode_state(mode_state(Mode::kLevitate));
  ASSERT_EQ(law.step(estimate(k++, clamped), 5, out), StepOutcome::kCommanded);
  // No P or D kick: the loops start from rest, only the feed-forward acts.
  EXPECT_NEAR(out.wrench(core::kZ), platform.mass_kg * platform.gravity_mps2, 1e-9);
  EXPECT_NEAR(out.wrench.head<2>().norm() + out.wrench.tail<3>().norm(), 0.0, 1e-9);
  // ...and then the integrators pull it towards the centre (x offset > 0 -> force < 0).
  for (int i = 0; i < 200; ++i) law.step(estimate(k++, clamped), 5, out);
  EXPECT_LT(out.wrench(core::kX), 0.0);
}

TEST(ControlLaw, IsolateSwitchesAccelerationCompensationOnAndOtherModesOff) {
  ControlLaw law(tuned_platform());
  for (Mode m : {Mode::kLevitate, Mode::kLocking, Mode::kCalibrate, Mode::kIsolate, Mode::kLevitate}) {
    law.set_mode_state(mode_state(m));
    const bool expect_on = m == Mode::kIsolate;
    EXPECT_EQ(law.controller().mode() == core::ControlMode::kIsolate, expect_on) << msg::to_string(m);
    for (int i = 0; i < core::kDof; ++i) EXPECT_EQ(law.controller().axis(i).accel_compensation_enabled(), expect_on);
  }
}

// Floater at the centre, shaken at 20 Hz along x: only the compensation path
// sees it, so LEVITATE commands nothing along x and ISOLATE does.
double peak_x_force(Mode mode) {
  ControlLaw law(tuned_platform());
  law.set_mode_state(mode_state(mode));
  msg::WrenchCommand out;
  double peak = 0.0;
  for (std::uint64_t k = 0; k < 400; ++k) {
    auto e = estimate(k);
    e.floater_accel(0) = 0.1 * std::sin(2.0 * M_PI * 20.0 * static_cast<double>(k) / 2000.0);
    law.step(e, 5, out);
    peak = std::max(peak, std::abs(out.wrench(core::kX)));
  }
  return peak;
}

TEST(ControlLaw, OnlyIsolateCompensatesTheMeasuredAcceleration) {
  EXPECT_EQ(peak_x_force(Mode::kLevitate), 0.0);
  // K_A = 4 kg, |W_A(20 Hz)| = 1: about 0.4 N once the band-pass has settled.
  EXPECT_GT(peak_x_force(Mode::kIsolate), 0.2);
  EXPECT_LT(peak_x_force(Mode::kIsolate), 0.5);
}

TEST(ControlLaw, RepeatedOrOlderSeqIsIgnoredAndLeavesTheOutputAlone) {
  ControlLaw law(tuned_platform(true));
  law.set_mode_state(mode_state(Mode::kLevitate));
  msg::WrenchCommand out;
  ASSERT_EQ(law.step(estimate(5), 5, out), StepOutcome::kCommanded);
  const auto before = out;
  EXPECT_EQ(law.step(estimate(5), 6, out), StepOutcome::kIgnored);
  EXPECT_EQ(law.step(estimate(3), 7, out), StepOutcome::kIgnored);
  EXPECT_EQ(out, before);
  EXPECT_EQ(law.counters().ignored, 2u);
  EXPECT_EQ(law.step(estimate(6), 8, out), StepOutcome::kCommanded);
  EXPECT_EQ(out.seq, before.seq + 1);
}

TEST(ControlLaw, ASeqDropBeyondTheRestartWindowIsARestartedSensing) {
  ControlLaw law(tuned_platform());
  msg::WrenchCommand out;
  ASSERT_NE(law.step(estimate(10'000), 5, out), StepOutcome::kIgnored);
  EXPECT_EQ(law.step(estimate(0), 6, out), StepOutcome::kZeroLocked);
  EXPECT_EQ(law.counters().restarts, 1u);
}

TEST(ControlLaw, CommandCarriesPoseModeAndTheSensorTrace) {
  ControlLaw law(tuned_platform());
  law.set_mode_state(mode_state(Mode::kIsolate));
  core::Vec6 pose = core::Vec6::Constant(1e-4);
  const auto e = estimate(7, pose);
  msg::WrenchCommand out;
  law.step(e, 123456789, out);
  EXPECT_EQ(out.stamp_ns, 123456789u);
  EXPECT_EQ(out.pose, pose);
  EXPECT_EQ(out.mode, Mode::kIsolate);
  EXPECT_EQ(out.sensor_seq, e.sensor_seq);
  EXPECT_EQ(out.sensor_stamp_ns, e.stamp_ns);
}

TEST(ControlLaw, NonFiniteEstimateIsRejectedDegradesHealthAndTheNextGoodOneRecovers) {
  ControlLaw law(tuned_platform());
  law.set_mode_state(mode_state(Mode::kLevitate));
  msg::WrenchCommand out;
  law.step(estimate(0), 5, out);
  const auto before = out;
  auto bad = estimate(1);
  bad.velocity(2) = std::nan("");
  EXPECT_EQ(law.step(bad, 6, out), StepOutcome::kRejected);
  EXPECT_EQ(out, before);
  EXPECT_EQ(law.assess().state, msg::ComponentState::kDegraded);
  EXPECT_NE(law.assess().detail.find("velocity"), std::string::npos) << law.assess().detail;
  EXPECT_EQ(law.step(estimate(2), 7, out), StepOutcome::kCommanded);
  EXPECT_EQ(law.assess().state, msg::ComponentState::kNominal);
}

TEST(ControlLaw, HealthIsStartingUntilEstimateAndModeStateArrived) {
  ControlLaw law(tuned_platform());
  EXPECT_EQ(law.assess().state, msg::ComponentState::kStarting);
  msg::WrenchCommand out;
  law.step(estimate(0), 5, out);
  EXPECT_EQ(law.assess().state, msg::ComponentState::kStarting);
  EXPECT_NE(law.assess().detail.find("mode_state"), std::string::npos);
  law.set_mode_state(mode_state(Mode::kLocked));
  EXPECT_EQ(law.assess().state, msg::ComponentState::kNominal);
}

TEST(ControlLawConfig, BadTelemetryRateOrConditionBoundIsRefusedByName) {
  ControlLawConfig c;
  c.telemetry_rate_hz = 0.0;
  try {
    ControlLaw law(tuned_platform(), c);
    FAIL() << "accepted telemetry_rate_hz 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("telemetry_rate_hz"), std::string::npos);
  }
  c = {};
  c.max_rectification_condition = 0.5;
  EXPECT_THROW(ControlLaw(tuned_platform(), c), std::invalid_argument);
}

}  // namespace
}  // namespace mvip::control
