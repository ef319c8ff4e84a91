// The MVIP_RT_* variables (runtime/realtime.hpp): parsed strictly, since a
// typo must not silently mean normal scheduling.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <thread>

#include "mvip/runtime/loop_thread.hpp"
#include "mvip/runtime/realtime.hpp"

namespace mvip::runtime {
namespace {

struct RtEnv : ::testing::Test {
  void SetUp() override { clear(); }
  void TearDown() override { clear(); }
  static void clear() {
    for (const char* v : {"MVIP_RT_PRIORITY", "MVIP_RT_CPUS", "MVIP_RT_MLOCK", "MVIP_RT_REQUIRED"}) ::unsetenv(v);
  }
};

TEST_F(RtEnv, NothingSetMeansNormalSchedulingAndNothingToApply) {
  const auto s = realtime_from_environment();
  EXPECT_FALSE(s.any());
  EXPECT_EQ(describe(s), "normal scheduling");
  EXPECT_EQ(apply_thread_realtime(s), "");
  EXPECT_EQ(apply_process_realtime(s), "");
}

TEST_F(RtEnv, AllSettingsAreRead) {
  ::setenv("MVIP_RT_PRIORITY", "80", 1);
  ::setenv("MVIP_RT_CPUS", "0,1", 1);
  ::setenv("MVIP_RT_MLOCK", "1", 1);
  ::setenv("MVIP_RT_REQUIRED", "optional", 1);
  const auto s = realtime_from_environment();
  EXPECT_EQ(s.priority, 80);
  EXPECT_EQ(s.cpus, (std::vector<int>{0, 1}));
  EXPECT_TRUE(s.lock_memory);
  EXPECT_FALSE(s.required);
  EXPECT_EQ(describe(s), "SCHED_FIFO 80, cpus 0,1, mlockall, optional");
}

TEST_F(RtEnv, MalformedValuesAreRefusedNamingTheVariable) {
  auto error_of = [](const char* var, const char* value) {
    clear();
    ::setenv(var, value, 1);
    try {
      realtime_from_environment();
      return std::string("accepted");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
  };
  EXPECT_EQ(error_of("MVIP_RT_PRIORITY", "0"), "MVIP_RT_PRIORITY='0': expected an integer 1..99");
  EXPECT_EQ(error_of("MVIP_RT_PRIORITY", "80x"), "MVIP_RT_PRIORITY='80x': expected an integer 1..99");
  EXPECT_NE(error_of("MVIP_RT_CPUS", "1,,2").find("MVIP_RT_CPUS=''"), std::string::npos);
  EXPECT_EQ(error_of("MVIP_RT_REQUIRED", "yes"), "MVIP_RT_REQUIRED='yes': expected required or optional");
}

TEST_F(RtEnv, ACpuThatDoesNotExistIsRefusedNamingIt) {
  RealtimeSettings s;
  s.cpus = {1000};
  const auto problem = apply_thread_realtime(s);
  EXPECT_NE(problem.find("CPU 1000 does not exist"), std::string::npos) << problem;
}

TEST_F(RtEnv, ALoopThreadWhoseRequiredSettingsAreRefusedNeverRunsItsBody) {
  RealtimeSettings s;
  s.cpus = {1000};
  std::atomic<bool> ran{false};
  try {
    LoopThread t("loop-test", s, [&](const std::atomic<bool>&) { ran = true; });
    FAIL() << "started without its required CPU";
  } catch (const RealtimeError& e) {
    EXPECT_NE(std::string(e.what()).find("loop-test: CPU affinity 1000 refused: CPU 1000 does not exist"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(ran);
}

TEST_F(RtEnv, ALoopThreadWhoseOptionalSettingsAreRefusedRunsAndStopsOnRequest) {
  RealtimeSettings s;
  s.cpus = {1000};
  s.required = false;
  std::atomic<int> cycles{0};
  {
    LoopThread t("loop-test", s, [&](const std::atomic<bool>& stop) {
      while (!stop) ++cycles;
    });
    while (cycles == 0) std::this_thread::yield();
  }  // destruction stops and joins
  EXPECT_GT(cycles.load(), 0);
}

}  // namespace
}  // namespace mvip::runtime
