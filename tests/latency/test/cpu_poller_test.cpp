#include "cpu_poller.hpp"

#include <gtest/gtest.h>
#include <sched.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace mvip::latency {
namespace {

using namespace std::chrono_literals;

// The scheduling policy of each of this process's threads (/proc, field 41).
std::vector<int> thread_policies() {
  std::vector<int> out;
  for (const auto& t : std::filesystem::directory_iterator("/proc/self/task")) {
    std::ifstream in(t.path() / "stat");
    std::string all((std::istreambuf_iterator<char>(in)), {});
    std::istringstream fields(all.substr(all.rfind(')') + 2));  // after the name, field 3 on
    std::string f;
    for (int i = 3; i <= 41 && fields >> f; ++i) {
      if (i == 41) out.push_back(std::stoi(f));
    }
  }
  return out;
}

int idle_threads() {
  int n = 0;
  for (int p : thread_policies()) n += p == SCHED_IDLE;
  return n;
}

TEST(CpuPoller, CpuListsParseAndBadItemsAreNamed) {
  EXPECT_EQ(parse_cpu_list("0,1,3"), (std::vector<int>{0, 1, 3}));
  for (const char* bad : {"", "a", "1,,2", "-1", "1x", "99999"}) {
    try {
      parse_cpu_list(bad);
      ADD_FAILURE() << "'" << bad << "' accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("CPU"), std::string::npos) << e.what();
    }
  }
}

TEST(CpuPoller, OneIdlePollerPerCpuUntilStopped) {
  const auto cpus = allowed_cpus();
  ASSERT_FALSE(cpus.empty());
  std::atomic<bool> stop{false};
  std::thread run([&] { poll_cpus({cpus, 0.0}, stop); });
  int seen = 0;
  for (auto until = std::chrono::steady_clock::now() + 10s; std::chrono::steady_clock::now() < until && seen < int(cpus.size());) {
    std::this_thread::sleep_for(10ms);
    seen = idle_threads();
  }
  stop.store(true);
  run.join();
  EXPECT_EQ(seen, int(cpus.size())) << "SCHED_IDLE pollers running";
  EXPECT_EQ(idle_threads(), 0) << "a poller outlived the stop";
}

TEST(CpuPoller, StopsByItselfAfterRunFor) {
  std::atomic<bool> never{false};
  const auto start = std::chrono::steady_clock::now();
  poll_cpus({{allowed_cpus().front()}, 0.1}, never);
  EXPECT_GE(std::chrono::steady_clock::now() - start, 100ms);
}

TEST(CpuPoller, ACpuItCannotUseIsAnErrorNamingIt) {
  std::atomic<bool> stop{false};
  try {
    poll_cpus({{CPU_SETSIZE - 1}, 5.0}, stop);
    FAIL() << "a poller on CPU " << CPU_SETSIZE - 1 << " started";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("CPU " + std::to_string(CPU_SETSIZE - 1)), std::string::npos) << e.what();
  }
  EXPECT_EQ(idle_threads(), 0);
}

}  // namespace
}  // namespace mvip::latency
