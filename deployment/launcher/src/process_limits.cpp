#include "mvip/deployment/process_limits.hpp"

#include <sched.h>
#include <sys/resource.h>

#include <cerrno>
#include <cstring>

namespace mvip::deployment {
namespace {

std::string refused(const ProcessPlan& p, const std::string& what, int err) {
  return p.name + ": cannot apply " + what + " (" + std::strerror(err) + "); running without it";
}

}  // namespace

// Applied just after fork, before the component creates its threads (DDS
// and loop threads inherit the main thread's affinity and policy).
std::vector<std::string> apply_process_limits(pid_t pid, const ProcessPlan& p) {
  std::vector<std::string> problems;
  if (!p.cpus.empty()) {
    cpu_set_t set;
    CPU_ZERO(&set);
    std::string list;
    for (int c : p.cpus) {
      CPU_SET(c, &set);
      list += (list.empty() ? "" : ",") + std::to_string(c);
    }
    if (::sched_setaffinity(pid, sizeof(set), &set) != 0) problems.push_back(refused(p, "CPU affinity " + list, errno));
  }
  if (p.priority) {
    sched_param param{};
    param.sched_priority = *p.priority;
    if (::sched_setscheduler(pid, SCHED_FIFO, &param) != 0) {
      problems.push_back(refused(p, "SCHED_FIFO priority " + std::to_string(*p.priority), errno));
    }
  }
  if (p.memory_limit_mb) {
    const rlim_t bytes = static_cast<rlim_t>(*p.memory_limit_mb) * 1024 * 1024;
    const rlimit limit{bytes, bytes};
    if (::prlimit(pid, RLIMIT_AS, &limit, nullptr) != 0) {
      problems.push_back(refused(p, "memory limit " + std::to_string(*p.memory_limit_mb) + " MiB", errno));
    }
  }
  return problems;
}

}  // namespace mvip::deployment
