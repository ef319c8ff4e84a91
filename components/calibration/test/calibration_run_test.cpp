// CalibrationRun on the synthetic loop: convergence to the known coupling,
// the run state machine, pairing and health.
#include <gtest/gtest.h>

#include "run_fixture.hpp"

namespace mvip::calibration {
namespace {

using msg::Mode;

// Torque commands are J/m (about 1 %) of force commands, so with the same
// accelerometer noise the torque columns of the force rows are known about
// 100x less precisely per entry: a looser bound there (an error of 0.015 N per
// N*m of a 6 mN*m command is 0.1 mN). The true entry there (0.05) is still
// told from zero.
void expect_close(const core::Mat6& got, const core::Mat6& want) {
  const core::Mat6 error = (got - want).cwiseAbs();
  EXPECT_LT((error.topRightCorner<3, 3>().maxCoeff()), 1.5e-2) << got;
  EXPECT_LT(error.leftCols<3>().maxCoeff(), 2e-3) << got;
  EXPECT_LT((error.bottomRightCorner<3, 3>().maxCoeff()), 2e-3) << got;
}

TEST(CalibrationRun, ConvergesOnAKnownCouplingAndItsRectificationInvertsIt) {
  const auto p = test::platform();
  CalibrationRun run(p, test::fast_config());
  test::SyntheticLoop loop(test::true_coupling(), p);
  loop.set_accel_noise(2e-4);  // the shipped accelerometer's white noise (2e-5 g)
  run.on_mode_state(test::mode_state(Mode::kCalibrate, 2'500'000'000ull));
  const auto out = test::drive(run, loop, 100'000);
  ASSERT_TRUE(out.has_value());
  ASSERT_TRUE(out->abort_reason.empty()) << out->abort_reason;
  const auto& r = out->result;
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.run_id, 1u);
  EXPECT_GE(r.stamp_ns, 2'500'000'000ull);  // never before the run's ModeState
  expect_close(r.coupling, test::true_coupling());
  expect_close(r.rectification * test::true_coupling(), core::Mat6::Identity());
  EXPECT_LE(r.convergence, test::fast_config().max_standard_error);  // convergence is judged on it
  EXPECT_GE(run.estimator().updates(), test::fast_config().min_updates);
  EXPECT_EQ(r.residual_history.size(), run.estimator().updates() / 500);
  EXPECT_LT(r.residual_history.back(), test::fast_config().max_normalised_residual);
  EXPECT_EQ(run.phase(), RunPhase::kFinished);
  EXPECT_FALSE(test::drive(run, loop, 3000).has_value()) << "a second result for one run";
  EXPECT_EQ(run.assess().state, msg::ComponentState::kNominal);
  EXPECT_NE(run.assess().detail.find("run 1 converged"), std::string::npos) << run.assess().detail;
}

TEST(CalibrationRun, OutsideCalibrateNothingIsFedAndHealthSaysIdle) {
  CalibrationRun run(test::platform(), test::fast_config());
  test::SyntheticLoop loop(test::true_coupling());
  EXPECT_EQ(run.assess().detail, "idle");
  run.on_mode_state(test::mode_state(Mode::kLevitate));
  EXPECT_FALSE(test::drive(run, loop, 2000).has_value());
  EXPECT_EQ(run.estimator().updates(), 0u);
  EXPECT_EQ(run.phase(), RunPhase::kIdle);
}

TEST(CalibrationRun, LeavingCalibrateMidRunPublishesNothingAndTheNextRunStartsAfresh) {
  CalibrationRun run(test::platform(), test::fast_config());
  test::SyntheticLoop loop(test::true_coupling());
  run.on_mode_state(test::mode_state(Mode::kCalibrate));
  EXPECT_FALSE(test::drive(run, loop, 3000).has_value());
  EXPECT_GT(run.estimator().updates(), 2900u);
  EXPECT_NE(run.assess().detail.find("run 1: "), std::string::npos) << run.assess().detail;
  run.on_mode_state(test::mode_state(Mode::kLevitate));
  EXPECT_EQ(run.phase(), RunPhase::kIdle);
  EXPECT_FALSE(test::drive(run, loop, 20'000).has_value());
  EXPECT_NE(run.assess().detail.find("ended by leaving CALIBRATE"), std::string::npos);

  run.on_mode_state(test::mode_state(Mode::kCalibrate));
  EXPECT_EQ(run.run_id(), 2u);
  EXPECT_EQ(run.estimator().updates(), 0u);
  EXPECT_EQ(run.estimator().coupling(), core::Mat6::Identity());
  const auto out = test::drive(run, loop, 100'000);
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->result.run_id, 2u);
  EXPECT_TRUE(out->result.converged);
}

TEST(CalibrationRun, ProgressIsReportedPerWindowInHealth) {
  CalibrationRun run(test::platform(), test::fast_config());
  test::SyntheticLoop loop(test::true_coupling());
  run.on_mode_state(test::mode_state(Mode::kCalibrate));
  test::drive(run, loop, 3002);  // 3000 updates: 6 windows of 500 of the 40000 needed: 7.5%, floored
  EXPECT_EQ(run.assess().detail, "run 1: 7% of 40000 updates");
}

TEST(CalibrationRun, RepeatedOrOlderSeqIsIgnoredAndFeedsNothing) {
  CalibrationRun run(test::platform(), test::fast_config());
  test::SyntheticLoop loop(test::true_coupling());
  run.on_mode_state(test::mode_state(Mode::kCalibrate));
  test::drive(run, loop, 100);
  const auto before = run.estimator().updates();
  const core::Mat6 coupling = run.estimator().coupling();
  auto old = loop.estimate();
  old.seq -= 1;  // older
  run.on_estimate(old);
  auto repeat = loop.estimate();
  repeat.seq -= 1;  // repeated
  run.on_estimate(repeat);
  auto stale_command = loop.command();
  stale_command.seq -= 5;
  run.on_command(stale_command);
  EXPECT_EQ(run.counters().ignored, 3u);
  EXPECT_EQ(run.estimator().updates(), before);
  EXPECT_EQ(run.estimator().coupling(), coupling);
}

TEST(CalibrationRun, AnEstimateWithoutTheCommandOfThePreviousFrameIsNotPaired) {
  CalibrationRun run(test::platform(), test::fast_config());
  test::SyntheticLoop loop(test::true_coupling());
  run.on_mode_state(test::mode_state(Mode::kCalibrate));
  for (int i = 0; i < 50; ++i) {  // control silent (its commands never reach calibration)
    run.on_estimate(loop.estimate());
    loop.apply(loop.command());
  }
  EXPECT_EQ(run.estimator().updates(), 0u);
  EXPECT_EQ(run.counters().unpaired, 50u);
}

TEST(CalibrationRun, BadConfigurationIsRefusedByName) {
  auto config = test::fast_config();
  config.max_translation_m = -1.0;
  try {
    CalibrationRun run(test::platform(), config);
    FAIL() << "accepted a negative envelope";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_translation_m"), std::string::npos) << e.what();
  }
  config = test::fast_config();
  config.filter_cutoff_hz = 5000.0;
  EXPECT_THROW(CalibrationRun(test::platform(), config), std::invalid_argument);
}

}  // namespace
}  // namespace mvip::calibration
