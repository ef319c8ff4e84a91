// mvip-launch with a Cyclone DDS partition that asks for shared memory: the
// iceoryx RouDi daemon starts first, the Cyclone components come up on it,
// a RouDi that aborts (as it does when a client it stops is already gone)
// is restarted and counted, and a signal to the launcher stops RouDi too.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <thread>

#include "launch_harness.hpp"

namespace mvip::deployment::testing {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;

constexpr int kDomain = 57;

bool running(const json& p) { return p["state"] == "running" && p["pid"].get<int>() > 0; }

TEST(LauncherRoudi, StartsRestartsAndStopsRoudiForSharedMemoryCyclone) {
  if (::access("/usr/bin/iox-roudi", X_OK) != 0) GTEST_SKIP() << "iceoryx (iox-roudi) is not installed";
  struct stat st {};
  if (::stat("/tmp/roudi", &st) == 0) GTEST_SKIP() << "a RouDi already runs on this host (/tmp/roudi): one per host";
  TempDir dir("launch-roudi");
  const std::string descriptor = dir.write("shm.yaml",
      "name: shm\n"
      "computers: [{name: sim, loopback: true}]\n"
      "partitions: [{name: p, computer: sim, dds: cyclone, shared_memory: true}]\n"
      "processes:\n"
      "  - {name: health, partition: p, component: health, restart: {policy: on-failure, max_restarts: 5, backoff_ms: 300}}\n"
      "  - {name: allocation, partition: p, component: allocation, restart: {policy: on-failure, max_restarts: 5, backoff_ms: 300}}\n");
  Launch launch({descriptor, dir.path() + "/run", {"--domain", std::to_string(kDomain), "--run-for", "60", "--grace-ms", "2000"}, {}, {}});

  const auto roudi = launch.wait_for("iox-roudi", running, 15s);
  ASSERT_TRUE(roudi) << launch.output();
  ASSERT_TRUE(launch.wait_for("health", running, 15s)) << launch.output();
  ASSERT_TRUE(launch.wait_for("allocation", running, 15s)) << launch.output();
  std::this_thread::sleep_for(1500ms);  // the components registered with RouDi and run on it
  const auto health = launch.wait_for("health", running, 1s);
  ASSERT_TRUE(health) << "health did not stay up on shared-memory Cyclone\n" << launch.output();
  EXPECT_EQ((*health)["restarts"], 0) << launch.log_of("health");

  const pid_t first = (*roudi)["pid"].get<pid_t>();
  ASSERT_EQ(::kill(first, SIGABRT), 0);
  const auto again = launch.wait_for(
      "iox-roudi", [&](const json& p) { return running(p) && p["pid"].get<pid_t>() != first; }, 10s);
  ASSERT_TRUE(again) << launch.output();
  EXPECT_EQ((*again)["restarts"], 1);
  EXPECT_EQ((*again)["last_exit"], 128 + SIGABRT);

  ASSERT_EQ(::kill(launch.pid(), SIGTERM), 0);
  const auto code = launch.process().wait_for_exit(20s);
  ASSERT_TRUE(code) << launch.output();
  const pid_t second = (*again)["pid"].get<pid_t>();
  EXPECT_TRUE(eventually([&] { return pid_gone(second); }, 5s)) << "RouDi outlived the launcher";
  const auto status = launch.status();
  for (const auto& p : status["processes"]) EXPECT_EQ(p["state"], "stopped") << p.dump();
}

}  // namespace
}  // namespace mvip::deployment::testing
