// What the launcher's process tests share: a temporary directory that goes
// away with the test, mvip-launch started as a child (optionally through a
// command prefix such as `ip netns exec NAME`), its status.json read back,
// tools run to completion with a bound, and the checks that a pid and its
// process group are gone. Every wait is bounded.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mvip/runtime/child_process.hpp"

namespace mvip::deployment::testing {

using Env = std::vector<std::pair<std::string, std::string>>;

class TempDir {
 public:
  explicit TempDir(const std::string& tag);  // /tmp/mvip-<tag>-<pid>.XXXXXX
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string write(const std::string& name, const std::string& text) const;  // returns the file's path

 private:
  std::string path_;
};

std::string build_executable(const std::string& name);  // mvip-launch, mvip-ground, ... in this build

struct LaunchSpec {
  std::string descriptor;
  std::string run_dir;
  std::vector<std::string> args;    // e.g. --computer obc-a, --domain 52, --run-for 60
  std::vector<std::string> prefix;  // e.g. {"/usr/sbin/ip", "netns", "exec", "ns"}
  Env env;
};

class Launch {
 public:
  explicit Launch(LaunchSpec spec);  // output (with every process's prefixed log) in RUN_DIR/launcher.log
  runtime::ChildProcess& process() { return *child_; }
  pid_t pid() const { return child_->pid(); }
  // RUN_DIR/status.json, or null while the launcher has not written it.
  nlohmann::json status() const;
  // The entry of process `name` in status.json once `ready` holds for it; empty on timeout.
  std::optional<nlohmann::json> wait_for(const std::string& name, const std::function<bool(const nlohmann::json&)>& ready,
                                         std::chrono::milliseconds timeout) const;
  std::string output() const;  // launcher.log so far
  std::string log_of(const std::string& process) const;  // RUN_DIR/<process>.log

 private:
  LaunchSpec spec_;
  std::unique_ptr<runtime::ChildProcess> child_;
};

struct ToolResult {
  std::optional<int> exit;  // empty: still running at the bound (then killed)
  std::string output;       // stdout and stderr
};
// Runs argv (with `prefix` in front) to completion, killed after `timeout`.
ToolResult run_tool(std::vector<std::string> argv, std::chrono::milliseconds timeout, const Env& env = {},
                    const std::vector<std::string>& prefix = {});

// DDS Security for a launch the test talks to (docs/security.md): makes
// `dir` with the identities of `descriptor` (on `domain`) and of the test's
// probe ("it_probe", which reads and commands), and points this process's
// environment at it, so that the test's participants and the tools it runs
// (mvip-ground) use it. Pass `--security-dir dir` to every launcher.
void secure_test_run(const std::string& dir, const std::string& descriptor, std::optional<std::uint32_t> domain);

bool pid_gone(pid_t pid);    // no such process (a zombie counts as alive)
bool group_gone(pid_t pgid); // no process left in the group

// Polls `done` every 50 ms until it holds or `timeout` passes.
bool eventually(const std::function<bool()>& done, std::chrono::milliseconds timeout);

}  // namespace mvip::deployment::testing
