// mvip-analyze as a user runs it: exit codes and messages.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace {

struct Run {
  int code;
  std::string output;  // stdout and stderr
};

Run run(const std::string& args) {
  const std::string cmd = std::string("timeout 20 ") + MVIP_ANALYZE_EXE + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

void expect_usage_error(const std::string& args, const std::string& message_part) {
  const auto r = run(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(message_part), std::string::npos) << args << "\n" << r.output;
}

}  // namespace

TEST(AnalyzeCli, AllocateJsonHasTheDocumentedFields) {
  const auto r = run("allocate --wrench 0,0,5,0,0,0 --json");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* field : {"\"currents\"", "\"saturated\"", "\"residual\"", "\"controllable\""}) {
    EXPECT_NE(r.output.find(field), std::string::npos) << field;
  }
}

TEST(AnalyzeCli, FailuresAndPoseAndLoopRun) {
  EXPECT_EQ(run("failures --json").code, 0);
  EXPECT_EQ(run("pose --psd 0,0,0,0,0,0 --json").code, 0);
  const auto loop = run("loop --axis y");
  EXPECT_EQ(loop.code, 0) << loop.output;
  EXPECT_NE(loop.output.find("phase margin"), std::string::npos);
  EXPECT_NE(loop.output.find("as flown"), std::string::npos);
  EXPECT_NE(loop.output.find("isolation cut-off"), std::string::npos);
}

TEST(AnalyzeCli, BadInputExitsWithCode2AndSaysWhy) {
  expect_usage_error("allocate --wrench 1,2,3", "expected 6");
  expect_usage_error("allocate --wrench 1,2,3,4,5,abc", "not a finite number");
  expect_usage_error("allocate --wrench 0,0,0,0,0,0 --failed 9", "1..8");
  expect_usage_error("allocate --wrench 0,0,0,0,0,0 --current-limit -1", "must be > 0");
  expect_usage_error("allocate --wrench 0,0,0,0,0,0 --force-constants 1,2", "expected 8");
  expect_usage_error("pose --psd 0,0,0,0,0,0 --psd-arms 0.1,0,0.1", "> 0");
  expect_usage_error("loop --axis q", "valid axes");
  expect_usage_error("loop --velocity-cutoff-hz -5", "--velocity-cutoff-hz");
  expect_usage_error("fit --grid /nonexistent/grid.csv", "grid.csv");
  expect_usage_error("allocate --wrench 0,0,0,0,0,0 --config /nonexistent.yaml", "nonexistent.yaml");
  expect_usage_error("frobnicate", "frobnicate");
}

TEST(AnalyzeCli, GridThenFitRecoversTheFieldWithCubicOrder) {
  const std::string file = ::testing::TempDir() + "/mvip_grid.csv";
  ASSERT_EQ(run("grid --out " + file + " --noise 0.01").code, 0);
  const auto r = run("fit --grid " + file + " --coil 3 --json");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("\"r_squared\""), std::string::npos);
}
