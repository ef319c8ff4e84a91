// The whole main() of a one-component process, so that each component's
// main.cpp only declares its own options and its node factory:
//
//   int main(int argc, char** argv) {
//     SensingOptions opts;
//     return mvip::runtime::component_main(argc, argv, "sensing",
//         [&](CLI::App& app) { opts.add_to(app); },
//         [&](const NodeContext& ctx) { return std::make_unique<SensingNode>(ctx, opts); });
//   }
//
// Exit codes: 0 clean stop, 2 bad options or configuration, 3 the network
// configuration is not confined (refused), 4 real-time settings required
// and refused (realtime.hpp), 1 anything else.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

#include "mvip/runtime/node.hpp"

namespace mvip::runtime {

int component_main(int argc, char** argv, const std::string& component,
                   const std::function<void(CLI::App&)>& add_options, const NodeFactory& factory);

}  // namespace mvip::runtime
