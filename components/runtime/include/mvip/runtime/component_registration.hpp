// What a component contributes to a process, independent of how many
// components that process hosts: its name, its own command-line options and
// its node factory. One registration serves both `mvip-<component>` (alone,
// component_main) and `mvip-host` (co-located with others on one
// participant, host_main), so options and defaults are written once.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "mvip/runtime/node.hpp"

namespace mvip::runtime {

struct ComponentRegistration {
  std::string name;                              // "sensing": executable mvip-sensing, subcommand of mvip-host
  std::function<void(CLI::App&)> add_options;    // the component's own options (state owned by the closures)
  NodeFactory factory;
  // Asked after a clean stop: true turns exit 0 into exit 1 (the plant's
  // failed run). Empty: a clean stop is a success.
  std::function<bool()> run_failed;
};

// The whole main() of `mvip-<registration.name>`, so that each component's
// main.cpp only names its registration:
//   int main(int argc, char** argv) { return component_main(argc, argv, sensing::registration()); }
// Exit codes: 0 clean stop (1 when run_failed says so), 2 bad options or
// configuration, 3 the network configuration is not confined (refused), 4
// real-time settings required and refused (realtime.hpp), 1 anything else.
int component_main(int argc, char** argv, const ComponentRegistration& registration);

// The whole main() of a process hosting several components on one
// participant: common options (--dds, --domain, --name, --platform,
// --log-level, --run-for) first, then one subcommand per hosted component
// with its own options, chained on one line:
//   mvip-host --dds fast --domain 5 sensing --velocity-cutoff-hz 200 control allocation
// Nodes are created in command-line order and stopped in reverse. Exit codes
// as component_main; 1 when any hosted component's run failed.
int host_main(int argc, char** argv, const std::vector<ComponentRegistration>& available);

}  // namespace mvip::runtime
