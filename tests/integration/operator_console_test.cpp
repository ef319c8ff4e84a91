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
  // ISOLATE needs the floater settled; right after LEVITATE completes the
  // settle hold can restart on a noisy velocity sample (seen once in CI), and
  // the operator's procedure is then to try again: at most three times.
  int isolate = 1;
  for (int attempt = 0; attempt < 3 && isolate != 0; ++attempt) {
    if (attempt > 0) std::this_thread::sleep_for(1s);
    isolate = console(s.system, {"mode", "isolate"}).exit_code;
  }
  ASSERT_EQ(isolate, 0) << s.system.logs();

  const auto status = console(s.system, {"status"});
  EXPECT_EQ(status.exit_code, 0);
  EXPECT_NE(status.output.find("ISOLATE"), std::string::npos);
  for (const char* component : {"plant", "sensing", "control", "allocation", "health", "calibration"}) {
    EXPECT_NE(status.output.find(component), std::string::npos) << component << " missing from status";
  }
  const auto history = console(s.system, {"history"});
  EXPECT_EQ(history.exit_code, 0);
  EXPECT_NE(history.output.find("LEVITATE"), std::string::npos);
  EXPECT_NE(history.output.find("REJECTED"), std::string::npos);

  EXPECT_EQ(console(s.system, {"mode", "lock"}).exit_code, 0) << s.system.logs();
  EXPECT_EQ(console(s.system, {"mode", "hover"}).exit_code, 2);
}

}  // namespace
}  // namespace mvip::integration
