#include "mvip/runtime/component_main.hpp"

#include <spdlog/spdlog.h>

#include "mvip/core/platform_config_loader.hpp"
#include "mvip/runtime/component_options.hpp"
#include "mvip/runtime/realtime.hpp"

namespace mvip::runtime {

int component_main(int argc, char** argv, const std::string& component,
                   const std::function<void(CLI::App&)>& add_options, const NodeFactory& factory) {
  CLI::App app{"mvip " + component + " component"};
  CommonOptions common;
  double run_for_s = 0.0;
  add_common_options(app, common, component);
  app.add_option("--run-for", run_for_s, "stop by itself after this many seconds (0: until a signal)")
      ->check(CLI::NonNegativeNumber);
  add_options(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    apply_log_level(common.log_level);
    const auto realtime = start_process_realtime(common.name);
    const auto platform = core::load_platform_config(common.platform_file);
    const auto config = participant_config(common);
    auto participant = bus::create_participant(config);
    spdlog::info("{}: {} on domain {}", common.name, bus::to_string(config.stack), config.domain_id);
    std::vector<std::unique_ptr<Node>> nodes;
    nodes.push_back(factory(NodeContext{*participant, platform, common.name, realtime}));
    run_nodes(nodes, std::chrono::milliseconds(10), std::chrono::duration_cast<std::chrono::nanoseconds>(
                                                        std::chrono::duration<double>(run_for_s)));
    return 0;
  } catch (const RealtimeError& e) {
    spdlog::critical("{}: refusing to start: real-time settings required: {}", component, e.what());
    return 4;
  } catch (const bus::ConfinementError& e) {
    spdlog::critical("{}: refusing to start: {}", component, e.what());
    return 3;
  } catch (const bus::BusError& e) {
    spdlog::error("{}: {}", component, e.what());
    return 2;
  } catch (const core::ConfigError& e) {
    spdlog::error("{}: {}", component, e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}: {}", component, e.what());
    return 1;
  }
}

}  // namespace mvip::runtime
