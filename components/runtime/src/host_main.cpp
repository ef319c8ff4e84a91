#include <spdlog/spdlog.h>

#include "mvip/core/platform_config_loader.hpp"
#include "mvip/runtime/component_main.hpp"
#include "mvip/runtime/component_options.hpp"
#include "mvip/runtime/component_registration.hpp"
#include "mvip/runtime/realtime.hpp"

namespace mvip::runtime {

int component_main(int argc, char** argv, const ComponentRegistration& r) {
  const int rc = component_main(argc, argv, r.name, r.add_options, r.factory);
  return rc == 0 && r.run_failed && r.run_failed() ? 1 : rc;
}

namespace {

// The registrations named on the command line, in the order they were given.
std::vector<const ComponentRegistration*> chosen(const CLI::App& app,
                                                 const std::vector<ComponentRegistration>& available) {
  std::vector<const ComponentRegistration*> out;
  for (const auto* sub : app.get_subcommands()) {
    for (const auto& r : available) {
      if (r.name == sub->get_name()) out.push_back(&r);
    }
  }
  return out;
}

int run_hosted(const CommonOptions& common, double run_for_s, const std::vector<const ComponentRegistration*>& hosted) {
  apply_log_level(common.log_level);
  const auto realtime = start_process_realtime(common.name);
  const auto platform = core::load_platform_config(common.platform_file);
  const auto config = participant_config(common);
  auto participant = bus::create_participant(config);
  std::vector<std::unique_ptr<Node>> nodes;
  std::string names;
  for (const auto* r : hosted) {
    nodes.push_back(r->factory(NodeContext{*participant, platform, r->name, realtime}));
    names += (names.empty() ? "" : " ") + r->name;
  }
  spdlog::info("{}: [{}] on {} domain {}", common.name, names, bus::to_string(config.stack), config.domain_id);
  run_nodes(nodes, std::chrono::milliseconds(10),
            std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(run_for_s)));
  nodes.clear();  // every node's endpoints go before the participant
  bool failed = false;
  for (const auto* r : hosted) failed |= r->run_failed && r->run_failed();
  return failed ? 1 : 0;
}

}  // namespace

int host_main(int argc, char** argv, const std::vector<ComponentRegistration>& available) {
  CLI::App app{"mvip host: several components on one participant"};
  CommonOptions common;
  double run_for_s = 0.0;
  add_common_options(app, common, "host");
  app.add_option("--run-for", run_for_s, "stop by itself after this many seconds (0: until a signal)")
      ->check(CLI::NonNegativeNumber);
  for (const auto& r : available) {
    auto* sub = app.add_subcommand(r.name, "host the " + r.name + " component");
    r.add_options(*sub);
  }
  app.require_subcommand(1, 0);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    return run_hosted(common, run_for_s, chosen(app, available));
  } catch (const RealtimeError& e) {
    spdlog::critical("{}: refusing to start: real-time settings required: {}", common.name, e.what());
    return 4;
  } catch (const bus::ConfinementError& e) {
    spdlog::critical("{}: refusing to start: {}", common.name, e.what());
    return 3;
  } catch (const bus::BusError& e) {
    spdlog::error("{}: {}", common.name, e.what());
    return 2;
  } catch (const core::ConfigError& e) {
    spdlog::error("{}: {}", common.name, e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}: {}", common.name, e.what());
    return 1;
  }
}

}  // namespace mvip::runtime
