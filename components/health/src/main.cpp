// mvip-health: the mode manager and FDIR on the bus (see docs/components/health.md).
#include <memory>

#include "health_node.hpp"
#include "mvip/runtime/component_main.hpp"

int main(int argc, char** argv) {
  mvip::health::HealthOptions opts;
  return mvip::runtime::component_main(
      argc, argv, "health",
      [&](CLI::App& app) {
        app.add_option("--startup-grace-s", opts.startup_grace_s,
                       "time after start before never-heard components count as lost (plus the heartbeat timeout)")
            ->capture_default_str()->check(CLI::NonNegativeNumber);
        app.add_option("--mode-state-period-s", opts.mode_state_period_s, "ModeState republication period")
            ->capture_default_str()->check(CLI::PositiveNumber);
      },
      [&](const mvip::runtime::NodeContext& ctx) { return std::make_unique<mvip::health::HealthNode>(ctx, opts); });
}
