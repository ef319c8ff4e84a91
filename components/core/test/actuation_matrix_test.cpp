#include "mvip/core/actuation_matrix.hpp"

#include <gtest/gtest.h>

using namespace mvip::core;

TEST(ActuationMatrix, HasFullRowRankWithAllCoils) {
  EXPECT_TRUE(spans_all_wrenches(actuation_matrix(0.12, 0.10), all_coils_healthy()));
}

TEST(ActuationMatrix, LosingBothXCoilsLosesFx) {
  CoilMask m = all_coils_healthy();
  m.reset(0);
  m.reset(4);
  EXPECT_FALSE(spans_all_wrenches(actuation_matrix(0.12, 0.10), m));
}

TEST(ActuationMatrix, RejectsNonPositiveArms) {
  EXPECT_THROW(actuation_matrix(0.0, 0.1), std::invalid_argument);
  EXPECT_THROW(actuation_matrix(0.1, -1.0), std::invalid_argument);
}
