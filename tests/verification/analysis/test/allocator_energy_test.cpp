#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "mvip/core/actuator_model.hpp"
#include "mvip/verification/metrics.hpp"
#include "synthetic.hpp"

namespace mvip::verification {
namespace {

core::PlatformConfig platform() {
  core::PlatformConfig p;
  p.actuators.fill(core::calibrated_fem_model(p.force_constant_npa));
  return p;
}

RunRecord constant_wrench(const std::array<double, 6>& wrench) {
  return test::make_record(0.01, [&](FrameRecord& f, double) { f.wrench = wrench; });
}

TEST(AllocatorEnergy, CoincideWhenTheMinimumNormCurrentsAreAlreadyEqual) {
  // Pure Fz: the four vertical coils share it equally, which is also the min-max answer.
  const auto e = compare_allocators(constant_wrench({0, 0, 2.0, 0, 0, 0}), platform());
  EXPECT_NEAR(e.energy_ratio, 1.0, 1e-6);
  const double q = platform().actuators[0].g[0];  // Q at the centred pose
  EXPECT_NEAR(e.power_min_energy_w.front(), 4 * std::pow(2.0 / 4 / q, 2), 1e-9);
}

TEST(AllocatorEnergy, MinMaxCostsMoreWhenItFlattensThePeak) {
  // Fx = 1 N with tau_z = L1 * 1 N: the horizontal coil forces are (0.25, 0.25, -0.75, 0.25) N for
  // minimum energy (sum of squares 0.75) but (0.5, 0.5, -0.5, 0.5) N for min-max (1.0): ratio 0.75.
  const auto p = platform();
  const auto e = compare_allocators(constant_wrench({1.0, 0, 0, 0, 0, p.l1_m}), p, 2.5);
  EXPECT_NEAR(e.energy_ratio, 0.75, 1e-6);
  const double q = p.actuators[0].g[0];
  ASSERT_EQ(e.t_s.size(), 20U);
  EXPECT_NEAR(e.power_min_energy_w[7], 2.5 * 0.75 / (q * q), 1e-9);
  EXPECT_NEAR(e.power_min_max_w[7], 2.5 * 1.0 / (q * q), 1e-6);
  EXPECT_DOUBLE_EQ(e.t_s[7], 7 / test::kRate);
}

TEST(AllocatorEnergy, RefusesBadInputNamingTheProblem) {
  EXPECT_THROW(compare_allocators(RunRecord{}, platform()), std::invalid_argument);
  EXPECT_THROW(compare_allocators(constant_wrench({0, 0, 1, 0, 0, 0}), platform(), 0.0), std::invalid_argument);
  auto rec = constant_wrench({0, 0, 1, 0, 0, 0});
  rec.frames[4].wrench[1] = NAN;
  try {
    compare_allocators(rec, platform());
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("frame 4"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mvip::verification
