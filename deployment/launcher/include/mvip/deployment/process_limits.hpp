// CPU affinity, real-time priority and memory limit of a started process,
// applied from the launcher by pid. Each setting that the system refuses
// (no CAP_SYS_NICE, CPU not present, ...) comes back as a message that says
// so and why; the process runs on without it.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

#include "mvip/deployment/plan.hpp"

namespace mvip::deployment {

std::vector<std::string> apply_process_limits(pid_t pid, const ProcessPlan& plan);

}  // namespace mvip::deployment
