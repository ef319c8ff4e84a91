// The shape every component takes on the bus. A Node owns its readers and
// writers on a Participant it is given and does its periodic work in
// housekeeping(). A loop component (plant, sensing, control, allocation)
// runs its loop on a thread of its own (loop_runner.hpp); the others react
// to data on the middleware's threads (on_data_available).
// It never knows whether its peers live in its own process: a deployment
// may host one node per process or several on one participant.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mvip/bus/participant.hpp"
#include "mvip/core/platform_config.hpp"
#include "mvip/runtime/realtime.hpp"

namespace mvip::runtime {

class Node {
 public:
  virtual ~Node() = default;
  virtual const std::string& name() const = 0;
  // Called by the host at its housekeeping rate (100 Hz) from the main
  // thread: health reports, timeouts, decimated telemetry.
  virtual void housekeeping(std::uint64_t now_ns) = 0;
  // Called once before destruction: publish a last STOPPING health report.
  virtual void stop(std::uint64_t /*now_ns*/) {}
};

// What a node factory is handed.
struct NodeContext {
  bus::Participant& participant;
  const core::PlatformConfig& platform;
  std::string instance_name;
  RealtimeSettings realtime{};  // for the node's loop thread(s), if it has any
};

// The loop period of the platform (1 / control.loop_rate_hz), in ns.
std::uint64_t loop_period_ns(const core::PlatformConfig& platform);

using NodeFactory = std::function<std::unique_ptr<Node>(const NodeContext&)>;

// Runs `nodes` until SIGINT/SIGTERM or `max_duration` (0: unbounded), calling
// housekeeping at `period`. Stops the nodes in reverse order of creation.
void run_nodes(std::vector<std::unique_ptr<Node>>& nodes, std::chrono::nanoseconds period,
               std::chrono::nanoseconds max_duration);

}  // namespace mvip::runtime
