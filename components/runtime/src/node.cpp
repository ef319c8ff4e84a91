#include "mvip/runtime/node.hpp"

#include <cmath>

#include "mvip/runtime/clock.hpp"
#include "mvip/runtime/shutdown.hpp"

namespace mvip::runtime {

std::uint64_t loop_period_ns(const core::PlatformConfig& platform) {
  return static_cast<std::uint64_t>(std::llround(1e9 / platform.control.loop_rate_hz));
}

void run_nodes(std::vector<std::unique_ptr<Node>>& nodes, std::chrono::nanoseconds period,
               std::chrono::nanoseconds max_duration) {
  install_shutdown_handlers();
  const std::uint64_t start = monotonic_ns();
  const auto limit = static_cast<std::uint64_t>(max_duration.count());
  while (!shutdown_requested()) {
    const std::uint64_t now = monotonic_ns();
    if (limit > 0 && now - start >= limit) break;
    for (auto& n : nodes) n->housekeeping(now);
    wait_for_shutdown(period);
  }
  const std::uint64_t now = monotonic_ns();
  for (auto it = nodes.rbegin(); it != nodes.rend(); ++it) (*it)->stop(now);
}

}  // namespace mvip::runtime
