#include "mvip/deployment/supervisor.hpp"

#include <stdexcept>

namespace mvip::deployment {

const char* to_string(ProcessState s) {
  switch (s) {
    case ProcessState::kRunning: return "running";
    case ProcessState::kBackingOff: return "restarting";
    case ProcessState::kExited: return "exited";
    case ProcessState::kGaveUp: return "gave-up";
    case ProcessState::kStopped: return "stopped";
  }
  return "?";
}

Supervisor::Supervisor(std::vector<ProcessPlan> plans, ProcessFactory factory, Clock clock, Report report)
    : plans_(std::move(plans)), factory_(std::move(factory)), clock_(std::move(clock)), report_(std::move(report)) {
  processes_.resize(plans_.size());
  restart_at_ns_.resize(plans_.size(), 0);
  for (const auto& p : plans_) status_.push_back(ProcessStatus{p.name});
}

Supervisor::~Supervisor() { shutdown(std::chrono::milliseconds(3000)); }

void Supervisor::start() {
  for (std::size_t i = 0; i < plans_.size(); ++i) launch(i);
}

// A restarted process is told its restart count (MVIP_RESTART_COUNT), which
// runtime::HealthReporter puts into every HealthStatus it sends: the restart
// is visible on the bus, to health and the ground, not only in status.json.
void Supervisor::launch(std::size_t i) {
  try {
    ProcessPlan plan = plans_[i];
    if (status_[i].restarts > 0) plan.env.emplace_back("MVIP_RESTART_COUNT", std::to_string(status_[i].restarts));
    processes_[i] = factory_(plan);
    status_[i].state = ProcessState::kRunning;
    status_[i].pid = processes_[i]->pid();
    report_("started " + plans_[i].name + " (pid " + std::to_string(status_[i].pid) + ")");
  } catch (const std::exception& e) {
    report_("cannot start " + plans_[i].name + ": " + e.what());
    on_exit(i, 127);  // as a shell reports a command it cannot run
  }
}

// A clean exit (0) is final under every policy; a failure is restarted
// after the backoff until the limit, then the process is given up.
void Supervisor::on_exit(std::size_t i, int code) {
  auto& s = status_[i];
  const auto& policy = plans_[i].restart;
  processes_[i].reset();
  s.last_exit = code;
  s.pid = -1;
  const bool failed = code != 0;
  if (!failed || policy.kind == RestartPolicy::Kind::kNever) {
    s.state = failed ? ProcessState::kGaveUp : ProcessState::kExited;
    report_(plans_[i].name + " exited with " + std::to_string(code) + (failed ? " (restart policy: never)" : ""));
    return;
  }
  if (s.restarts >= policy.max_restarts) {
    s.state = ProcessState::kGaveUp;
    report_(plans_[i].name + " exited with " + std::to_string(code) + ": restart limit " +
            std::to_string(policy.max_restarts) + " reached, giving up");
    return;
  }
  s.state = ProcessState::kBackingOff;
  restart_at_ns_[i] = clock_() + std::uint64_t{policy.backoff_ms} * 1'000'000ull;
  report_(plans_[i].name + " exited with " + std::to_string(code) + ": restarting in " +
          std::to_string(policy.backoff_ms) + " ms (restart " + std::to_string(s.restarts + 1) + " of " +
          std::to_string(policy.max_restarts) + ")");
}

void Supervisor::poll() {
  for (std::size_t i = 0; i < plans_.size(); ++i) {
    auto& s = status_[i];
    if (s.state == ProcessState::kRunning && processes_[i]) {
      if (const auto code = processes_[i]->exit_status()) on_exit(i, *code);
    } else if (s.state == ProcessState::kBackingOff && clock_() >= restart_at_ns_[i]) {
      ++s.restarts;
      launch(i);
    }
  }
}

void Supervisor::shutdown(std::chrono::milliseconds grace) {
  for (std::size_t k = plans_.size(); k-- > 0;) {
    if (processes_[k]) {
      const int code = processes_[k]->stop(grace);
      processes_[k].reset();
      status_[k].last_exit = code;
      report_("stopped " + plans_[k].name + " (exit " + std::to_string(code) + ")");
    }
    if (status_[k].state == ProcessState::kRunning || status_[k].state == ProcessState::kBackingOff) {
      status_[k].state = ProcessState::kStopped;
    }
    status_[k].pid = -1;
  }
}

const ProcessStatus& Supervisor::status(const std::string& name) const {
  for (const auto& s : status_) {
    if (s.name == name) return s;
  }
  throw std::invalid_argument("no process '" + name + "' in this launch");
}

// A daemon serves the components: once they have all ended it has nothing
// left to serve, and the launch ends (shutdown() then stops it last).
bool Supervisor::anything_left() const {
  for (std::size_t i = 0; i < status_.size(); ++i) {
    const auto& s = status_[i];
    if (!plans_[i].daemon && (s.state == ProcessState::kRunning || s.state == ProcessState::kBackingOff)) return true;
  }
  return false;
}

}  // namespace mvip::deployment
