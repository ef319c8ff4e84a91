#include <memory>

#include "mvip/allocation/allocation_node.hpp"
#include "mvip/allocation/registration.hpp"

namespace mvip::allocation {

runtime::ComponentRegistration registration() {
  struct Options {
    AllocationStageConfig config;
    double sustain_ms = 50.0;
  };
  auto opts = std::make_shared<Options>();
  return {"allocation",
          [opts](CLI::App& app) {
            app.add_option("--residual-sustain-ms", opts->sustain_ms,
                           "report DEGRADED after the wrench is out of reach this long")
                ->capture_default_str()->check(CLI::NonNegativeNumber);
          },
          [opts](const runtime::NodeContext& ctx) {
            opts->config.residual_sustain_ns = static_cast<std::uint64_t>(opts->sustain_ms * 1e6);
            return std::make_unique<AllocationNode>(ctx, opts->config);
          },
          {}};
}

}  // namespace mvip::allocation
