// The velocity filter's own contract.
#include <gtest/gtest.h>

#include <limits>
#include <numbers>

#include "mvip/sensing/velocity_filter.hpp"

namespace mvip::sensing {
namespace {

TEST(VelocityFilter, RejectsANonPositiveOrNonFiniteCutoff) {
  EXPECT_THROW(VelocityFilter(0.0), std::invalid_argument);
  EXPECT_THROW(VelocityFilter(-5.0), std::invalid_argument);
  EXPECT_THROW(VelocityFilter(std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_DOUBLE_EQ(VelocityFilter(100.0).time_constant_s(), 1.0 / (200.0 * std::numbers::pi));
}

TEST(VelocityFilter, ASampleTimeNotAfterThePreviousIsIgnored) {
  VelocityFilter f(100.0);
  f.update(core::Vec6::Zero(), 1e-6);
  const core::Vec6 v1 = f.update(core::Vec6::Constant(1e-6), 501e-6);
  ASSERT_FALSE(v1.isZero());
  EXPECT_EQ(f.update(core::Vec6::Constant(5.0), 501e-6), v1);
  EXPECT_EQ(f.update(core::Vec6::Constant(5.0), 400e-6), v1);
}

TEST(VelocityFilter, AStepInPositionDecaysBackToZeroVelocity) {
  VelocityFilter f(100.0);
  f.update(core::Vec6::Zero(), 0.0);
  f.update(core::Vec6::Constant(1e-3), 5e-4);
  for (int k = 2; k < 400; ++k) f.update(core::Vec6::Constant(1e-3), k * 5e-4);
  EXPECT_LT(f.velocity().norm(), 1e-12);
}

}  // namespace
}  // namespace mvip::sensing
