// FDIR rules of docs/operations.md: component lost (heartbeat age,
// liveliness, FAULT state, loop silence while floating), coil health
// (reported, or persistent saturation with a residual), controllability of
// the healthy set, near the stroke limit; events on rising edges only.
#include <gtest/gtest.h>

#include "mvip/health/fault_monitor.hpp"

using namespace mvip;
using namespace mvip::health;
using msg::Mode;

namespace {

constexpr std::uint64_t kMs = 1'000'000;
constexpr std::uint64_t kS = 1'000'000'000;

msg::HealthStatus status(const std::string& name, std::uint8_t coil_mask = 0xFF,
                         msg::ComponentState state = msg::ComponentState::kNominal) {
  msg::HealthStatus s;
  s.component_name = name;
  s.state = state;
  s.coil_health_mask = coil_mask;
  return s;
}

void report_all(FaultMonitor& f, std::uint64_t t, std::uint8_t plant_mask = 0xFF) {
  for (const char* n : {"sensing", "control", "allocation"}) f.on_health(status(n), t);
  f.on_health(status("plant", plant_mask), t);
}

msg::StateEstimate estimate_at(const core::Vec6& pose, std::uint16_t valid = 0xFFF) {
  msg::StateEstimate e;
  e.pose = pose;
  e.valid_mask = valid;
  return e;
}

core::Vec6 axis(int i, double v) {
  core::Vec6 p = core::Vec6::Zero();
  p(i) = v;
  return p;
}

int count_code(const FdirAssessment& a, std::uint32_t code) {
  int n = 0;
  for (const auto& e : a.events) n += e.code == code;
  return n;
}

const core::PlatformConfig kPlatform{};

}  // namespace

TEST(FaultMonitor, EveryoneReportingIsHealthy) {
  FaultMonitor f(kPlatform);
  report_all(f, 0);
  const auto a = f.assess(Mode::kLocked, kS);
  EXPECT_EQ(a.coil_health_mask, 0xFF);
  EXPECT_TRUE(a.controllable);
  EXPECT_TRUE(a.lost.empty());
  EXPECT_FALSE(a.near_stroke_limit);
  EXPECT_FALSE(a.emergency_lock_reason);
  EXPECT_TRUE(a.events.empty());
}

TEST(FaultMonitor, HeartbeatOlderThanThreePeriodsIsLostAndOrdersALock) {
  FaultMonitor f(kPlatform);
  report_all(f, 0);
  for (const char* n : {"sensing", "allocation"}) f.on_health(status(n), 2 * kS);
  EXPECT_TRUE(f.assess(Mode::kLocked, 3 * kS).lost.empty()) << "3 s is the bound itself";
  auto a = f.assess(Mode::kLocked, 3 * kS + 1);
  ASSERT_EQ(a.lost.size(), 1u);
  EXPECT_EQ(a.lost[0].rfind("control: no heartbeat for", 0), 0u) << a.lost[0];
  ASSERT_TRUE(a.emergency_lock_reason);
  EXPECT_NE(a.emergency_lock_reason->find("lost control"), std::string::npos);
  EXPECT_EQ(count_code(a, 300), 1);
  EXPECT_EQ(count_code(f.assess(Mode::kLocked, 3 * kS + 2), 300), 0) << "one event per loss";
  report_all(f, 4 * kS);
  EXPECT_FALSE(f.assess(Mode::kLocked, 4 * kS).emergency_lock_reason);
}

TEST(FaultMonitor, ComponentNeverHeardIsLostAfterTheGrace) {
  FaultMonitor f(kPlatform, {}, 10 * kS);
  EXPECT_TRUE(f.assess(Mode::kLocked, 13 * kS).lost.empty());
  const auto a = f.assess(Mode::kLocked, 13 * kS + 1);
  ASSERT_EQ(a.lost.size(), 3u);
  EXPECT_EQ(a.lost[0], "sensing: never reported");
}

TEST(FaultMonitor, LivelinessLossIsImmediateAndTheNextReportClearsIt) {
  FaultMonitor f(kPlatform);
  report_all(f, 0);
  f.on_liveliness_lost("sensing", 100 * kMs);
  auto a = f.assess(Mode::kLocked, 100 * kMs);
  ASSERT_EQ(a.lost.size(), 1u);
  EXPECT_EQ(a.lost[0], "sensing: liveliness lost");
  f.on_health(status("sensing"), 200 * kMs);
  EXPECT_TRUE(f.assess(Mode::kLocked, 200 * kMs).lost.empty());
}

TEST(FaultMonitor, FlightComponentInFaultStateCountsAsLost) {
  FaultMonitor f(kPlatform);
  report_all(f, 0);
  auto s = status("control", 0xFF, msg::ComponentState::kFault);
  s.detail = "gains diverged";
  f.on_health(s, 1);
  const auto a = f.assess(Mode::kLocked, 2);
  ASSERT_EQ(a.lost.size(), 1u);
  EXPECT_EQ(a.lost[0], "control: reports FAULT (gains diverged)");
}

TEST(FaultMonitor, CoilReportedFailedIsMaskedButOneCoilKeepsControl) {
  FaultMonitor f(kPlatform);
  report_all(f, 0, 0xFE);  // plant: coil 1 failed
  f.on_health(status("control", 0x00), 0);  // not a coil reporter: its mask is ignored
  f.on_health(status("coil_drivers", 0x00, msg::ComponentState::kStarting), 0);  // starting: ignored
  const auto a = f.assess(Mode::kLevitate, 0);
  EXPECT_EQ(a.coil_health_mask, 0xFE);
  EXPECT_TRUE(a.controllable);
  ASSERT_EQ(count_code(a, 200), 1);
  EXPECT_EQ(a.events[0].text, "coil 1 reported failed");
  EXPECT_FALSE(a.emergency_lock_reason);
}

TEST(FaultMonitor, AnyTwoHorizontalOrTwoVerticalCoilsLostIsUncontrollable) {
  // Section 2.1 claims only the 1/5 and 3/7 pairs matter; the rank of eq. 1b says otherwise.
  struct Case { int a, b; bool controllable; };
  for (const Case c : {Case{1, 5, false}, Case{1, 3, false}, Case{3, 7, false}, Case{2, 4, false},
                       Case{6, 8, false}, Case{1, 2, true}, Case{3, 8, true}}) {
    FaultMonitor f(kPlatform);
    report_all(f, 0, static_cast<std::uint8_t>(0xFF & ~(1u << (c.a - 1)) & ~(1u << (c.b - 1))));
    const auto a = f.assess(Mode::kLevitate, 0);
    EXPECT_EQ(a.controllable, c.controllable) << "coils " << c.a << ", " << c.b;
    EXPECT_EQ(a.emergency_lock_reason.has_value(), !c.controllable);
  }
}

TEST(FaultMonitor, NearStrokeAboveEightyPercentOfTheLimit) {
  FaultMonitor f(kPlatform);
  report_all(f, 0);
  auto near = [&](const core::Vec6& p, std::uint16_t valid = 0xFFF) {
    f.on_state_estimate(estimate_at(p, valid), 0);
    return f.assess(Mode::kLocked, 0).near_stroke_limit;
  };
  EXPECT_FALSE(near(axis(0, 3.9e-3)));   // x stroke 5 mm: bound 4 mm
  EXPECT_TRUE(near(axis(0, -4.1e-3)));
  EXPECT_FALSE(near(axis(2, 3.1e-3)));   // z stroke 4 mm: bound 3.2 mm
  EXPECT_TRUE(near(axis(2, 3.3e-3)));
  EXPECT_TRUE(near(axis(5, 0.081)));     // rotation limit 0.1 rad: bound 0.08 rad
  EXPECT_FALSE(near(axis(0, 4.5e-3), 0xFFF & ~0x04)) << "a PSD channel invalid: the pose is not trusted";
}

TEST(FaultMonitor, NearStrokeOrdersALockAndWarnsOncePerExcursion) {
  FaultMonitor f(kPlatform);
  report_all(f, 0);
  f.on_state_estimate(estimate_at(axis(1, 4.5e-3)), 0);
  auto a = f.assess(Mode::kIsolate, 0);
  ASSERT_TRUE(a.emergency_lock_reason);
  EXPECT_EQ(*a.emergency_lock_reason, "floater near the stroke limit");
  EXPECT_EQ(count_code(a, 500), 1);
  EXPECT_EQ(count_code(f.assess(Mode::kIsolate, 1), 500), 0);
}

TEST(FaultMonitor, PersistentSaturationWithResidualMarksTheCoilUnhealthy) {
  FaultMonitor f(kPlatform);
  report_all(f, 0);
  msg::CoilCurrents c;
  c.healthy_mask = 0xFF;
  c.saturated_mask = 0x04;  // coil 3
  c.residual(1) = 1.0;      // 1 N of Fy not produced
  std::uint64_t t = 0;
  for (; t < 500 * kMs; t += 10 * kMs) f.on_coil_currents(c, t);
  EXPECT_EQ(f.assess(Mode::kLevitate, t).coil_health_mask, 0xFF) << "0.49 s is shorter than the persistence";
  f.on_coil_currents(c, t);
  const auto a = f.assess(Mode::kLevitate, t);
  EXPECT_EQ(a.coil_health_mask, 0xFB);
  ASSERT_EQ(count_code(a, 200), 1);
  EXPECT_EQ(a.events[0].text.rfind("coil 3 saturated for", 0), 0u) << a.events[0].text;
  f.clear_coil_evidence();
  EXPECT_EQ(f.assess(Mode::kLevitate, t).coil_health_mask, 0xFF);
}

TEST(FaultMonitor, SaturationWithoutResidualIsNotEvidence) {
  FaultMonitor f(kPlatform);
  report_all(f, 0);
  msg::CoilCurrents c;
  c.healthy_mask = 0xFF;
  c.saturated_mask = 0x04;
  c.residual(1) = 0.4;  // under the 0.5 N bound: the wrench was still produced
  for (std::uint64_t t = 0; t <= 2 * kS; t += 10 * kMs) f.on_coil_currents(c, t);
  EXPECT_EQ(f.assess(Mode::kLevitate, 2 * kS).coil_health_mask, 0xFF);
}

TEST(FaultMonitor, SaturationEvidenceNeverCostsADegreeOfFreedom) {
  FaultMonitor f(kPlatform);
  report_all(f, 0, 0xBF);  // coil 7 already failed: coil 3 is the only -/+y actuator left
  msg::CoilCurrents c;
  c.healthy_mask = 0xBF;
  c.saturated_mask = 0x04;
  c.residual(1) = 1.0;
  for (std::uint64_t t = 0; t <= 2 * kS; t += 10 * kMs) f.on_coil_currents(c, t);
  const auto a = f.assess(Mode::kLevitate, 2 * kS);
  EXPECT_EQ(a.coil_health_mask, 0xBF);
  EXPECT_TRUE(a.controllable);
}

TEST(FaultMonitor, LoopSilenceCountsOnlyWhileFloating) {
  FaultMonitor f(kPlatform);
  report_all(f, 0);
  EXPECT_TRUE(f.assess(Mode::kLocked, 2 * kS).lost.empty()) << "no loop streams needed while locked";
  report_all(f, 2 * kS);
  f.assess(Mode::kLevitate, 2 * kS);  // floating starts
  const std::uint64_t t = 2 * kS + 40 * kMs;
  f.on_state_estimate(estimate_at(core::Vec6::Zero()), t);
  f.on_wrench_command(msg::WrenchCommand{}, t);
  f.on_coil_currents(msg::CoilCurrents{}, t);
  EXPECT_TRUE(f.assess(Mode::kLevitate, t + 60 * kMs).lost.empty());
  f.on_state_estimate(estimate_at(core::Vec6::Zero()), t + 60 * kMs);
  f.on_wrench_command(msg::WrenchCommand{}, t + 60 * kMs);
  const auto a = f.assess(Mode::kLevitate, t + 60 * kMs + 1);
  ASSERT_EQ(a.lost.size(), 1u);
  EXPECT_EQ(a.lost[0].rfind("allocation: coil_currents silent for", 0), 0u) << a.lost[0];
}

TEST(FaultMonitor, SaysWhichLoopStreamsAreIdleInAnyMode) {
  FaultMonitor f(kPlatform);
  report_all(f, 0);
  EXPECT_EQ(f.assess(Mode::kLocked, kS).loop_idle_reason,
            "state_estimate never heard, wrench_command never heard, coil_currents never heard");
  f.on_state_estimate(estimate_at(core::Vec6::Zero()), kS);
  f.on_wrench_command(msg::WrenchCommand{}, kS);
  f.on_coil_currents(msg::CoilCurrents{}, kS);
  EXPECT_EQ(f.assess(Mode::kLocked, kS + 60 * kMs).loop_idle_reason, "");
  f.on_state_estimate(estimate_at(core::Vec6::Zero()), kS + 70 * kMs);
  f.on_wrench_command(msg::WrenchCommand{}, kS + 70 * kMs);
  const auto a = f.assess(Mode::kLocked, kS + 70 * kMs);
  EXPECT_EQ(a.loop_idle_reason, "coil_currents silent");
  EXPECT_FALSE(a.emergency_lock_reason) << "an idle loop while locked is no fault";
}

TEST(FaultMonitor, BadConfigurationThrowsNamingTheField) {
  FaultMonitorConfig c;
  c.stroke_fraction = 1.5;
  EXPECT_THROW(
      {
        try {
          FaultMonitor f(kPlatform, c);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("stroke_fraction"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
}

// ---- the 100 Hz monitor streams and the deadline-miss rate

namespace {

// Every monitor stream heard at `t`, as health's 100 Hz poll stamps it.
void hear_monitors(FaultMonitor& f, std::uint64_t t, bool control_too = true) {
  f.on_state_estimate(estimate_at(core::Vec6::Zero()), t);
  if (control_too) f.on_wrench_command(msg::WrenchCommand{}, t);
  f.on_coil_currents(msg::CoilCurrents{}, t);
}

msg::HealthStatus loop_report(const std::string& name, std::uint32_t cycles, std::uint32_t misses,
                              std::uint64_t stamp_ns) {
  auto s = status(name);
  s.stamp_ns = stamp_ns;
  s.loop.last_second_end_ns = stamp_ns - 300 * kMs;
  s.loop.last_second_cycles = cycles;
  s.loop.last_second_misses = misses;
  return s;
}

}  // namespace

TEST(FaultMonitor, ASilentHundredHertzMonitorStreamIsLostWithinTheBound) {
  FaultMonitor f(kPlatform);
  report_all(f, 0);
  std::uint64_t t = kS;
  f.assess(Mode::kIsolate, t);
  for (; t < 2 * kS; t += 10 * kMs) {  // a second of 100 Hz samples: never silent
    hear_monitors(f, t);
    ASSERT_TRUE(f.assess(Mode::kIsolate, t).lost.empty()) << t;
  }
  const std::uint64_t last_wrench = t - 10 * kMs;
  for (; t <= last_wrench + 60 * kMs; t += 10 * kMs) {  // control falls silent
    hear_monitors(f, t, false);
    ASSERT_TRUE(f.assess(Mode::kIsolate, t).lost.empty()) << "within 60 ms of the last sample: " << t - last_wrench;
  }
  hear_monitors(f, t, false);
  const auto a = f.assess(Mode::kIsolate, t);  // the first poll after the bound
  ASSERT_EQ(a.lost.size(), 1u);
  EXPECT_EQ(a.lost[0].rfind("control: wrench_command silent for 70 ms", 0), 0u) << a.lost[0];
  EXPECT_TRUE(a.emergency_lock_reason.has_value());
  EXPECT_EQ(count_code(a, 300), 1);
}

TEST(FaultMonitor, AMissRateOverTheThresholdWarnsOnceAndClearsWhenTheLoopRecovers) {
  FaultMonitor f(kPlatform);
  report_all(f, 0);
  f.on_health(loop_report("control", 2000, 21, kS), kS);  // 1.05 % > 1 %
  auto a = f.assess(Mode::kLocked, kS);
  ASSERT_EQ(a.late_loops.size(), 1u);
  EXPECT_EQ(a.late_loops[0], "control: 1.05 % deadline misses (21 of 2000) in the last second");
  EXPECT_EQ(count_code(a, 310), 1);
  EXPECT_FALSE(a.emergency_lock_reason) << "late is degraded, not lost";
  EXPECT_TRUE(a.lost.empty());

  f.on_health(loop_report("control", 2000, 400, 2 * kS), 2 * kS);  // still late: no second event
  a = f.assess(Mode::kLocked, 2 * kS);
  EXPECT_EQ(a.late_loops.size(), 1u);
  EXPECT_EQ(count_code(a, 310), 0);

  f.on_health(loop_report("control", 2000, 20, 3 * kS), 3 * kS);  // exactly 1 %: not over
  a = f.assess(Mode::kLocked, 3 * kS);
  EXPECT_TRUE(a.late_loops.empty());

  f.on_health(loop_report("control", 2000, 100, 4 * kS), 4 * kS);  // late again: a new event
  EXPECT_EQ(count_code(f.assess(Mode::kLocked, 4 * kS), 310), 1);
}

TEST(FaultMonitor, AMissRateAtOrUnderTheThresholdOrOnStaleOrThinStatisticsIsNoFinding) {
  FaultMonitor f(kPlatform);
  report_all(f, 0);
  f.on_health(loop_report("sensing", 2000, 20, kS), kS);  // 1 %: at the threshold
  f.on_health(loop_report("control", 50, 50, kS), kS);    // every cycle late, but only 50 of them
  auto stale = loop_report("allocation", 2000, 2000, 10 * kS);
  stale.loop.last_second_end_ns = 7 * kS;                 // a loop that stopped 3 s ago
  f.on_health(stale, kS);
  f.on_health(loop_report("plant", 2000, 2000, kS), kS);  // not a loop component judged
  const auto a = f.assess(Mode::kIsolate, kS);
  EXPECT_TRUE(a.late_loops.empty()) << (a.late_loops.empty() ? "" : a.late_loops.front());
  EXPECT_EQ(count_code(a, 310), 0);
}

TEST(FaultMonitor, BadMissRateConfigurationThrowsNamingTheField) {
  FaultMonitorConfig c;
  c.miss_rate_threshold = 1.0;
  try {
    FaultMonitor f(kPlatform, c);
    FAIL() << "accepted a threshold of 100 %";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("miss_rate_threshold"), std::string::npos) << e.what();
  }
}
