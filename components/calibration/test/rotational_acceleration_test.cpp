#include <gtest/gtest.h>

#include "mvip/calibration/rotational_acceleration.hpp"

namespace mvip::calibration {
namespace {

TEST(RotationalAcceleration, AConstantAccelerationIsRecoveredOnceTheFilterSettles) {
  RotationalAccelerationEstimator est(2000.0, 10.0);
  const core::Vec3 alpha(0.3, -0.2, 0.05);
  EXPECT_FALSE(est.update(1, core::Vec3::Zero()).has_value());  // one frame: no difference yet
  std::optional<core::Vec3> out;
  for (std::uint64_t k = 2; k < 2000; ++k) out = est.update(k, alpha * (static_cast<double>(k - 1) / 2000.0));
  ASSERT_TRUE(out.has_value());
  EXPECT_LT((*out - alpha).norm(), 1e-9);
}

TEST(RotationalAcceleration, AGapInTheFramesRestartsFromZero) {
  RotationalAccelerationEstimator est(2000.0, 10.0);
  est.update(1, core::Vec3::Zero());
  ASSERT_TRUE(est.update(2, core::Vec3(1e-3, 0, 0)).has_value());
  EXPECT_FALSE(est.update(4, core::Vec3(5e-3, 0, 0)).has_value());  // frame 3 missing
  const auto next = est.update(5, core::Vec3(6e-3, 0, 0));            // 2 rad/s^2 over one frame
  ASSERT_TRUE(next.has_value());
  const double alpha = low_pass_alpha(10.0, 2000.0, "test");
  EXPECT_NEAR((*next)(0), alpha * 2.0, 1e-12);  // first step of a zero-state filter
}

TEST(RotationalAcceleration, NonFiniteRatesAreRefusedAndTheStateStays) {
  RotationalAccelerationEstimator est(2000.0, 10.0);
  est.update(1, core::Vec3::Zero());
  EXPECT_THROW(est.update(2, core::Vec3(NAN, 0, 0)), std::invalid_argument);
  const auto next = est.update(2, core::Vec3(1e-3, 0, 0));  // still consecutive with frame 1
  ASSERT_TRUE(next.has_value());
  EXPECT_NEAR((*next)(0), low_pass_alpha(10.0, 2000.0, "t") * 2.0, 1e-12);
}

TEST(RotationalAcceleration, ACutoffAboveNyquistIsRefusedByName) {
  try {
    RotationalAccelerationEstimator est(2000.0, 1500.0);
    FAIL() << "accepted a cutoff above Nyquist";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cutoff_hz"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mvip::calibration
