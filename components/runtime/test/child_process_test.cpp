// ChildProcess: the start, stop and reaping that the integration tests and
// the launcher rely on to never leave a process behind.
#include "mvip/runtime/child_process.hpp"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace mvip::runtime {
namespace {

using namespace std::chrono_literals;

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string temp_log(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()) + ".log");
  std::filesystem::remove(p);
  return p.string();
}

TEST(ChildProcess, ReportsTheExitCodeAndWritesOutputAndEnvironmentToTheLog) {
  const auto log = temp_log("child_exit");
  ChildProcess child({{"/bin/sh", "-c", "echo value=$MVIP_CHILD_TEST; exit 3"}, {{"MVIP_CHILD_TEST", "42"}}, log});
  EXPECT_EQ(child.wait_for_exit(5000ms), 3);
  EXPECT_FALSE(child.running());
  EXPECT_EQ(read_file(log), "value=42\n");
  std::filesystem::remove(log);
}

TEST(ChildProcess, InheritsNoDescriptorBeyondStdio) {
  const int leaked = ::open("/dev/null", O_RDONLY);  // not close-on-exec, like some DDS sockets
  ASSERT_GE(leaked, 3);
  const auto log = temp_log("child_fds");
  ChildProcess child({{"/bin/sh", "-c", "ls /proc/self/fd"}, {}, log});
  EXPECT_EQ(child.wait_for_exit(5000ms), 0);
  ::close(leaked);
  std::istringstream fds(read_file(log));
  for (std::string fd; fds >> fd;) EXPECT_LE(std::stoi(fd), 3) << "descriptor " << fd << " crossed the exec";
  std::filesystem::remove(log);
}

TEST(ChildProcess, StopEndsALongRunningChildWithSigterm) {
  ChildProcess child({{"/bin/sleep", "30"}, {}, ""});
  EXPECT_TRUE(child.running());
  EXPECT_EQ(child.stop(2000ms), 128 + SIGTERM);
  EXPECT_EQ(::kill(child.pid(), 0), -1);  // reaped: no such process
}

TEST(ChildProcess, StopKillsAChildThatIgnoresSigterm) {
  ChildProcess child({{"/bin/sh", "-c", "trap '' TERM; sleep 30 & wait"}, {}, ""});
  std::this_thread::sleep_for(100ms);  // let the shell install its trap
  EXPECT_EQ(child.stop(300ms), 128 + SIGKILL);
}

TEST(ChildProcess, SignalsReachTheWholeProcessGroup) {
  ChildProcess child({{"/bin/sh", "-c", "sleep 30; exit 0"}, {}, ""});
  std::this_thread::sleep_for(100ms);
  child.send_signal(SIGKILL);  // the shell and its sleep
  EXPECT_EQ(child.wait_for_exit(2000ms), 128 + SIGKILL);
  // Nobody left in the group once init has reaped the orphaned sleep.
  for (int i = 0; i < 200 && ::kill(-child.pid(), 0) == 0; ++i) std::this_thread::sleep_for(10ms);
  EXPECT_EQ(::kill(-child.pid(), 0), -1);
}

TEST(ChildProcess, RefusesAMissingExecutableNamingIt) {
  try {
    ChildProcess child({{"/nonexistent/mvip-nothing"}, {}, ""});
    FAIL() << "started a missing executable";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/mvip-nothing"), std::string::npos) << e.what();
  }
}

TEST(ChildProcess, FindExecutableSearchesTheBuildTreeAndNamesWhatIsMissing) {
  const auto dir = std::filesystem::temp_directory_path() / ("mvip_find_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "components" / "plant");
  std::ofstream(dir / "components" / "plant" / "mvip-plant") << "";
  EXPECT_EQ(find_executable(dir.string(), "mvip-plant"), (dir / "components" / "plant" / "mvip-plant").string());
  EXPECT_THROW(find_executable(dir.string(), "mvip-nothing"), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mvip::runtime
