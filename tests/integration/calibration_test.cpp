// CALIBRATE in the real closed loop (every process over DDS, lock-step): the
// run converges, health returns to LEVITATE, the CalibrationResult on the bus
// is the plant's coupling (the force block of the true actuators is within
// 1.5 % of the model's, the torque block within 1 %: see the first check
// below), control applies it, and the rectified loop still isolates.
#include <gtest/gtest.h>

#include <Eigen/SVD>

#include "system_test_support.hpp"

namespace mvip::integration {
namespace {

// The one CalibrationResult of the run, waiting up to `timeout`.
std::optional<msg::CalibrationResult> wait_for_result(bus::Reader<msg::CalibrationResult>& reader,
                                                      std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  std::vector<msg::CalibrationResult> results;
  while (results.empty() && std::chrono::steady_clock::now() < until) {
    if (reader.wait(200ms)) reader.take_data(results);
  }
  if (results.empty()) return std::nullopt;
  return results.back();
}

double condition(const core::Mat6& m) {
  const auto s = Eigen::JacobiSVD<core::Mat6>(m).singularValues();
  return s(0) / s(5);
}

void print(const core::Mat6& m) {
  for (int i = 0; i < 6; ++i) {
    std::printf("   ");
    for (int j = 0; j < 6; ++j) std::printf(" %8.4f", m(i, j));
    std::printf("\n");
  }
}

TEST(Calibration, ConvergesInClosedLoopAndControlAppliesTheRectification) {
  FlightSystemSpec spec;
  spec.domain = 47;
  spec.run_for_s = 400.0;  // health's CALIBRATE timeout (300 s) and the modes around it
  RunningSystem s(spec);
  ASSERT_TRUE(ready(s));
  auto results = s.probe.participant().create_reader(bus::topics::kCalibrationResult);

  ASSERT_TRUE(s.completes(msg::Mode::kLevitate));
  ASSERT_TRUE(s.completes(msg::Mode::kCalibrate, 330s));  // health's CALIBRATE timeout is 300 s
  ASSERT_TRUE(s.probe.wait_for_mode(msg::Mode::kLevitate, 10s)) << "CALIBRATE did not hand back to LEVITATE";

  const auto result = wait_for_result(*results, 10s);
  ASSERT_TRUE(result.has_value()) << s.system.logs();
  std::printf("  calibration run %llu: converged %d, standard error %.2g, cond(R_cp) %.3f; R_cp:\n",
              static_cast<unsigned long long>(result->run_id), result->converged, result->convergence,
              condition(result->coupling));
  print(result->coupling);
  EXPECT_TRUE(result->converged);
  ASSERT_TRUE(result->coupling.allFinite());
  ASSERT_TRUE(result->rectification.allFinite());
  EXPECT_LT(condition(result->coupling), 100.0);
  EXPECT_LT((result->rectification * result->coupling - core::Mat6::Identity()).norm(), 1e-9);
  // The plant's true actuators differ from the model by a few % in force
  // (coil spread, field) and < 1 % in torque at the centre: every diagonal
  // entry within 5 % of 1 and every coupling term under 0.05. A velocity or
  // pairing error shows here first (the torque rows came out at 0.52 when
  // sensing differentiated on the lock-step stamps).
  const core::Mat6 off = result->coupling - core::Mat6::Identity();
  EXPECT_LT(off.diagonal().cwiseAbs().maxCoeff(), 0.05);
  EXPECT_LT((off - core::Mat6(off.diagonal().asDiagonal())).cwiseAbs().maxCoeff(), 0.05);

  // CALIBRATE completed only once LEVITATE had brought the floater back from
  // wherever the sweep left it and it was settled: ISOLATE goes first time.
  ASSERT_TRUE(s.completes(msg::Mode::kIsolate));
  const auto estimates = s.probe.collect_estimates(2000, 30s);
  ASSERT_EQ(estimates.size(), 2000u) << s.system.logs();
  const AxisNoise noise = pose_noise(estimates);
  for (int i = 0; i < 3; ++i) EXPECT_LT(noise.rms[i], 5e-6) << "axis " << i;
  EXPECT_FALSE(s.probe.wait_for_event(510, "", 0ms)) << "the floater touched an end stop";
  ASSERT_TRUE(s.completes(msg::Mode::kLocked));
  EXPECT_NE(s.system.logs(1u << 24).find("rectification of calibration run 1 applied"), std::string::npos) << s.system.logs();
  EXPECT_EQ(s.system.not_running(), "") << s.system.logs();
}

}  // namespace
}  // namespace mvip::integration
