// The launcher tells a restarted process its restart count through
// MVIP_RESTART_COUNT; garbage there is not a restart.
#include <gtest/gtest.h>

#include <cstdlib>

#include "mvip/runtime/health_reporter.hpp"

namespace mvip::runtime {
namespace {

struct RestartEnv {
  explicit RestartEnv(const char* value) {
    if (value) {
      ::setenv("MVIP_RESTART_COUNT", value, 1);
    } else {
      ::unsetenv("MVIP_RESTART_COUNT");
    }
  }
  ~RestartEnv() { ::unsetenv("MVIP_RESTART_COUNT"); }
};

TEST(RestartCount, ReadsTheLaunchersCount) {
  RestartEnv env("3");
  EXPECT_EQ(restart_count_from_environment(), 3u);
}

TEST(RestartCount, UnsetOrEmptyIsAFirstStart) {
  {
    RestartEnv env(nullptr);
    EXPECT_EQ(restart_count_from_environment(), 0u);
  }
  RestartEnv env("");
  EXPECT_EQ(restart_count_from_environment(), 0u);
}

TEST(RestartCount, GarbageIsNotARestart) {
  for (const char* bad : {"two", "3x", "-1x", "99999999999999999999"}) {
    RestartEnv env(bad);
    EXPECT_EQ(restart_count_from_environment(), 0u) << bad;
  }
}

}  // namespace
}  // namespace mvip::runtime
