// The MVIP_RT_* variables (runtime/realtime.hpp): parsed strictly, since a
// typo must not silently mean normal scheduling.
#include <gtest/gtest.h>

#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <cstdlib>
#include <thread>

#include "mvip/runtime/loop_thread.hpp"
#include "mvip/runtime/middleware_threads.hpp"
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

TEST(MiddlewareSettings, AreTenBelowTheLoopThreadsOnTheSameCpusWithoutMlock) {
  RealtimeSettings loop;
  loop.priority = 80;
  loop.cpus = {1};
  loop.lock_memory = true;
  loop.required = false;
  const auto m = middleware_settings(loop);
  EXPECT_EQ(m.priority, 70);
  EXPECT_EQ(m.cpus, (std::vector<int>{1}));
  EXPECT_FALSE(m.lock_memory);
  EXPECT_FALSE(m.required);
  loop.priority = 5;
  EXPECT_EQ(middleware_settings(loop).priority, 1);  // never 0: that is not a SCHED_FIFO priority
  EXPECT_FALSE(middleware_settings(RealtimeSettings{}).any());
}

// What a thread sees of its own scheduling.
struct Scheduling {
  int policy = -1;
  int priority = -1;
  int cpus = -1;
};

Scheduling scheduling_of_this_thread() {
  Scheduling s;
  sched_param p{};
  ::pthread_getschedparam(::pthread_self(), &s.policy, &p);
  s.priority = p.sched_priority;
  cpu_set_t set;
  CPU_ZERO(&set);
  ::pthread_getaffinity_np(::pthread_self(), sizeof(set), &set);
  s.cpus = CPU_COUNT(&set);
  return s;
}

Scheduling scheduling_of_a_new_thread() {
  Scheduling s;
  std::thread([&] { s = scheduling_of_this_thread(); }).join();
  return s;
}

bool may_use_fifo() {
  sched_param p{};
  p.sched_priority = 1;
  if (::pthread_setschedparam(::pthread_self(), SCHED_FIFO, &p) != 0) return false;
  p.sched_priority = 0;
  ::pthread_setschedparam(::pthread_self(), SCHED_OTHER, &p);
  return true;
}

TEST(MiddlewareThreadScope, ThreadsStartedInsideInheritItAndTheCallerGetsItsOwnSchedulingBack) {
  if (!may_use_fifo()) GTEST_SKIP() << "no CAP_SYS_NICE / RLIMIT_RTPRIO here: SCHED_FIFO cannot be tried";
  const Scheduling before = scheduling_of_this_thread();
  ASSERT_EQ(before.policy, SCHED_OTHER);
  RealtimeSettings loop;
  loop.priority = 12;  // middleware 2: low enough to disturb nothing while the test runs
  loop.cpus = {0};
  {
    const MiddlewareThreadScope scope(loop, "test");
    const Scheduling inside = scheduling_of_a_new_thread();
    EXPECT_EQ(inside.policy, SCHED_FIFO);
    EXPECT_EQ(inside.priority, 2);
    EXPECT_EQ(inside.cpus, 1);
  }
  const Scheduling after = scheduling_of_this_thread();
  EXPECT_EQ(after.policy, before.policy);
  EXPECT_EQ(after.priority, before.priority);
  EXPECT_EQ(after.cpus, before.cpus);
  EXPECT_EQ(scheduling_of_a_new_thread().policy, SCHED_OTHER);  // threads started later: normal
}

TEST(MiddlewareThreadScope, ARequiredRefusalThrowsNamingTheMiddlewareAndUndoesWhatWasApplied) {
  if (!may_use_fifo()) GTEST_SKIP() << "no CAP_SYS_NICE / RLIMIT_RTPRIO here: SCHED_FIFO cannot be tried";
  RealtimeSettings loop;
  loop.priority = 12;
  loop.cpus = {1000};  // refused; SCHED_FIFO 2 is applied all the same, then undone
  try {
    const MiddlewareThreadScope scope(loop, "test");
    FAIL() << "a required CPU that does not exist was accepted";
  } catch (const RealtimeError& e) {
    EXPECT_NE(std::string(e.what()).find("middleware threads: CPU affinity 1000 refused: CPU 1000 does not exist"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(scheduling_of_this_thread().policy, SCHED_OTHER);
}

TEST(MiddlewareThreadScope, AnOptionalRefusalRunsOnWithWhatCouldBeHad) {
  if (!may_use_fifo()) GTEST_SKIP() << "no CAP_SYS_NICE / RLIMIT_RTPRIO here: SCHED_FIFO cannot be tried";
  RealtimeSettings loop;
  loop.priority = 12;
  loop.cpus = {1000};
  loop.required = false;
  {
    const MiddlewareThreadScope scope(loop, "test");
    EXPECT_EQ(scheduling_of_a_new_thread().policy, SCHED_FIFO);
  }
  EXPECT_EQ(scheduling_of_this_thread().policy, SCHED_OTHER);
}

}  // namespace
}  // namespace mvip::runtime
