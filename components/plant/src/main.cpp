// mvip-plant: the simulated platform (see docs/components/plant.md).
#include <memory>

#include "mvip/plant/plant_node.hpp"
#include "mvip/runtime/component_main.hpp"

int main(int argc, char** argv) {
  mvip::plant::PlantOptions opts;
  mvip::plant::PlantRunOutcome outcome;
  const int rc = mvip::runtime::component_main(
      argc, argv, "plant", [&](CLI::App& app) { opts.add_to(app); },
      [&](const mvip::runtime::NodeContext& ctx) { return std::make_unique<mvip::plant::PlantNode>(ctx, opts, &outcome); });
  return rc == 0 && outcome.failed ? 1 : rc;
}
