// AllocationStage: wrench reproduced at the pose, mask and limit respected,
// locked modes, sequence handling, trace fields.
#include <gtest/gtest.h>

#include <limits>

#include "stage_fixture.hpp"

namespace mvip::allocation {
namespace {

using namespace test;
using Mode = msg::Mode;

class AllocationStageTest : public ::testing::Test {
 protected:
  void SetUp() override { stage.set_mode_state(mode_state(Mode::kIsolate)); }
  core::PlatformConfig p = shipped_platform();
  AllocationStage stage{p};
  msg::CoilCurrents out;
};

TEST_F(AllocationStageTest, ReproducesTheWrenchThroughCkDiagQAtAnOffCentrePose) {
  const auto c = command(1, moderate_wrench(), off_centre_pose());
  ASSERT_EQ(stage.allocate(c, 7, out), CommandOutcome::kAllocated);
  EXPECT_LT((produced_wrench(stage, p, c.pose, out.current) - c.wrench).norm(), 1e-9);
  EXPECT_TRUE(out.residual.isZero(1e-9));
  EXPECT_EQ(out.saturated_mask, 0u);
  // The pose matters: the centred allocation is a different set of currents.
  AllocationStage centred(p);
  centred.set_mode_state(mode_state(Mode::kIsolate));
  msg::CoilCurrents at_centre;
  centred.allocate(command(1, moderate_wrench(), core::Vec6::Zero()), 7, at_centre);
  EXPECT_GT((at_centre.current - out.current).norm(), 1e-4);
}

TEST_F(AllocationStageTest, PureXTranslationGivesTheAnalyticCurrentsOfCoils1And5) {
  // At a pure x offset dx, coils 1 and 5 (x-force coils) sit at y = +/-dx in
  // their yokes, so Q1 = Q5 = 0.92 K (1 - 2400 dx^2); the minimum-norm way to
  // make Fx alone is I1 = -I5 = Fx / (2 Q1), every other coil 0.
  const double dx = 3e-3, fx = 4.0;
  core::Vec6 pose = core::Vec6::Zero(), wrench = core::Vec6::Zero();
  pose(core::kX) = dx;
  wrench(core::kX) = fx;
  ASSERT_EQ(stage.allocate(command(1, wrench, pose), 7, out), CommandOutcome::kAllocated);
  const double q1 = 0.92 * p.force_constant_npa * (1.0 - 2400.0 * dx * dx);
  core::Vec8 expected = core::Vec8::Zero();
  expected(0) = fx / (2.0 * q1);
  expected(4) = -fx / (2.0 * q1);
  EXPECT_LT((out.current - expected).norm(), 1e-9);
}

TEST_F(AllocationStageTest, FailedCoilCarriesNoCurrentAndTheRestStillMakeTheWrench) {
  stage.set_mode_state(mode_state(Mode::kIsolate, 0xFD));  // coil 2 failed
  const auto c = command(1, moderate_wrench(), off_centre_pose());
  ASSERT_EQ(stage.allocate(c, 7, out), CommandOutcome::kAllocated);
  EXPECT_EQ(out.current(1), 0.0);
  EXPECT_EQ(out.healthy_mask, 0xFD);
  EXPECT_LT((produced_wrench(stage, p, c.pose, out.current) - c.wrench).norm(), 1e-9);
  EXPECT_EQ(stage.assess(8).state, msg::ComponentState::kNominal);
}

TEST_F(AllocationStageTest, CurrentsNeverExceedTheLimitAndTheShortfallIsReported) {
  core::Vec6 huge;
  huge << 200.0, 0, 0, 0, 0, 0;
  const auto c = command(1, huge, off_centre_pose());
  ASSERT_EQ(stage.allocate(c, 7, out), CommandOutcome::kAllocated);
  EXPECT_LE(out.current.cwiseAbs().maxCoeff(), p.limits.current_limit_a + 1e-12);
  EXPECT_NE(out.saturated_mask, 0u);
  EXPECT_GT(out.residual.norm(), 1.0);
  EXPECT_LT((produced_wrench(stage, p, c.pose, out.current) + out.residual - huge).norm(), 1e-9);
}

TEST_F(AllocationStageTest, ZeroCurrentsInLockedAndEmergencyLocked) {
  for (Mode m : {Mode::kLocked, Mode::kEmergencyLocked}) {
    AllocationStage s(p);
    s.set_mode_state(mode_state(m));
    out.current.setConstant(1.0);
    ASSERT_EQ(s.allocate(command(1, moderate_wrench(), off_centre_pose()), 7, out), CommandOutcome::kZeroLocked);
    EXPECT_TRUE(out.current.isZero()) << msg::to_string(m);
    EXPECT_EQ(out.wrench_seq, 1u);
  }
  auto c = command(1, moderate_wrench(), off_centre_pose());
  c.mode = Mode::kEmergencyLocked;  // a locked controller is obeyed too
  ASSERT_EQ(stage.allocate(c, 7, out), CommandOutcome::kZeroLocked);
  EXPECT_TRUE(out.current.isZero());
}

TEST(AllocationStageStart, NoCurrentBeforeTheFirstModeState) {
  const auto p = shipped_platform();
  AllocationStage stage(p);
  msg::CoilCurrents out;
  EXPECT_EQ(stage.allocate(command(1, moderate_wrench(), off_centre_pose()), 7, out), CommandOutcome::kZeroLocked);
  EXPECT_TRUE(out.current.isZero());
}

TEST_F(AllocationStageTest, RepeatedOrOlderSeqIsIgnoredAndLeavesTheOutputAlone) {
  ASSERT_EQ(stage.allocate(command(5, moderate_wrench(), off_centre_pose()), 7, out), CommandOutcome::kAllocated);
  const auto before = out;
  EXPECT_EQ(stage.allocate(command(5, -moderate_wrench(), off_centre_pose()), 8, out), CommandOutcome::kIgnored);
  EXPECT_EQ(stage.allocate(command(4, -moderate_wrench(), off_centre_pose()), 9, out), CommandOutcome::kIgnored);
  EXPECT_EQ(out, before);
  EXPECT_EQ(stage.counters().ignored, 2u);
  ASSERT_EQ(stage.allocate(command(6, moderate_wrench(), off_centre_pose()), 10, out), CommandOutcome::kAllocated);
  EXPECT_EQ(out.seq, before.seq + 1);
}

TEST_F(AllocationStageTest, TraceFieldsAreCarriedFromTheCommand) {
  const auto c = command(17, moderate_wrench(), off_centre_pose());
  ASSERT_EQ(stage.allocate(c, 123456789, out), CommandOutcome::kAllocated);
  EXPECT_EQ(out.seq, 1u);
  EXPECT_EQ(out.stamp_ns, 123456789u);
  EXPECT_EQ(out.wrench_seq, 17u);
  EXPECT_EQ(out.sensor_seq, c.sensor_seq);
  EXPECT_EQ(out.sensor_stamp_ns, c.sensor_stamp_ns);
  EXPECT_EQ(out.healthy_mask, 0xFF);
}

TEST_F(AllocationStageTest, NonFiniteCommandIsRejectedWithAReasonAndNothingIsOutput) {
  ASSERT_EQ(stage.allocate(command(1, moderate_wrench(), off_centre_pose()), 7, out), CommandOutcome::kAllocated);
  const auto before = out;
  auto bad = command(2, moderate_wrench(), off_centre_pose());
  bad.wrench(3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(stage.allocate(bad, 8, out), CommandOutcome::kRejected);
  EXPECT_EQ(out, before);
  const auto h = stage.assess(9);
  EXPECT_EQ(h.state, msg::ComponentState::kDegraded);
  EXPECT_NE(h.detail.find("wrench not finite"), std::string::npos);
  auto far = command(3, moderate_wrench(), core::Vec6::Zero());
  far.pose(core::kY) = 1.0;  // 1 m: Q of the y-force coils would be negative
  EXPECT_EQ(stage.allocate(far, 10, out), CommandOutcome::kRejected);
  EXPECT_NE(std::string(stage.last_rejection()).find("force constant"), std::string::npos);
  ASSERT_EQ(stage.allocate(command(4, moderate_wrench(), off_centre_pose()), 11, out), CommandOutcome::kAllocated);
  EXPECT_EQ(stage.assess(12).state, msg::ComponentState::kNominal);
}

}  // namespace
}  // namespace mvip::allocation
