// The MVIP_RT_* variables (runtime/realtime.hpp): parsed strictly, since a
// typo must not silently mean normal scheduling.
#include <gtest/gtest.h>

#include <pthread.h>
#include <sched.h>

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


TEST(Supervision, RunsTenBelowTheLoopsAndNeverBelowOne) {
  RealtimeSettings s;
  EXPECT_FALSE(s.supervision_priority().has_value()) << "no loop priority: normal scheduling everywhere";
  s.priority = 80;
  EXPECT_EQ(s.supervision_priority(), 80 - kSupervisionBelowLoop);
  s.priority = 3;
  EXPECT_EQ(s.supervision_priority(), 1);
}

// The calling thread's (policy, priority).
std::pair<int, int> scheduling_of_this_thread() {
  int policy = 0;
  sched_param p{};
  ::pthread_getschedparam(::pthread_self(), &policy, &p);
  return {policy, p.sched_priority};
}

// Where the system grants SCHED_FIFO (root, CAP_SYS_NICE, RLIMIT_RTPRIO) the
// thread gets it, and a thread it starts afterwards inherits it: what the
// middleware's threads rely on. Where it does not, a required setting
// refuses naming the privilege.
TEST(Supervision, TheCallingThreadGetsItAndThreadsItStartsInheritIt) {
  RealtimeSettings s;
  s.priority = 80;
  std::pair<int, int> own{}, child{};
  std::string refusal;
  std::thread([&] {
    try {
      start_supervision_realtime("test", s);
    } catch (const RealtimeError& e) {
      refusal = e.what();
      return;
    }
    own = scheduling_of_this_thread();
    std::thread([&] { child = scheduling_of_this_thread(); }).join();
  }).join();
  if (!refusal.empty()) {
    EXPECT_NE(refusal.find("main thread: SCHED_FIFO priority 80 refused"), std::string::npos) << refusal;
    EXPECT_NE(refusal.find("CAP_SYS_NICE"), std::string::npos) << refusal;
    return;
  }
  EXPECT_EQ(own, std::make_pair(SCHED_FIFO, 70));
  EXPECT_EQ(child, std::make_pair(SCHED_FIFO, 70));
}

TEST(Supervision, NothingHappensWithoutALoopPriority) {
  std::pair<int, int> own{};
  std::thread([&] {
    start_supervision_realtime("test", RealtimeSettings{});
    own = scheduling_of_this_thread();
  }).join();
  EXPECT_EQ(own.first, SCHED_OTHER);
}

}  // namespace
}  // namespace mvip::runtime
