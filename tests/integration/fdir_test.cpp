// Failure detection over the distributed loop. A single open coil during
// ISOLATE is tolerated (allocation redistributes over the seven others); two
// failed horizontal coils leave a DOF uncontrollable and health locks the
// platform before the floater reaches a stop; a flight process killed with
// SIGKILL is detected by health and the platform goes to a safe state.
#include <gtest/gtest.h>

#include <csignal>

#include "system_test_support.hpp"

namespace mvip::integration {
namespace {

constexpr double kFaultS = 12.0;  // platform time: after LEVITATE and ISOLATE have settled

std::string fault_at(const std::string& what) { return what + "@" + std::to_string(kFaultS); }

TEST(Fdir, SingleCoilFailureDuringIsolateKeepsIsolating) {
  FlightSystemSpec spec;
  spec.domain = 34;
  spec.plant_args = {"--fault", fault_at("coil-open:3")};
  RunningSystem s(spec);
  ASSERT_TRUE(ready(s));
  ASSERT_TRUE(s.completes(msg::Mode::kLevitate));
  ASSERT_TRUE(s.completes(msg::Mode::kIsolate));
  wait_platform_time(s.probe, kFaultS + 3.0, 120s);
  const auto estimates = s.probe.collect_estimates(2000, 60s);
  ASSERT_EQ(estimates.size(), 2000u) << s.system.logs();
  const auto state = s.probe.mode_state();
  ASSERT_TRUE(state);
  EXPECT_EQ(state->mode, msg::Mode::kIsolate) << s.system.logs();
  EXPECT_EQ(state->coil_health_mask & 0x04, 0) << "coil 3 is still marked healthy";
  EXPECT_EQ(state->coil_health_mask | 0x04, 0xFF) << "another coil was marked failed";
  EXPECT_LT(max_abs_pose_translation(estimates), 100e-6);
  std::printf("  coil 3 open at %.0f s: mode %s, coil mask 0x%02X, max |translation| %.1f um\n", kFaultS,
              msg::to_string(state->mode), state->coil_health_mask, max_abs_pose_translation(estimates) * 1e6);
  EXPECT_FALSE(s.probe.wait_for_event(510, "", 0ms)) << "the floater touched an end stop";
}

TEST(Fdir, LosingControllabilityLocksWithoutTouchingTheStator) {
  FlightSystemSpec spec;
  spec.domain = 35;
  spec.plant_args = {"--fault", fault_at("coil-open:1"), "--fault", fault_at("coil-open:5")};
  RunningSystem s(spec);
  ASSERT_TRUE(ready(s));
  ASSERT_TRUE(s.completes(msg::Mode::kLevitate));
  ASSERT_TRUE(s.completes(msg::Mode::kIsolate));
  wait_platform_time(s.probe, kFaultS, 120s);
  ASSERT_TRUE(s.probe.wait_for_mode(msg::Mode::kEmergencyLocked, 30s)) << s.system.logs();
  const auto lock = s.probe.wait_for_event(400, "", 5s);
  ASSERT_TRUE(lock);
  std::printf("  coils 1 and 5 open: %s\n", lock->text.c_str());
  EXPECT_FALSE(s.probe.wait_for_event(510, "", 1s)) << "the floater touched an end stop";
  EXPECT_NE(s.system.logs(1u << 24).find("health: event 400: emergency lock: healthy coils cannot produce"),
            std::string::npos) << "health did not log the emergency lock\n" << s.system.logs();
  // Leaving the emergency lock needs the operator, and only once the fault has gone.
  const auto levitate = s.command(msg::Mode::kLevitate, 10s);
  EXPECT_EQ(levitate.final_stage, msg::AckStage::kRejected);
  EXPECT_NE(levitate.reason.find("emergency lock not acknowledged"), std::string::npos) << levitate.reason;
  const auto ack = s.acknowledge_fault();
  EXPECT_EQ(ack.final_stage, msg::AckStage::kRejected);
  EXPECT_NE(ack.reason.find("fault still active: healthy coils cannot produce"), std::string::npos) << ack.reason;
  EXPECT_EQ(s.probe.mode_state()->mode, msg::Mode::kEmergencyLocked);
  EXPECT_EQ(s.system.not_running(), "") << s.system.logs();
}

// Real-time pacing: in lock-step the plant would wait for the dead process.
class KilledProcess : public ::testing::TestWithParam<const char*> {};

TEST_P(KilledProcess, IsDetectedAndThePlatformGoesToASafeState) {
  const std::string victim = GetParam();
  FlightSystemSpec spec;
  spec.domain = victim == "control" ? 36 : 37;
  spec.pacing = "realtime";
  RunningSystem s(spec);
  ASSERT_TRUE(ready(s));
  ASSERT_TRUE(s.completes(msg::Mode::kLevitate));
  ASSERT_TRUE(s.completes(msg::Mode::kIsolate));
  const auto killed_at = std::chrono::steady_clock::now();
  s.system.process(victim).send_signal(SIGKILL);
  ASSERT_TRUE(s.probe.wait_for_mode(msg::Mode::kEmergencyLocked, 10s)) << s.system.logs();
  const double detected_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed_at).count();
  const auto lock = s.probe.wait_for_event(400, "emergency lock: ", 2s);  // health's order, not the plant's watchdog
  ASSERT_TRUE(lock) << s.system.logs();
  EXPECT_EQ(lock->source, "health");
  std::printf("  kill -9 %s: EMERGENCY_LOCKED after %.3f s (%s)\n", victim.c_str(), detected_s, lock->text.c_str());
  EXPECT_LT(detected_s, 2.0);  // the documented bound: liveliness lease 0.5 s + health's 10 ms poll, with margin
  EXPECT_FALSE(s.probe.wait_for_event(510, "", 1s)) << "the floater touched an end stop";
  EXPECT_EQ(s.system.not_running(), victim + " (exit 137) ") << s.system.logs();
}

INSTANTIATE_TEST_SUITE_P(Flight, KilledProcess, ::testing::Values("control", "allocation"));

}  // namespace
}  // namespace mvip::integration
