// Cross-vendor replay of a live run: the system runs and is commanded while
// mvip-record records it; the archive is replayed through the other DDS
// stack while a recorder on the first stack records the replay, and
// mvip-archive diff proves both archives hold the same samples, byte for
// byte. The ground tools are used as an integrator would, as processes.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>

#include "system_test_support.hpp"

namespace mvip::integration {
namespace {

namespace fs = std::filesystem;

struct ReplayCase {
  const char* name;
  std::uint32_t live_domain;
  std::uint32_t replay_domain;
  std::string live_stack;                      // system default and live recorder
  std::map<std::string, std::string> split;    // components on the other stack
  std::string replay_stack;
  std::string rerecord_stack;
};

// Test names print the case's name, not its bytes.
void PrintTo(const ReplayCase& c, std::ostream* os) { *os << c.name; }

std::string tool(const std::string& name) { return runtime::find_executable(MVIP_BUILD_DIR, name); }

std::string slurp(const fs::path& p) { return read_text(p.string()); }

class CrossVendorReplay : public ::testing::TestWithParam<ReplayCase> {
 protected:
  fs::path dir_ = fs::temp_directory_path() / ("mvip_replay_" + std::to_string(::getpid()) + "_" + GetParam().name);
  void SetUp() override {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  runtime::ChildProcess start(const std::string& exe, std::vector<std::string> args, const std::string& log) {
    args.insert(args.begin(), tool(exe));
    return runtime::ChildProcess({args, {}, (dir_ / log).string()});
  }
};

TEST_P(CrossVendorReplay, ReplayedArchiveIsIdenticalToTheLiveOne) {
  const ReplayCase& c = GetParam();
  const auto live = (dir_ / "live.mvip").string();
  const auto replayed = (dir_ / "replayed.mvip").string();
  {
    FlightSystemSpec spec;
    spec.domain = c.live_domain;
    spec.replay_domain = c.replay_domain;
    spec.default_stack = c.live_stack;
    spec.stacks = c.split;
    RunningSystem s(spec, c.live_stack);
    ASSERT_TRUE(ready(s));
    auto recorder = start("mvip-record", {"--dds", c.live_stack, "--domain", std::to_string(c.live_domain), "-o", live,
                                          "--duration", "8"}, "record_live.log");
    std::this_thread::sleep_for(1500ms);  // the recorder has matched before the first command
    ASSERT_TRUE(s.completes(msg::Mode::kLevitate));
    ASSERT_TRUE(s.completes(msg::Mode::kIsolate));
    ASSERT_EQ(recorder.wait_for_exit(30s), 0) << slurp(dir_ / "record_live.log");
  }
  auto rerecord = start("mvip-record", {"--dds", c.rerecord_stack, "--domain", std::to_string(c.replay_domain), "-o",
                                        replayed, "--duration", "60"}, "record_replay.log");
  std::this_thread::sleep_for(1500ms);
  auto replay = start("mvip-replay", {live, "--dds", c.replay_stack, "--domain", std::to_string(c.replay_domain),
                                      "--rate", "1"}, "replay.log");
  ASSERT_EQ(replay.wait_for_exit(60s), 0) << slurp(dir_ / "replay.log");
  std::this_thread::sleep_for(1000ms);  // the last samples reach the recorder
  rerecord.send_signal(SIGINT);
  ASSERT_EQ(rerecord.wait_for_exit(10s), 0) << slurp(dir_ / "record_replay.log");
  std::printf("%s%s", slurp(dir_ / "replay.log").c_str(), slurp(dir_ / "record_replay.log").c_str());

  auto diff = start("mvip-archive", {"diff", live, replayed}, "diff.log");
  const auto code = diff.wait_for_exit(60s);
  std::printf("$ mvip-archive diff live replayed\n%s", slurp(dir_ / "diff.log").c_str());
  EXPECT_EQ(code, 0) << "the replayed archive differs from the live one";

  // The operator's command history from the archive: every stage, not just the last.
  auto history = start("mvip-ground", {"history", "--archive", live}, "history.log");
  ASSERT_EQ(history.wait_for_exit(30s), 0) << slurp(dir_ / "history.log");
  const std::string h = slurp(dir_ / "history.log");
  std::printf("$ mvip-ground history --archive live\n%s", h.c_str());
  for (const char* stage : {"ACCEPTED", "EXECUTING", "COMPLETED"}) EXPECT_NE(h.find(stage), std::string::npos) << stage;
  auto missing = start("mvip-ground", {"history", "--archive", (dir_ / "nothing.mvip").string()}, "missing.log");
  EXPECT_EQ(missing.wait_for_exit(30s), 2);
  EXPECT_NE(slurp(dir_ / "missing.log").find("nothing.mvip"), std::string::npos) << slurp(dir_ / "missing.log");
}

INSTANTIATE_TEST_SUITE_P(
    Stacks, CrossVendorReplay,
    ::testing::Values(ReplayCase{"fast_live_cyclone_replay", 40, 41, "fast", {}, "cyclone", "fast"},
                      ReplayCase{"cyclone_live_fast_replay", 42, 43, "cyclone", {}, "fast", "cyclone"},
                      ReplayCase{"split_live_cyclone_replay", 44, 45, "fast",
                                 {{"plant", "cyclone"}, {"sensing", "cyclone"}, {"health", "cyclone"}}, "cyclone", "fast"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace mvip::integration
