// mvip-allocation: WrenchCommand (+ ModeState) -> CoilCurrents (see docs/components/allocation.md).
#include <memory>

#include "mvip/allocation/allocation_node.hpp"
#include "mvip/runtime/component_main.hpp"

int main(int argc, char** argv) {
  mvip::allocation::AllocationStageConfig config;
  double sustain_ms = 50.0;
  return mvip::runtime::component_main(
      argc, argv, "allocation",
      [&](CLI::App& app) {
        app.add_option("--residual-sustain-ms", sustain_ms, "report DEGRADED after the wrench is out of reach this long")
            ->capture_default_str()->check(CLI::NonNegativeNumber);
      },
      [&](const mvip::runtime::NodeContext& ctx) {
        config.residual_sustain_ns = static_cast<std::uint64_t>(sustain_ms * 1e6);
        return std::make_unique<mvip::allocation::AllocationNode>(ctx, config);
      });
}
