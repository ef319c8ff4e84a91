// The flight loop closed over DDS by separate processes: LOCKED -> LEVITATE
// -> ISOLATE -> LOCKED on Fast DDS, on Cyclone DDS, and split across both,
// in lock-step simulation (deterministic, whatever the machine's load).
#include <gtest/gtest.h>

#include "system_test_support.hpp"

namespace mvip::integration {
namespace {

struct StackMix {
  const char* name;
  std::uint32_t domain;
  std::string default_stack;
  std::map<std::string, std::string> stacks;
};

void PrintTo(const StackMix& m, std::ostream* os) { *os << m.name; }

class ClosedLoop : public ::testing::TestWithParam<StackMix> {};

TEST_P(ClosedLoop, LevitatesIsolatesAndLocksOnCommand) {
  const StackMix& mix = GetParam();
  FlightSystemSpec spec;
  spec.domain = mix.domain;
  spec.default_stack = mix.default_stack;
  spec.stacks = mix.stacks;
  RunningSystem s(spec);
  ASSERT_TRUE(ready(s));

  ASSERT_TRUE(s.completes(msg::Mode::kLevitate));
  ASSERT_TRUE(s.completes(msg::Mode::kIsolate));
  const auto estimates = s.probe.collect_estimates(2000, 30s);  // one second of the platform's time
  ASSERT_EQ(estimates.size(), 2000u) << s.system.logs();
  const AxisNoise noise = pose_noise(estimates);
  std::printf("  [%s] pose noise in ISOLATE (1 s, rms): x %.3f y %.3f z %.3f um, rx %.3f ry %.3f rz %.3f urad\n",
              mix.name, noise.rms[0] * 1e6, noise.rms[1] * 1e6, noise.rms[2] * 1e6, noise.rms[3] * 1e6,
              noise.rms[4] * 1e6, noise.rms[5] * 1e6);
  EXPECT_LT(max_abs_pose_translation(estimates), 50e-6);  // settled at the centre of the 5 mm stroke
  for (int i = 0; i < 3; ++i) EXPECT_LT(noise.rms[i], 5e-6) << "axis " << i;

  ASSERT_TRUE(s.completes(msg::Mode::kLocked));
  EXPECT_EQ(s.probe.mode_state()->mode, msg::Mode::kLocked);
  EXPECT_FALSE(s.probe.wait_for_event(510, "", 0ms)) << "the floater touched an end stop";
  EXPECT_EQ(s.system.not_running(), "") << s.system.logs();
}

const std::map<std::string, std::string> kSplit = {
    {"plant", "cyclone"}, {"sensing", "cyclone"}, {"health", "cyclone"}};

INSTANTIATE_TEST_SUITE_P(Stacks, ClosedLoop,
                         ::testing::Values(StackMix{"fast", 30, "fast", {}}, StackMix{"cyclone", 31, "cyclone", {}},
                                           StackMix{"mixed", 32, "fast", kSplit}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace mvip::integration
