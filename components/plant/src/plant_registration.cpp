#include <memory>

#include "mvip/plant/plant_node.hpp"
#include "mvip/plant/registration.hpp"

namespace mvip::plant {

runtime::ComponentRegistration registration() {
  auto opts = std::make_shared<PlantOptions>();
  auto outcome = std::make_shared<PlantRunOutcome>();
  return {"plant", [opts](CLI::App& app) { opts->add_to(app); },
          [opts, outcome](const runtime::NodeContext& ctx) {
            return std::make_unique<PlantNode>(ctx, *opts, outcome.get());
          },
          [outcome] { return outcome->failed.load(); }};
}

}  // namespace mvip::plant
