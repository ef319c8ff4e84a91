// Mode cycling over the distributed loop (issue 13): LEVITATE, ISOLATE,
// CALIBRATE and LOCK in several orders with the stator under micro-vibration,
// each step reached first time, no retries; every LEVITATE after a LOCK lifts
// off like the first. LOCK returns the floater to the centre and clamps it only
// inside the capture window, also against the stator shaken at the worst case
// (0.1 g at 3 Hz), where the floater is inertially still and 2.8 mm off centre
// when LOCK arrives; a LEVITATE there lifts off without touching anything or
// nearing the stroke limit, and LEVITATE, ISOLATE and LOCK complete first
// time on that shake (on Fast DDS and on Cyclone DDS).
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>

#include "system_test_support.hpp"

namespace mvip::integration {
namespace {

double seconds_between(const ground::CommandOutcome& o, msg::AckStage from, msg::AckStage to) {
  std::uint64_t a = 0, b = 0;
  for (const auto& s : o.stages) {
    if (s.stage == from) a = s.stamp_ns;
    if (s.stage == to) b = s.stamp_ns;
  }
  return a && b ? static_cast<double>(b - a) * 1e-9 : -1.0;
}

// One command that must complete first time; returns its EXECUTING -> COMPLETED time (s).
double step(RunningSystem& s, msg::Mode mode, int cycle, std::chrono::milliseconds wait = 60s) {
  std::printf(" cycle %d: %s\n", cycle, mode == msg::Mode::kLocked ? "LOCK" : msg::to_string(mode));
  const auto outcome = s.command(mode, wait);
  EXPECT_EQ(outcome.final_stage, msg::AckStage::kCompleted)
      << "cycle " << cycle << " " << msg::to_string(mode) << ": " << outcome.reason << "\n" << s.system.logs();
  return seconds_between(outcome, msg::AckStage::kExecuting, msg::AckStage::kCompleted);
}

void expect_no_fault_events(RunningSystem& s) {
  EXPECT_FALSE(s.probe.wait_for_event(400, "", 0ms)) << "an emergency lock\n" << s.system.logs();
  EXPECT_FALSE(s.probe.wait_for_event(500, "", 0ms)) << "near the stroke limit";
  EXPECT_FALSE(s.probe.wait_for_event(510, "", 0ms)) << "the floater touched an end stop";
}

// 0.2 mg at 3 Hz throughout: 5.6 um and 0.11 mm/s of stator motion, inside
// the settle entry band even for an inertially still (isolating) floater.
TEST(ModeCycling, SixCyclesInSeveralOrdersReachEveryStepFirstTimeOnAVibratingStator) {
  FlightSystemSpec spec;
  spec.domain = 48;
  spec.run_for_s = 420.0;
  spec.plant_args = {"--excitation", "sine:x:0.002:3"};
  RunningSystem s(spec);
  ASSERT_TRUE(ready(s));
  using M = msg::Mode;
  const std::vector<std::vector<M>> cycles = {
      {M::kLevitate, M::kIsolate, M::kLocked},
      {M::kLevitate, M::kLocked},
      {M::kLevitate, M::kCalibrate, M::kIsolate, M::kLevitate, M::kLocked},
      {M::kLevitate, M::kIsolate, M::kLevitate, M::kIsolate, M::kLocked},
      {M::kLevitate, M::kIsolate, M::kLocked},
      {M::kLevitate, M::kLocked},
  };
  std::vector<double> lift_offs;
  for (std::size_t c = 0; c < cycles.size(); ++c) {
    for (M mode : cycles[c]) {
      const double took = step(s, mode, static_cast<int>(c) + 1, mode == M::kCalibrate ? 330s : 60s);
      if (::testing::Test::HasFailure()) return;
      if (mode == M::kLevitate && lift_offs.size() == c) lift_offs.push_back(took);
    }
    ASSERT_TRUE(s.probe.wait_for_mode(M::kLocked, 5s));
  }
  for (std::size_t c = 0; c < lift_offs.size(); ++c) std::printf("  LEVITATE %zu completed in %.3f s\n", c + 1, lift_offs[c]);
  expect_no_fault_events(s);
  EXPECT_EQ(s.system.not_running(), "") << s.system.logs();
}

constexpr double kOnsetS = 12.0;  // platform time: after the first LEVITATE and ISOLATE

TEST(ModeCycling, LockAgainstTheWorstCaseShakeReturnsHoldsAndClamps) {
  FlightSystemSpec spec;
  spec.domain = 49;
  spec.plant_args = {"--excitation", "worst-case:x@" + std::to_string(kOnsetS)};
  RunningSystem s(spec);
  ASSERT_TRUE(ready(s));
  step(s, msg::Mode::kLevitate, 1);
  step(s, msg::Mode::kIsolate, 1);
  ASSERT_FALSE(::testing::Test::HasFailure());
  const auto now = s.probe.collect_estimates(1, 10s);
  ASSERT_FALSE(now.empty());
  ASSERT_LT(static_cast<double>(now.back().sensor_seq) / kLoopRateHz, kOnsetS) << "the shake began too early";
  wait_platform_time(s.probe, kOnsetS + 3.0, 120s);
  const auto shaken = s.probe.collect_estimates(2000, 60s);
  ASSERT_GT(max_abs_pose_translation(shaken), 2e-3) << "the floater is not off centre: the test proves nothing";

  const double lock_s = step(s, msg::Mode::kLocked, 1);
  std::printf("  LOCK against the shaken stator: EXECUTING -> COMPLETED %.3f s\n", lock_s);
  // The old capture closed 20-80 ms after EXECUTING on a floater streaking past
  // the centre; following the stator takes most of the 2 s fade.
  EXPECT_GT(lock_s, 1.0) << "clamped before the floater could follow the stator";
  expect_no_fault_events(s);
  EXPECT_EQ(s.system.not_running(), "") << s.system.logs();
}

// LEVITATE after a LOCK while the stator still shakes at the worst case
// (2.76 mm, 52 mm/s at 3 Hz): the floater is released following the stator
// and fades that out over 3 s, so it leaves the clamps without touching
// anything and without nearing the stroke limit (the swing relative to the
// stator grows smoothly to ~2.99 mm, against the 4 mm guard; an abrupt
// release went past it within 0.1 s). Then it swings with the stator around
// the centre: settled judges the motion below 0.4 Hz (docs/operations.md,
// "Settled"), so LEVITATE completes, the operator's ISOLATE is accepted and
// completes first time, and a LOCK clamps again. On both stacks: the release
// is a race between the plant and control hearing the same ModeState.
class ModeCyclingShaken : public ::testing::TestWithParam<const char*> {};

TEST_P(ModeCyclingShaken, LevitateAndIsolateOnTheWorstCaseShakeCompleteFirstTime) {
  FlightSystemSpec spec;
  spec.default_stack = GetParam();
  spec.domain = spec.default_stack == "fast" ? 50 : 51;
  spec.plant_args = {"--excitation", "worst-case:x@" + std::to_string(kOnsetS)};
  RunningSystem s(spec);
  ASSERT_TRUE(ready(s));
  step(s, msg::Mode::kLevitate, 1);
  step(s, msg::Mode::kIsolate, 1);
  wait_platform_time(s.probe, kOnsetS + 3.0, 120s);
  step(s, msg::Mode::kLocked, 1);
  ASSERT_FALSE(::testing::Test::HasFailure());

  step(s, msg::Mode::kLevitate, 2);
  step(s, msg::Mode::kIsolate, 2);
  const auto shaken = s.probe.collect_estimates(2000, 60s);
  ASSERT_GT(max_abs_pose_translation(shaken), 2e-3) << "the floater is not swinging: the test proves nothing";
  step(s, msg::Mode::kLevitate, 3);  // compensation off on the shake, and on again
  step(s, msg::Mode::kIsolate, 3);
  step(s, msg::Mode::kLocked, 3);
  expect_no_fault_events(s);
  EXPECT_EQ(s.system.not_running(), "") << s.system.logs();
}

INSTANTIATE_TEST_SUITE_P(Stacks, ModeCyclingShaken, ::testing::Values("fast", "cyclone"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace mvip::integration
