// The coil-failure scenario reads which coils a run opened from its name, to
// check in the record that allocation stopped driving them.
#include "scenarios/coil_failures.hpp"

#include <gtest/gtest.h>

namespace mvip::verification {
namespace {

TEST(CoilFailureScenario, ReadsTheFailedCoilsFromTheRunName) {
  EXPECT_EQ(CoilFailureScenario::failed_coils("fault-3"), (std::vector<int>{3}));
  EXPECT_EQ(CoilFailureScenario::failed_coils("fault-1+2"), (std::vector<int>{1, 2}));
  EXPECT_TRUE(CoilFailureScenario::failed_coils("nominal").empty());
}

TEST(CoilFailureScenario, EveryPlannedRunNamesItsCoils) {
  const RunPlans plans(Subset::kFull, "com.yaml");
  for (const auto& coils : CoilFailureScenario::failures()) {
    EXPECT_EQ(CoilFailureScenario::failed_coils(plans.coil_fault(coils).name), coils);
  }
}

}  // namespace
}  // namespace mvip::verification
