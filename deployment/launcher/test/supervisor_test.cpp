#include <gtest/gtest.h>

#include "mvip/deployment/supervisor.hpp"

namespace mvip::deployment {
namespace {

// A process whose exit the test decides.
struct FakeProcess : SupervisedProcess {
  explicit FakeProcess(std::optional<int>* exit) : exit_(exit) {}
  int pid() const override { return 42; }
  std::optional<int> exit_status() override { return *exit_; }
  int stop(std::chrono::milliseconds) override {
    stopped = true;
    return 143;
  }
  std::optional<int>* exit_;
  bool stopped = false;
};

struct Harness {
  // `daemon`: a RouDi-like "d" started before a and b.
  explicit Harness(RestartPolicy policy, bool daemon = false) {
    ProcessPlan d{"d"}, a{"a"}, b{"b"};
    a.restart = b.restart = policy;
    d.restart = RestartPolicy{RestartPolicy::Kind::kOnFailure, 100, 0};
    d.daemon = true;
    std::vector<ProcessPlan> plans{a, b};
    if (daemon) plans.insert(plans.begin(), d);
    supervisor = std::make_unique<Supervisor>(
        plans,
        [this](const ProcessPlan& p) {
          starts.push_back(p.name);
          exits[p.name].reset();
          return std::make_unique<FakeProcess>(&exits[p.name]);
        },
        [this] { return now_ns; }, [this](const std::string& line) { reports.push_back(line); });
    supervisor->start();
  }
  std::map<std::string, std::optional<int>> exits;
  std::vector<std::string> starts, reports;
  std::uint64_t now_ns = 0;
  std::unique_ptr<Supervisor> supervisor;
};

RestartPolicy on_failure(int max, std::uint32_t backoff_ms) {
  return RestartPolicy{RestartPolicy::Kind::kOnFailure, max, backoff_ms};
}

TEST(Supervisor, RestartsAFailedProcessAfterTheBackoffAndCountsIt) {
  Harness h(on_failure(2, 100));
  h.exits["a"] = 137;  // kill -9
  h.supervisor->poll();
  EXPECT_EQ(h.supervisor->status("a").state, ProcessState::kBackingOff);
  h.now_ns = 99'000'000;
  h.supervisor->poll();
  EXPECT_EQ(h.starts.size(), 2u);  // not yet
  h.now_ns = 100'000'000;
  h.supervisor->poll();
  EXPECT_EQ(h.starts.back(), "a");
  EXPECT_EQ(h.supervisor->status("a").restarts, 1);
  EXPECT_EQ(h.supervisor->status("a").state, ProcessState::kRunning);
  EXPECT_EQ(h.supervisor->status("b").restarts, 0);
}

// RouDi aborts when a client it stops is already gone: it comes back, and
// the launch ends when the components have, not when the daemon does.
TEST(Supervisor, ADaemonIsRestartedAndDoesNotKeepTheLaunchAlive) {
  Harness h(RestartPolicy{}, true);
  ASSERT_EQ(h.starts.front(), "d");
  h.exits["d"] = 134;  // SIGABRT
  h.supervisor->poll();
  h.supervisor->poll();
  EXPECT_EQ(h.supervisor->status("d").state, ProcessState::kRunning);
  EXPECT_EQ(h.supervisor->status("d").restarts, 1);
  EXPECT_TRUE(h.supervisor->anything_left());
  h.exits["a"] = 0;
  h.exits["b"] = 0;
  h.supervisor->poll();
  EXPECT_EQ(h.supervisor->status("d").state, ProcessState::kRunning);
  EXPECT_FALSE(h.supervisor->anything_left());  // only the daemon is left
}

TEST(Supervisor, GivesUpAtTheLimit) {
  Harness h(on_failure(1, 0));
  h.exits["a"] = 1;
  h.supervisor->poll();
  h.supervisor->poll();  // restarted
  h.exits["a"] = 1;
  h.supervisor->poll();
  h.supervisor->poll();
  EXPECT_EQ(h.supervisor->status("a").state, ProcessState::kGaveUp);
  EXPECT_EQ(h.supervisor->status("a").restarts, 1);
  EXPECT_EQ(h.starts.size(), 3u);
  EXPECT_NE(h.reports.back().find("restart limit 1 reached"), std::string::npos);
}

TEST(Supervisor, CleanExitAndPolicyNeverAreFinal) {
  Harness h(RestartPolicy{});
  h.exits["a"] = 1;
  h.exits["b"] = 0;
  h.supervisor->poll();
  h.supervisor->poll();
  EXPECT_EQ(h.supervisor->status("a").state, ProcessState::kGaveUp);
  EXPECT_EQ(h.supervisor->status("b").state, ProcessState::kExited);
  EXPECT_EQ(h.starts.size(), 2u);
  EXPECT_FALSE(h.supervisor->anything_left());
}

TEST(Supervisor, ShutdownStopsInReverseOrder) {
  Harness h(on_failure(3, 0));
  h.supervisor->shutdown(std::chrono::milliseconds(10));
  ASSERT_GE(h.reports.size(), 4u);
  EXPECT_EQ(h.reports[2].rfind("stopped b", 0), 0u);
  EXPECT_EQ(h.reports[3].rfind("stopped a", 0), 0u);
  EXPECT_EQ(h.supervisor->status("a").state, ProcessState::kStopped);
  EXPECT_FALSE(h.supervisor->anything_left());
}

TEST(Supervisor, AnExecutableThatCannotStartCountsAsAFailure) {
  ProcessPlan a{"a"};
  a.restart = on_failure(0, 0);
  Supervisor s({a}, [](const ProcessPlan&) -> std::unique_ptr<SupervisedProcess> { throw std::runtime_error("gone"); },
               [] { return std::uint64_t{0}; }, [](const std::string&) {});
  s.start();
  EXPECT_EQ(s.status("a").state, ProcessState::kGaveUp);
  EXPECT_EQ(*s.status("a").last_exit, 127);
}

}  // namespace
}  // namespace mvip::deployment
