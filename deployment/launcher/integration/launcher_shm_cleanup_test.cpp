// A supervised process killed with -9 cannot remove its Fast DDS
// data-sharing segments from /dev/shm; the launcher removes them (the files
// named after the GUID prefixes the child listed in its manifest), and only
// them: a live sibling keeps its own. A child that stops normally removes
// its own (bus/shm_files.hpp).
#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <thread>

#include "launch_harness.hpp"
#include "mvip/bus/shm_files.hpp"

namespace mvip::deployment::testing {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;

constexpr int kDomain = 56;

std::string descriptor() {
  return "name: shm\n"
         "computers: [{name: sim, loopback: true}]\n"
         "partitions: [{name: p, computer: sim}]\n"
         "processes:\n"
         "  - {name: health, partition: p, component: health}\n"
         "  - name: allocation\n"
         "    partition: p\n"
         "    component: allocation\n"
         "    restart: {policy: on-failure, max_restarts: 1, backoff_ms: 300}\n";
}

std::vector<std::string> prefixes_in(const std::string& manifest) {
  std::vector<std::string> out;
  std::ifstream in(manifest);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) out.push_back(line);
  }
  return out;
}

std::size_t files_of_all(const std::vector<std::string>& prefixes) {
  std::size_t n = 0;
  for (const auto& p : prefixes) n += bus::shm::files_of(p).size();
  return n;
}

bool running(const json& p) { return p["state"] == "running" && p["pid"].get<int>() > 0; }

TEST(LauncherShm, RemovesWhatAKilledChildLeftAndNothingElse) {
  TempDir dir("launch-shm");
  const std::string run = dir.path() + "/run";
  Launch launch({dir.write("shm.yaml", descriptor()), run,
                 {"--domain", std::to_string(kDomain), "--run-for", "60", "--grace-ms", "2000"}, {}, {}});
  const auto victim = launch.wait_for("allocation", running, 15s);
  ASSERT_TRUE(victim) << launch.output();
  ASSERT_TRUE(launch.wait_for("health", running, 15s)) << launch.output();
  const std::string victim_manifest = run + "/shm/allocation.prefixes";
  const std::string sibling_manifest = run + "/shm/health.prefixes";
  std::vector<std::string> victim_prefixes, sibling_prefixes;
  ASSERT_TRUE(eventually([&] {  // participants created and their endpoints matched
    victim_prefixes = prefixes_in(victim_manifest);
    sibling_prefixes = prefixes_in(sibling_manifest);
    return files_of_all(victim_prefixes) > 0 && files_of_all(sibling_prefixes) > 0;
  }, 15s)) << "no data-sharing segments of allocation (" << victim_prefixes.size() << " prefixes) or health ("
           << sibling_prefixes.size() << ") in /dev/shm: nothing to test\n" << launch.output();
  const std::size_t left = files_of_all(victim_prefixes);

  ASSERT_EQ(::kill((*victim)["pid"].get<pid_t>(), SIGKILL), 0);
  const auto restarted = launch.wait_for("allocation", [&](const json& p) {
    return running(p) && p["restarts"] == 1;
  }, 10s);
  ASSERT_TRUE(restarted) << launch.output();
  std::printf("  allocation (participant %s) killed with %zu file(s) in /dev/shm; after the launcher noticed: %zu; "
              "health's: %zu\n", victim_prefixes.front().c_str(), left, files_of_all(victim_prefixes),
              files_of_all(sibling_prefixes));
  EXPECT_EQ(files_of_all(victim_prefixes), 0u) << "the killed allocation's segments are still in /dev/shm";
  EXPECT_GT(files_of_all(sibling_prefixes), 0u) << "the launcher removed the live health's segments";
  EXPECT_NE(launch.output().find("allocation: removed " + std::to_string(left) + " shared-memory file(s)"),
            std::string::npos) << launch.output();

  std::vector<std::string> successor_prefixes;
  ASSERT_TRUE(eventually([&] {
    successor_prefixes = prefixes_in(victim_manifest);
    return !successor_prefixes.empty();
  }, 10s)) << "the restarted allocation listed no participant";
  ASSERT_EQ(::kill(launch.pid(), SIGTERM), 0);
  const auto code = launch.process().wait_for_exit(20s);
  ASSERT_TRUE(code) << launch.output();
  // Stopped by SIGTERM: each removed its own on the way out.
  EXPECT_EQ(files_of_all(sibling_prefixes), 0u);
  EXPECT_EQ(files_of_all(successor_prefixes), 0u);
}

}  // namespace
}  // namespace mvip::deployment::testing
