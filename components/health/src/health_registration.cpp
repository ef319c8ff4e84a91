#include <memory>

#include "health_node.hpp"
#include "mvip/health/registration.hpp"

namespace mvip::health {

runtime::ComponentRegistration registration() {
  auto opts = std::make_shared<HealthOptions>();
  return {"health",
          [opts](CLI::App& app) {
            app.add_option("--startup-grace-s", opts->startup_grace_s,
                           "time after start before never-heard components count as lost (plus the heartbeat timeout)")
                ->capture_default_str()->check(CLI::NonNegativeNumber);
            app.add_option("--mode-state-period-s", opts->mode_state_period_s, "ModeState republication period")
                ->capture_default_str()->check(CLI::PositiveNumber);
            // Lock-step simulation: a stalled chain is a slow machine, not a
            // lost component, so tests on a loaded machine widen this bound.
            app.add_option_function<double>(
                   "--loop-silence-ms",
                   [opts](double ms) { opts->fault_monitor.loop_silence_ns = static_cast<std::uint64_t>(ms * 1e6); },
                   "a 100 Hz monitor stream silent this long while floating counts as lost (default 60)")
                ->check(CLI::Range(1.0, 60000.0));
          },
          [opts](const runtime::NodeContext& ctx) { return std::make_unique<HealthNode>(ctx, *opts); },
          {}};
}

}  // namespace mvip::health
