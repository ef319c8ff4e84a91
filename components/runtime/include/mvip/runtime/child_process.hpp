// A child process that the project starts (integration tests, the launcher):
// its own argv and extra environment, stdout and stderr appended to a log
// file, in a process group of its own, and killed by the kernel if the
// process that started it dies (PR_SET_PDEATHSIG), so that no test or
// launcher can leave a component running behind it. Destruction stops it
// (SIGTERM, a bounded wait, then SIGKILL) and reaps it.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mvip::runtime {

struct ChildSpec {
  std::vector<std::string> argv;                            // argv[0]: a path to the executable
  std::vector<std::pair<std::string, std::string>> env;     // added to (or replacing in) the parent's
  std::string log_path;                                     // empty: inherit stdout/stderr
};

class ChildProcess {
 public:
  // Throws std::runtime_error naming argv[0] when it cannot be started
  // (missing or not executable, fork failure, log file not writable).
  explicit ChildProcess(ChildSpec spec);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  const ChildSpec& spec() const { return spec_; }
  bool running();
  // Exit code, or 128 + signal number when killed; empty while running.
  std::optional<int> exit_status();
  void send_signal(int signal);  // to the child's whole process group
  std::optional<int> wait_for_exit(std::chrono::milliseconds timeout);
  // SIGTERM, up to `grace` for it to stop, then SIGKILL; the exit status.
  int stop(std::chrono::milliseconds grace = std::chrono::milliseconds(3000));

 private:
  void reap(bool block);
  ChildSpec spec_;
  pid_t pid_ = -1;
  std::optional<int> status_;
};

// The executable `name` next to the running one's directory tree: looks in
// `build_dir` (recursively one component level: build_dir/<dir>/<dir>/name)
// so tests and tools find mvip-plant etc. without installing. Throws
// std::runtime_error naming `name` when not found.
std::string find_executable(const std::string& build_dir, const std::string& name);

}  // namespace mvip::runtime
