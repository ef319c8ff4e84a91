#include "mvip/deployment/process_limits.hpp"

#include <sys/resource.h>

#include <cerrno>
#include <cstring>

namespace mvip::deployment {

std::vector<std::string> apply_process_limits(pid_t pid, const ProcessPlan& p) {
  std::vector<std::string> problems;
  if (p.memory_limit_mb) {
    const rlim_t bytes = static_cast<rlim_t>(*p.memory_limit_mb) * 1024 * 1024;
    const rlimit limit{bytes, bytes};
    if (::prlimit(pid, RLIMIT_AS, &limit, nullptr) != 0) {
      problems.push_back(p.name + ": cannot apply memory limit " + std::to_string(*p.memory_limit_mb) + " MiB (" +
                         std::strerror(errno) + "); running without it");
    }
  }
  return problems;
}

}  // namespace mvip::deployment
