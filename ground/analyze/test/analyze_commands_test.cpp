// The numbers mvip-analyze prints, checked against what they must satisfy.
#include <gtest/gtest.h>

#include <cmath>

#include "analyze_commands.hpp"
#include "mvip/core/actuation_matrix.hpp"
#include "mvip/core/platform_config_loader.hpp"
#include "value_list.hpp"

using namespace mvip;
using namespace mvip::analyze;

namespace {
core::PlatformConfig shipped() { return core::load_platform_config(MVIP_DEFAULT_PLATFORM_FILE); }
}  // namespace

TEST(AnalyzeAllocate, CurrentsProduceTheWrenchThroughTheModel) {
  const auto cfg = shipped();
  AllocateArgs a{{1.0, -2.0, 5.0, 0.1, -0.05, 0.2}, std::nullopt, {}, std::nullopt};
  const auto r = allocate(a, cfg);
  ASSERT_TRUE(r["feasible"].get<bool>());
  const auto c_k = core::actuation_matrix(cfg.l1_m, cfg.l2_m);
  core::Vec8 f;
  for (int i = 0; i < 8; ++i) f(i) = r["currents"][i].get<double>() * r["force_constants"][i].get<double>();
  const core::Vec6 w = c_k * f;
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(w(i), a.wrench[static_cast<std::size_t>(i)], 1e-9);
}

TEST(AnalyzeAllocate, FailedCoilsCarryNoCurrentAndOverridesAreUsed) {
  AllocateArgs a{{0, 0, 5, 0, 0, 0}, std::vector<double>(8, 10.0), {2, 3}, 1.5};
  const auto r = allocate(a, shipped());
  EXPECT_EQ(r["currents"][1].get<double>(), 0.0);
  EXPECT_EQ(r["currents"][2].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(r["force_constants"][0].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(r["current_limit"].get<double>(), 1.5);
  EXPECT_TRUE(r["controllable"].get<bool>());  // one horizontal + one vertical coil lost
}

TEST(AnalyzeAllocate, OutOfReachWrenchReportsResidualAndSaturation) {
  AllocateArgs a{{500, 0, 0, 0, 0, 0}, std::nullopt, {}, std::nullopt};
  const auto r = allocate(a, shipped());
  EXPECT_FALSE(r["feasible"].get<bool>());
  EXPECT_GT(r["residual"][0].get<double>(), 400.0);
  EXPECT_TRUE(r["saturated"][0].get<bool>());
  EXPECT_TRUE(r["saturated"][4].get<bool>());
}

TEST(AnalyzePose, SolvesEq9ForUnequalArms) {
  // Pose (eq. 8 order) dx=1e-3, dy=-2e-3, dphi=1e-3, dz=0.5e-3, dpsi=-2e-3, dtheta=3e-3.
  const double d1 = 0.1, d2 = 0.12, d3 = 0.08;
  const double dx = 1e-3, dy = -2e-3, dphi = 1e-3, dz = 0.5e-3, dpsi = -2e-3, dth = 3e-3;
  PoseArgs p{{dx - d1 * dphi, dy - d2 * dphi, -dx - d3 * dphi, dz + d1 * dpsi, dz + d2 * dth, dz - d3 * dpsi},
             std::vector<double>{d1, d2, d3}};
  const auto r = pose(p, shipped());
  const double expected[6] = {dx, dy, dphi, dz, dpsi, dth};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(r["pose"][i].get<double>(), expected[i], 1e-15);
}

TEST(AnalyzeFailures, ListsAllSingleAndDoubleSetsWithTheTruthAboutPairs) {
  const auto list = failures(shipped());
  ASSERT_EQ(list.size(), 8u + 28u);
  int survivable_pairs = 0;
  for (const auto& f : list) {
    if (f["failed"].size() == 1) EXPECT_TRUE(f["controllable"].get<bool>());
    if (f["failed"].size() == 2) survivable_pairs += f["controllable"].get<bool>();
    if (!f["controllable"].get<bool>()) EXPECT_TRUE(f.contains("lost_direction"));
  }
  EXPECT_EQ(survivable_pairs, 16);
}

TEST(AnalyzeLoop, ShippedGainsGiveThePapersLoopShape) {
  const auto r = loop(LoopArgs{}, shipped());
  EXPECT_TRUE(r["stable"].get<bool>());
  EXPECT_NEAR(r["crossover_hz"].get<double>(), 0.6, 0.15);
  EXPECT_GE(r["phase_margin_deg"].get<double>(), 30.0);
  EXPECT_LE(r["slope_db_per_decade_1_10hz"].get<double>(), -35.0);
}

TEST(AnalyzeLoop, ModelsTheCableAsTheLinearisationLeavesIt) {
  const auto r = loop(LoopArgs{}, shipped());
  const auto& p = r["plant"];
  EXPECT_DOUBLE_EQ(p["cable_stiffness"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(p["residual_stiffness"].get<double>(), 0.0);  // compensated, not a spring to the stator
  EXPECT_EQ(p["output_delay_samples"].get<int>(), 0);
  EXPECT_DOUBLE_EQ(p["velocity_cutoff_hz"].get<double>(), 100.0);
  // The flown loop's figures (docs/algorithms/control.md): 0.600 Hz, 35 deg, 1.08 Hz.
  EXPECT_NEAR(r["crossover_hz"].get<double>(), 0.600, 0.002);
  EXPECT_NEAR(r["phase_margin_deg"].get<double>(), 35.2, 0.2);
  EXPECT_NEAR(r["transmissibility_cutoff_hz"].get<double>(), 1.078, 0.005);
  EXPECT_GT(r["transmissibility_cutoff_hz"].get<double>(), r["transmissibility_peak_hz"].get<double>());
  LoopArgs rx;
  rx.axis = "rx";
  EXPECT_FALSE(loop(rx, shipped())["plant"]["accel_measured"].get<bool>());
}

TEST(AnalyzeLoop, RejectsABadVelocityCutoff) {
  LoopArgs l;
  l.velocity_cutoff_hz = 0.0;
  EXPECT_THROW(loop(l, shipped()), UsageError);
  l.velocity_cutoff_hz = NAN;
  EXPECT_THROW(loop(l, shipped()), UsageError);
}

TEST(AnalyzeLoop, UnknownAxisNamesTheValidOnes) {
  LoopArgs l;
  l.axis = "w";
  try {
    loop(l, shipped());
    FAIL() << "accepted axis w";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("x, y, z, rx, ry, rz"), std::string::npos);
  }
}

TEST(AnalyzeValueList, RejectsWrongCountsNonNumbersAndBadCoils) {
  EXPECT_THROW(parse_numbers("1,2,3", 6, "--wrench"), UsageError);
  EXPECT_THROW(parse_numbers("1,2,x,4,5,6", 6, "--wrench"), UsageError);
  EXPECT_THROW(parse_numbers("1,2,,4,5,6", 6, "--wrench"), UsageError);
  EXPECT_THROW(parse_numbers("1,2,3,4,5,nan", 6, "--wrench"), UsageError);
  EXPECT_THROW(parse_coil_numbers("0", "--failed"), UsageError);
  EXPECT_THROW(parse_coil_numbers("9", "--failed"), UsageError);
  EXPECT_THROW(parse_coil_numbers("1.5", "--failed"), UsageError);
  EXPECT_THROW(parse_coil_numbers("2,2", "--failed"), UsageError);
  EXPECT_EQ(parse_coil_numbers("1,8", "--failed"), (std::vector<int>{1, 8}));
  EXPECT_EQ(parse_numbers("1e-3, -2", 2, "--x"), (std::vector<double>{1e-3, -2}));
}
