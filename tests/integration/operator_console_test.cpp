// The scripted operator run of the ground segment against the running
// system, through the mvip-ground binary exactly as an operator (or a
// procedure script) would use it: exit codes and printed stages.
#include <gtest/gtest.h>

#include <filesystem>

#include "system_test_support.hpp"

namespace mvip::integration {
namespace {

struct ConsoleRun {
  int exit_code;
  std::string output;
};

ConsoleRun console(const FlightSystem& system, std::vector<std::string> args) {
  static int n = 0;
  const auto log = std::filesystem::temp_directory_path() /
                   ("mvip_console_" + std::to_string(::getpid()) + "_" + std::to_string(++n) + ".out");
  std::vector<std::string> argv = {runtime::find_executable(MVIP_BUILD_DIR, "mvip-ground")};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.insert(argv.end(), {"--dds", "fast", "--domain", std::to_string(system.spec().domain)});
  runtime::ChildProcess child({argv, {}, log.string()});
  const auto code = child.wait_for_exit(120s);
  const std::string out = read_text(log.string());
  std::filesystem::remove(log);
  std::printf("$ mvip-ground %s\n%s", args.front().c_str(), out.c_str());
  return {code.value_or(-1), out};
}

TEST(OperatorConsole, ScriptedRunCommandsTheModesAndReportsEveryStage) {
  FlightSystemSpec spec;
  spec.domain = 39;
  RunningSystem s(spec);
  ASSERT_TRUE(ready(s));

  const auto refused = console(s.system, {"mode", "isolate"});
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.output.find("REJECTED"), std::string::npos);
  EXPECT_NE(refused.output.find("ISOLATE is not allowed from LOCKED"), std::string::npos);

  const auto levitate = console(s.system, {"mode", "levitate"});
  ASSERT_EQ(levitate.exit_code, 0) << s.system.logs();
  for (const char* stage : {"ACCEPTED", "EXECUTING", "COMPLETED"}) {
    EXPECT_NE(levitate.output.find(stage), std::string::npos) << stage;
  }
  // A first ISOLATE after LEVITATE COMPLETED succeeds: the settle hold has
  // hysteresis, so a noisy sample right after the goal cannot undo it.
  const auto isolate = console(s.system, {"mode", "isolate"});
  ASSERT_EQ(isolate.exit_code, 0) << isolate.output << s.system.logs();

  const auto status = console(s.system, {"status"});
  EXPECT_EQ(status.exit_code, 0);
  EXPECT_NE(status.output.find("ISOLATE"), std::string::npos);
  for (const char* component : {"plant", "sensing", "control", "allocation", "health", "calibration"}) {
    EXPECT_NE(status.output.find(component), std::string::npos) << component << " missing from status";
  }
  // Nothing to acknowledge: the acknowledgement is refused with the reason, and is on record.
  const auto ack = console(s.system, {"ack-fault"});
  EXPECT_EQ(ack.exit_code, 1);
  EXPECT_NE(ack.output.find("REJECTED"), std::string::npos) << ack.output;
  EXPECT_NE(ack.output.find("no emergency lock to acknowledge (mode ISOLATE)"), std::string::npos) << ack.output;
  const auto history = console(s.system, {"history"});
  EXPECT_EQ(history.exit_code, 0);
  EXPECT_NE(history.output.find("LEVITATE"), std::string::npos);
  EXPECT_NE(history.output.find("REJECTED"), std::string::npos);
  EXPECT_NE(history.output.find("ACK_FAULT"), std::string::npos) << history.output;

  EXPECT_EQ(console(s.system, {"mode", "lock"}).exit_code, 0) << s.system.logs();
  EXPECT_EQ(console(s.system, {"mode", "hover"}).exit_code, 2);
}

}  // namespace
}  // namespace mvip::integration
