// A partition that requires real-time settings gets them or does not start:
// a loop process started without the privilege (setpriv drops CAP_SYS_NICE
// and CAP_IPC_LOCK, prlimit sets RLIMIT_RTPRIO / RLIMIT_MEMLOCK low) or asked
// for a CPU that does not exist exits with code 4 and a message naming what
// is missing; marked optional, it warns and runs on (docs/deployment.md,
// "Real-time settings"). Domain 58.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "launch_harness.hpp"

namespace mvip::deployment::testing {
namespace {

using namespace std::chrono_literals;

constexpr const char* kDomain = "58";

const std::vector<std::string> kUnprivileged = {"/usr/bin/prlimit", "--rtprio=0:0", "--memlock=65536:65536",
                                                "/usr/bin/setpriv", "--inh-caps=-sys_nice,-ipc_lock",
                                                "--bounding-set=-sys_nice,-ipc_lock", "--"};

ToolResult run_sensing(const Env& env, const std::vector<std::string>& prefix) {
  return run_tool({build_executable("mvip-sensing"), "--domain", kDomain, "--run-for", "1"}, 30s, env, prefix);
}

bool tools_present() {
  return std::filesystem::exists("/usr/bin/setpriv") && std::filesystem::exists("/usr/bin/prlimit");
}

TEST(RealtimeRefusal, RequiredFifoWithoutCapSysNiceRefusesToStartNamingThePrivilege) {
  if (!tools_present()) GTEST_SKIP() << "util-linux setpriv/prlimit not installed";
  const auto r = run_sensing({{"MVIP_RT_PRIORITY", "80"}}, kUnprivileged);
  ASSERT_TRUE(r.exit.has_value());
  EXPECT_EQ(*r.exit, 4) << r.output;
  EXPECT_NE(r.output.find("refusing to start"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("SCHED_FIFO priority 80 refused"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("CAP_SYS_NICE or RLIMIT_RTPRIO >= 80 (RLIMIT_RTPRIO is 0)"), std::string::npos) << r.output;
}

TEST(RealtimeRefusal, RequiredMlockallWithoutCapIpcLockRefusesToStartNamingThePrivilege) {
  if (!tools_present()) GTEST_SKIP() << "util-linux setpriv/prlimit not installed";
  const auto r = run_sensing({{"MVIP_RT_MLOCK", "1"}}, kUnprivileged);
  ASSERT_TRUE(r.exit.has_value());
  EXPECT_EQ(*r.exit, 4) << r.output;
  EXPECT_NE(r.output.find("mlockall(MCL_CURRENT|MCL_FUTURE) refused"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("CAP_IPC_LOCK or a larger RLIMIT_MEMLOCK (now 65536 bytes)"), std::string::npos) << r.output;
}

TEST(RealtimeRefusal, RequiredAffinityToACpuThatDoesNotExistRefusesToStart) {
  const auto r = run_sensing({{"MVIP_RT_CPUS", "1000"}}, {});
  ASSERT_TRUE(r.exit.has_value());
  EXPECT_EQ(*r.exit, 4) << r.output;
  EXPECT_NE(r.output.find("CPU 1000 does not exist"), std::string::npos) << r.output;
}

TEST(RealtimeRefusal, OptionalSettingsRefusedWarnAndTheProcessRunsOn) {
  if (!tools_present()) GTEST_SKIP() << "util-linux setpriv/prlimit not installed";
  const auto r = run_sensing({{"MVIP_RT_PRIORITY", "80"}, {"MVIP_RT_REQUIRED", "optional"}}, kUnprivileged);
  ASSERT_TRUE(r.exit.has_value());
  EXPECT_EQ(*r.exit, 0) << r.output;  // ran its second and stopped cleanly
  EXPECT_NE(r.output.find("real-time settings optional, running without: SCHED_FIFO priority 80 refused"),
            std::string::npos)
      << r.output;
}

TEST(RealtimeRefusal, AMalformedSettingIsABadConfigurationNotSilentlyNormalScheduling) {
  const auto r = run_sensing({{"MVIP_RT_PRIORITY", "high"}}, {});
  ASSERT_TRUE(r.exit.has_value());
  EXPECT_NE(*r.exit, 0) << r.output;
  EXPECT_NE(r.output.find("MVIP_RT_PRIORITY='high': expected an integer 1..99"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace mvip::deployment::testing
