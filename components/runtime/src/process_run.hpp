// What component_main and host_main share once their options are parsed:
// real-time set-up, the participant, the nodes, the housekeeping loop, and
// one mapping from what went wrong to an exit code.
#pragma once

#include <vector>

#include "mvip/runtime/component_options.hpp"
#include "mvip/runtime/component_registration.hpp"

namespace mvip::runtime {

// Runs `hosted` on one participant until a signal or `run_for_s` (0: no
// limit); returns the process's exit code (component_registration.hpp).
int run_process(const CommonOptions& common, double run_for_s, const std::vector<const ComponentRegistration*>& hosted);

}  // namespace mvip::runtime
