// Keeps a launch plan's processes running: starts them in order, restarts a
// failed one per its policy (never / on-failure with a limit and a backoff),
// counts restarts, and stops everything in reverse order with a bounded
// wait. DDS-free; the clock and the way a process is started are injected,
// so the tests drive it with fake processes and a fake clock.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mvip/deployment/plan.hpp"

namespace mvip::deployment {

class SupervisedProcess {
 public:
  virtual ~SupervisedProcess() = default;
  virtual int pid() const = 0;
  virtual std::optional<int> exit_status() = 0;          // empty while running
  virtual int stop(std::chrono::milliseconds grace) = 0;  // SIGTERM, wait, SIGKILL; exit status
};

// Starts a process for `plan`; throws std::runtime_error when it cannot.
using ProcessFactory = std::function<std::unique_ptr<SupervisedProcess>(const ProcessPlan&)>;
using Clock = std::function<std::uint64_t()>;               // monotonic ns
using Report = std::function<void(const std::string&)>;    // one line for the operator

enum class ProcessState { kRunning, kBackingOff, kExited, kGaveUp, kStopped };
const char* to_string(ProcessState state);

struct ProcessStatus {
  std::string name;
  ProcessState state = ProcessState::kRunning;
  int restarts = 0;
  std::optional<int> last_exit;
  int pid = -1;
};

class Supervisor {
 public:
  Supervisor(std::vector<ProcessPlan> plans, ProcessFactory factory, Clock clock, Report report);
  ~Supervisor();

  void start();  // every process, in plan order
  void poll();   // notice exits, restart those whose backoff elapsed
  // Reverse order, each given `grace` after SIGTERM before SIGKILL.
  void shutdown(std::chrono::milliseconds grace);

  const std::vector<ProcessStatus>& status() const { return status_; }
  const ProcessStatus& status(const std::string& name) const;  // throws std::invalid_argument
  bool anything_left() const;  // a component (not a daemon) running or due for a restart

 private:
  void launch(std::size_t i);
  void on_exit(std::size_t i, int code);

  std::vector<ProcessPlan> plans_;
  ProcessFactory factory_;
  Clock clock_;
  Report report_;
  std::vector<std::unique_ptr<SupervisedProcess>> processes_;
  std::vector<ProcessStatus> status_;
  std::vector<std::uint64_t> restart_at_ns_;
};

}  // namespace mvip::deployment
