// The campaign's schedules: tones snapped to orthogonal lock-in windows, every
// analysis window after ISOLATE's deadline and inside its run.
#include "run_plans.hpp"

#include <gtest/gtest.h>

namespace mvip::verification {
namespace {

TEST(RunPlans, TonesSnapToMultiplesOfTheWindowAndDuplicatesGo) {
  EXPECT_EQ(snap_to_window({0.13, 0.1, 0.26, 100.01, 0.01}, 20.0),
            (std::vector<double>{0.05, 0.1, 0.15, 0.25, 100.0}));
  EXPECT_THROW(snap_to_window({-1.0}, 10.0), std::invalid_argument);
  EXPECT_THROW(snap_to_window({1.0}, 0.0), std::invalid_argument);
}

TEST(RunPlans, EveryWindowStartsAfterIsolateAndEndsInsideItsRun) {
  for (const Subset subset : {Subset::kFull, Subset::kCi}) {
    const RunPlans plans(subset, "com.yaml");
    const Schedule& s = plans.schedule();
    EXPECT_GE(s.nominal.onset_s, kQuietFromS);
    EXPECT_LE(s.nominal.to_s(), plans.nominal('x').end_s);
    EXPECT_LE(plans.nominal('y').isolate_by_s, s.nominal.onset_s);
    EXPECT_LE(s.contour_to_s, plans.contour().end_s);
    EXPECT_LE(s.step_to_s, plans.step().end_s);
    EXPECT_LE(s.worst_to_s, plans.worst_case().end_s);
    EXPECT_GE(plans.realtime().end_s, plans.realtime().isolate_by_s + 12.0) << "noise window, then the shake";
    EXPECT_LE(s.short_dwell.to_s(), plans.coil_fault({3}).end_s);
    const RunPlan cal = plans.com_shift(true);
    EXPECT_TRUE(cal.calibrate);
    EXPECT_GT(cal.isolate_by_s, 1.5 * s.calibrate_timeout_s) << "CALIBRATE fits before the step";
  }
}

TEST(RunPlans, PlansCarryTheirExcitationFaultsAndSetpoints) {
  const RunPlans plans(Subset::kFull, "com.yaml");
  EXPECT_EQ(plans.coil_fault({1, 2}).name, "fault-1+2");
  EXPECT_EQ(plans.coil_fault({1, 2}).plant_args,
            (std::vector<std::string>{"--excitation", tones_spec('x', plans.schedule().short_dwell), "--fault",
                                      "coil-open:1@8", "--fault", "coil-open:2@8"}));
  EXPECT_EQ(plans.contour().control_args,
            (std::vector<std::string>{"--setpoint", "circle:0.006:20", "--setpoint-start-at-s", "10"}));
  EXPECT_EQ(plans.com_shift(false).plant_args[1], "com.yaml");
  EXPECT_EQ(plans.realtime().pacing, "realtime");
  EXPECT_EQ(tones_spec('z', ToneDwell{{0.5, 2.0}, 20.0, 23.0, 10.0}), "tones:z:0.002:1:0.5,2@20");
}

}  // namespace
}  // namespace mvip::verification
