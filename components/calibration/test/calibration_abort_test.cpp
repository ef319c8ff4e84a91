// Every way a run ends without converging gives one result with
// converged = false, an identity rectification and the reason; bad input is
// rejected with a reason and leaves the run as it was.
#include <gtest/gtest.h>

#include "run_fixture.hpp"

namespace mvip::calibration {
namespace {

using msg::Mode;

void expect_aborted(const std::optional<RunOutcome>& out, const std::string& reason_part) {
  ASSERT_TRUE(out.has_value());
  EXPECT_FALSE(out->result.converged);
  EXPECT_EQ(out->result.rectification, core::Mat6::Identity()) << "an aborted run must carry no rectification";
  EXPECT_NE(out->abort_reason.find(reason_part), std::string::npos) << out->abort_reason;
  EXPECT_NE(abort_event_text(*out).find("calibration run 1 aborted: " + reason_part), std::string::npos);
}

// Runs until the outcome, then checks the run stays finished and silent.
std::optional<RunOutcome> run_to_end(CalibrationRun& run, test::SyntheticLoop& loop, std::uint64_t frames) {
  auto out = test::drive(run, loop, frames);
  EXPECT_EQ(run.phase(), RunPhase::kFinished);
  EXPECT_FALSE(test::drive(run, loop, 1000).has_value()) << "a second result for one run";
  EXPECT_EQ(run.assess().state, msg::ComponentState::kDegraded);
  return out;
}

TEST(CalibrationAbort, NotConvergedWithinTheTimeout) {
  auto config = test::fast_config();
  config.timeout_s = 1.0;
  config.min_updates = 1'000'000;
  CalibrationRun run(test::platform(), config);
  test::SyntheticLoop loop(test::true_coupling());
  run.on_mode_state(test::mode_state(Mode::kCalibrate));
  const auto out = run_to_end(run, loop, 5000);
  expect_aborted(out, "not converged within 1.0");
  EXPECT_EQ(out->result.residual_history.size(), 4u);  // 2000 updates in 1 s, one residual per 500
}

TEST(CalibrationAbort, TheFloaterLeavesTheSafeEnvelope) {
  CalibrationRun run(test::platform(), test::fast_config());
  test::SyntheticLoop loop(test::true_coupling());
  run.on_mode_state(test::mode_state(Mode::kCalibrate));
  test::drive(run, loop, 100);
  auto e = loop.estimate();
  e.pose(1) = 2.5e-3;
  expect_aborted(run.on_estimate(e), "floater left the safe envelope: |translation|");

  CalibrationRun tilted(test::platform(), test::fast_config());
  tilted.on_mode_state(test::mode_state(Mode::kCalibrate));
  e.pose(1) = 0.0;
  e.pose(4) = -0.021;
  expect_aborted(tilted.on_estimate(e), "floater left the safe envelope: |angle|");
}

TEST(CalibrationAbort, TheEstimatorRefusesData) {
  CalibrationRun run(test::platform(), test::fast_config());
  test::SyntheticLoop loop(test::true_coupling());
  run.on_mode_state(test::mode_state(Mode::kCalibrate));
  test::drive(run, loop, 100);
  auto e = loop.estimate();
  e.velocity(3) = 1e306;  // finite, but its difference overflows
  expect_aborted(run.on_estimate(e), "estimator refused the data");
}

TEST(CalibrationAbort, AnIllConditionedCouplingIsNotInverted) {
  auto config = test::fast_config();
  config.max_condition = 1.02;  // the true coupling's cond is about 1.1
  CalibrationRun run(test::platform(), config);
  test::SyntheticLoop loop(test::true_coupling());
  run.on_mode_state(test::mode_state(Mode::kCalibrate));
  const auto out = run_to_end(run, loop, 100'000);
  expect_aborted(out, "cond(R_cp)");
  EXPECT_LT((out->result.coupling - test::true_coupling()).cwiseAbs().maxCoeff(), 5e-3) << "diagnostic estimate kept";
}

TEST(CalibrationInput, ANonFiniteEstimateIsRejectedWithTheFieldAndTheRunContinues) {
  CalibrationRun run(test::platform(), test::fast_config());
  test::SyntheticLoop loop(test::true_coupling());
  run.on_mode_state(test::mode_state(Mode::kCalibrate));
  test::drive(run, loop, 100);
  const auto updates = run.estimator().updates();
  const core::Mat6 coupling = run.estimator().coupling();
  auto e = loop.estimate();
  e.velocity(2) = NAN;
  EXPECT_FALSE(run.on_estimate(e).has_value());
  EXPECT_EQ(run.counters().rejected, 1u);
  EXPECT_EQ(run.estimator().updates(), updates);
  EXPECT_EQ(run.estimator().coupling(), coupling);
  EXPECT_EQ(run.phase(), RunPhase::kRunning);
  EXPECT_EQ(run.assess().state, msg::ComponentState::kDegraded);
  EXPECT_NE(run.assess().detail.find("velocity is not finite"), std::string::npos) << run.assess().detail;

  auto c = loop.command();
  c.wrench(0) = INFINITY;
  run.on_command(c);
  EXPECT_NE(run.last_rejection().find("wrench is not finite"), std::string::npos) << run.last_rejection();
  EXPECT_EQ(run.counters().rejected, 2u);

  EXPECT_FALSE(test::drive(run, loop, 10).has_value());  // the same frame again, now good: recovers
  EXPECT_GT(run.estimator().updates(), updates);
  EXPECT_EQ(run.assess().state, msg::ComponentState::kNominal);
}

}  // namespace
}  // namespace mvip::calibration
