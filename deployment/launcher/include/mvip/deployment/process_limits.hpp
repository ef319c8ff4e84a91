// The memory limit (RLIMIT_AS) of a started process, applied from the
// launcher by pid; a refusal comes back as a message that says so and why,
// and the process runs on without it. CPU affinity, SCHED_FIFO priority and
// memory locking are not applied here: the process applies them to its own
// loop threads from MVIP_RT_* (runtime/realtime.hpp), since from here they
// raced the process's thread creation and reached only its main thread.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

#include "mvip/deployment/plan.hpp"

namespace mvip::deployment {

std::vector<std::string> apply_process_limits(pid_t pid, const ProcessPlan& plan);

}  // namespace mvip::deployment
