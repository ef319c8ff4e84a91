// The mvip-ground binary itself against FakeHealth in this process (domain
// 18, this process's partition): what it prints and its exit codes, 0
// completed, 1 rejected/failed, 2 bad arguments, 3 no answer.
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <sstream>
#include <string>
#include <vector>

#include "fake_health.hpp"
#include "mvip/runtime/test_participant.hpp"

namespace mvip::ground {
namespace {

struct Run {
  int code = -1;
  std::string output;  // stdout and stderr
};

std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// Runs the console with only stdin/stdout/stderr: this process's DDS sockets
// must not leak into it (a child holding the fake's discovery sockets made
// discovery fail now and then; popen would pass them on). Bounded twice: the
// console's own waits, and coreutils timeout around it.
Run run_console(const std::string& args, const std::string& partition) {
  auto argv_words = words("timeout 30 " MVIP_GROUND_EXE " " + args + " --domain 18 --partition " + partition);
  std::vector<char*> argv;
  for (auto& w : argv_words) argv.push_back(w.data());
  argv.push_back(nullptr);
  int fds[2];
  Run r;
  if (pipe(fds) != 0) return r;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
  posix_spawn_file_actions_addclosefrom_np(&actions, 3);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "timeout", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  std::array<char, 512> buf{};
  for (ssize_t n; spawned == 0 && (n = read(fds[0], buf.data(), buf.size())) > 0;) r.output.append(buf.data(), n);
  close(fds[0]);
  int status = 0;
  if (spawned == 0 && waitpid(pid, &status, 0) == pid && WIFEXITED(status)) r.code = WEXITSTATUS(status);
  return r;
}

class ConsoleCli : public ::testing::Test {
 protected:
  const std::string partition_ = "console_cli_" + std::to_string(::getpid());
  std::unique_ptr<bus::Participant> bus_ = runtime::make_test_participant("console_cli", 18);
  test::FakeHealth health_{*bus_};
};

TEST_F(ConsoleCli, ACompletedCommandPrintsEachStageAndExits0) {
  const auto r = run_console("mode levitate", partition_);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("LEVITATE sent by console"), std::string::npos) << r.output;
  const auto accepted = r.output.find(" s ACCEPTED");
  const auto executing = r.output.find(" s EXECUTING");
  const auto completed = r.output.find(" s COMPLETED");
  ASSERT_NE(completed, std::string::npos) << r.output;
  EXPECT_LT(accepted, executing);
  EXPECT_LT(executing, completed);
  const auto line = r.output.rfind('\n', accepted) + 1;
  EXPECT_EQ(r.output.substr(line, 3), "+0.") << r.output;  // "+0.0xx s ACCEPTED", time since sending
}

TEST_F(ConsoleCli, ARejectedCommandPrintsTheReasonAndExits1) {
  const auto r = run_console("mode ISOLATE", partition_);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find(test::kIsolateRefusal), std::string::npos) << r.output;
}

TEST_F(ConsoleCli, NoFinalAckWithinTheWaitExits3) {
  const auto r = run_console("mode lock --wait 1.5", partition_);
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("no final ack"), std::string::npos) << r.output;
}

TEST_F(ConsoleCli, BadArgumentsExit2NamingWhatIsValid) {
  const auto unknown_mode = run_console("mode hover", partition_);
  EXPECT_EQ(unknown_mode.code, 2) << unknown_mode.output;
  EXPECT_NE(unknown_mode.output.find("levitate, isolate, calibrate, lock"), std::string::npos) << unknown_mode.output;
  const auto bad_timeout = run_console("mode levitate --timeout 900", partition_);
  EXPECT_EQ(bad_timeout.code, 2) << bad_timeout.output;
  const auto unknown_command = run_console("hover", partition_);
  EXPECT_EQ(unknown_command.code, 2) << unknown_command.output;
  EXPECT_NE(unknown_command.output.find("mode, ack-fault, status, watch, history"), std::string::npos) << unknown_command.output;
  EXPECT_EQ(health_.commands_answered(), 0);  // nothing reached the bus
}

TEST_F(ConsoleCli, StatusShowsModeComponentsCoilsAndTheLastCommands) {
  ASSERT_EQ(run_console("mode isolate", partition_).code, 1);
  const auto r = run_console("status", partition_);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("mode         LOCKED"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("3:FAIL"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("health       NOMINAL"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("REJECTED"), std::string::npos) << r.output;  // transient-local ack, late joiner
  const auto j = run_console("status --json", partition_);
  EXPECT_EQ(j.code, 0) << j.output;
  EXPECT_NE(j.output.find("\"coil_healthy\""), std::string::npos) << j.output;
}

TEST_F(ConsoleCli, WatchOnceDrawsOneFrameWithTheLimitMarkers) {
  const auto r = run_console("watch --once", partition_);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("<< WARN"), std::string::npos) << r.output;  // x at 1.5 mm
  EXPECT_EQ(r.output.find("\x1b"), std::string::npos) << r.output;
}

TEST_F(ConsoleCli, HistoryListsTheCommandsOfThisBus) {
  ASSERT_EQ(run_console("mode levitate", partition_).code, 0);
  ASSERT_EQ(run_console("mode isolate", partition_).code, 1);
  const auto r = run_console("history", partition_);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_LT(r.output.find("COMPLETED"), r.output.find("REJECTED")) << r.output;
}

TEST(ConsoleCliAlone, WithoutHealthModeAndStatusExit3) {
  const std::string nobody = "console_nobody_" + std::to_string(::getpid());
  const auto mode = run_console("mode levitate", nobody);
  EXPECT_EQ(mode.code, 3) << mode.output;
  EXPECT_NE(mode.output.find("no health component answers"), std::string::npos) << mode.output;
  const auto status = run_console("status --listen 0.5", nobody);
  EXPECT_EQ(status.code, 3) << status.output;
}

}  // namespace
}  // namespace mvip::ground
