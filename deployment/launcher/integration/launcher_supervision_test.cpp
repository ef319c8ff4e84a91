// mvip-launch as a process: a signal stops every process it started (pid and
// process group gone, bounded), and kill -9 of a supervised process is
// restarted, counted in status.json and on the bus (a fresh heartbeat
// counter), until the restart limit, after which it is given up.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <csignal>
#include <thread>

#include "launch_harness.hpp"

namespace mvip::deployment::testing {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;

// No plant: the components idle on their own domain, which is all a
// supervision test needs, and one co-located mvip-host among them.
std::string idle_descriptor(int max_restarts) {
  return "name: idle\n"
         "computers: [{name: sim, loopback: true}]\n"
         "partitions: [{name: p, computer: sim}]\n"
         "processes:\n"
         "  - {name: health, partition: p, component: health}\n"
         "  - name: allocation\n"
         "    partition: p\n"
         "    component: allocation\n"
         "    restart: {policy: on-failure, max_restarts: " + std::to_string(max_restarts) + ", backoff_ms: 300}\n"
         "  - {name: loop, partition: p, components: [{component: sensing}, {component: control}]}\n";
}

LaunchSpec spec_for(const TempDir& dir, int domain, int max_restarts) {
  return {dir.write("idle.yaml", idle_descriptor(max_restarts)), dir.path() + "/run",
          {"--domain", std::to_string(domain), "--run-for", "90", "--grace-ms", "2000"}, {}, {}};
}

bool running(const json& p) { return p["state"] == "running" && p["pid"].get<int>() > 0; }

std::vector<pid_t> pids_once_running(const Launch& launch, const std::vector<std::string>& names) {
  std::vector<pid_t> pids;
  for (const auto& n : names) {
    if (const auto p = launch.wait_for(n, running, 15s)) pids.push_back((*p)["pid"].get<pid_t>());
  }
  return pids;
}

class LauncherSignal : public ::testing::TestWithParam<int> {};

TEST_P(LauncherSignal, StopsEveryProcessAndItsGroup) {
  const int signal = GetParam();
  TempDir dir("launch-signal");
  Launch launch(spec_for(dir, signal == SIGTERM ? 50 : 51, 3));
  const auto pids = pids_once_running(launch, {"health", "allocation", "loop"});
  ASSERT_EQ(pids.size(), 3u) << launch.output();
  std::this_thread::sleep_for(1500ms);  // past start-up: participants created, threads running
  for (pid_t pid : pids) ASSERT_FALSE(pid_gone(pid)) << "pid " << pid << " should be running\n" << launch.output();

  const auto sent = std::chrono::steady_clock::now();
  ASSERT_EQ(::kill(launch.pid(), signal), 0);
  const auto code = launch.process().wait_for_exit(20s);  // 3 processes x 2 s grace, with margin
  const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  ASSERT_TRUE(code) << "mvip-launch still running 20 s after " << strsignal(signal) << "\n" << launch.output();
  EXPECT_EQ(*code, 0) << launch.output();
  std::printf("  %s: mvip-launch and its 3 processes gone after %.2f s\n", strsignal(signal), took_s);
  for (pid_t pid : pids) {
    EXPECT_TRUE(pid_gone(pid)) << "pid " << pid << " survived the launcher";
    EXPECT_TRUE(group_gone(pid)) << "process group " << pid << " still has a member";
  }
  EXPECT_TRUE(group_gone(launch.pid()));
  for (const auto& p : launch.status()["processes"]) EXPECT_EQ(p["state"], "stopped") << p.dump();
}

INSTANTIATE_TEST_SUITE_P(Signals, LauncherSignal, ::testing::Values(SIGTERM, SIGINT),
                         [](const auto& info) { return std::string(info.param == SIGTERM ? "SIGTERM" : "SIGINT"); });

// The HealthStatus of `component` as mvip-ground status --json hears it; null if not heard.
json health_on_bus(int domain, const std::string& component) {
  const auto r = run_tool({build_executable("mvip-ground"), "status", "--json", "--listen", "3", "--domain",
                           std::to_string(domain)}, 20s);
  const auto j = json::parse(r.output.substr(std::min(r.output.find('{'), r.output.size())), nullptr, false);
  if (!j.is_object()) return nullptr;
  for (const auto& c : j["components"]) {
    if (c["name"] == component) return c;
  }
  return nullptr;
}

long long heartbeat_on_bus(int domain, const std::string& component) {
  const json c = health_on_bus(domain, component);
  return c.is_object() ? c["heartbeat"].get<long long>() : -1;
}

TEST(LauncherRestart, RestartsAKilledProcessCountsItAndGivesUpAtTheLimit) {
  constexpr int kDomain = 52;
  TempDir dir("launch-restart");
  Launch launch(spec_for(dir, kDomain, 2));
  auto current = launch.wait_for("allocation", running, 15s);
  ASSERT_TRUE(current) << launch.output();
  // mvip-ground listens as the launch's console identity (docs/security.md).
  ::setenv("MVIP_SECURITY", "on", 1);
  ::setenv("MVIP_SECURITY_DIR", (dir.path() + "/run/security").c_str(), 1);
  std::this_thread::sleep_for(8s);  // several 1 Hz heartbeats: well above a fresh counter
  const long long beats_before = heartbeat_on_bus(kDomain, "allocation");
  ASSERT_GT(beats_before, 4) << "allocation's HealthStatus not heard on domain " << kDomain << "\n" << launch.output();

  for (int restart = 1; restart <= 2; ++restart) {
    const pid_t victim = (*current)["pid"].get<pid_t>();
    ASSERT_EQ(::kill(victim, SIGKILL), 0);
    current = launch.wait_for("allocation", [&](const json& p) {
      return running(p) && p["restarts"] == restart && p["pid"].get<pid_t>() != victim;
    }, 10s);
    ASSERT_TRUE(current) << "no restart " << restart << "\n" << launch.output();
    EXPECT_EQ((*current)["last_exit"], 137);
    EXPECT_NE(launch.output().find("allocation exited with 137: restarting in 300 ms (restart " +
                                   std::to_string(restart) + " of 2)"), std::string::npos) << launch.output();
  }
  // On the bus, a restart is a new HealthStatus writer whose heartbeat counts
  // from 0 again, and whose detail carries the launcher's restart count.
  const json after = health_on_bus(kDomain, "allocation");
  ASSERT_TRUE(after.is_object()) << "the restarted allocation is not heard";
  const long long beats_after = after["heartbeat"].get<long long>();
  std::printf("  allocation on the bus: heartbeat %lld before, %lld after 2 restarts; detail '%s'\n", beats_before,
              beats_after, after["detail"].get<std::string>().c_str());
  EXPECT_LT(beats_after, beats_before);
  EXPECT_NE(after["detail"].get<std::string>().find("[restart 2]"), std::string::npos) << after.dump();

  ASSERT_EQ(::kill((*current)["pid"].get<pid_t>(), SIGKILL), 0);
  const auto given_up = launch.wait_for("allocation", [](const json& p) { return p["state"] == "gave-up"; }, 10s);
  ASSERT_TRUE(given_up) << launch.output();
  EXPECT_EQ((*given_up)["restarts"], 2);
  EXPECT_NE(launch.output().find("restart limit 2 reached, giving up"), std::string::npos) << launch.output();
  std::this_thread::sleep_for(1s);  // the limit holds: no further start
  EXPECT_EQ(launch.status()["processes"][1]["state"], "gave-up");
  EXPECT_TRUE(launch.wait_for("health", running, 0ms)) << "the others run on";

  ASSERT_EQ(::kill(launch.pid(), SIGTERM), 0);
  const auto code = launch.process().wait_for_exit(20s);
  ASSERT_TRUE(code);
  EXPECT_EQ(*code, 1) << "exit 1: a process was given up";
}

}  // namespace
}  // namespace mvip::deployment::testing
