// The health the allocation node reports.
#include <gtest/gtest.h>

#include "stage_fixture.hpp"

namespace mvip::allocation {
namespace {

using namespace test;
using S = msg::ComponentState;
constexpr std::uint64_t kMs = 1'000'000;

TEST(AllocationHealth, StartingUntilTheFirstCommand) {
  AllocationStage stage(shipped_platform());
  EXPECT_EQ(stage.assess(0).state, S::kStarting);
}

TEST(AllocationHealth, UncontrollableHealthySetDegradesNamingTheCoils) {
  AllocationStage stage(shipped_platform());
  stage.set_mode_state(mode_state(msg::Mode::kIsolate, 0xFA));  // coils 1 and 3 failed: two horizontal
  const auto h = stage.assess(0);
  EXPECT_EQ(h.state, S::kDegraded);
  EXPECT_EQ(h.detail, "healthy coils {2,4,5,6,7,8} cannot produce every wrench");
}

TEST(AllocationHealth, ResidualDegradesOnlyWhenSustained) {
  AllocationStage stage(shipped_platform());  // sustain 50 ms
  stage.set_mode_state(mode_state(msg::Mode::kIsolate));
  core::Vec6 huge = core::Vec6::Zero();
  huge(core::kZ) = 500.0;
  msg::CoilCurrents out;
  std::uint64_t seq = 0;
  for (std::uint64_t t = 0; t <= 40 * kMs; t += kMs) stage.allocate(command(++seq, huge, off_centre_pose()), t, out);
  EXPECT_EQ(stage.assess(40 * kMs).state, S::kNominal);  // a transient saturation is normal
  for (std::uint64_t t = 41 * kMs; t <= 60 * kMs; t += kMs) stage.allocate(command(++seq, huge, off_centre_pose()), t, out);
  const auto h = stage.assess(60 * kMs);
  EXPECT_EQ(h.state, S::kDegraded);
  EXPECT_NE(h.detail.find("residual"), std::string::npos);
  stage.allocate(command(++seq, moderate_wrench(), off_centre_pose()), 61 * kMs, out);
  EXPECT_EQ(stage.assess(61 * kMs).state, S::kNominal);
}

}  // namespace
}  // namespace mvip::allocation
