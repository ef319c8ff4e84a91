#include "process_run.hpp"

#include <spdlog/spdlog.h>


#include "mvip/core/platform_config_loader.hpp"
#include "mvip/runtime/realtime.hpp"

namespace mvip::runtime {
namespace {

std::chrono::nanoseconds seconds(double s) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(s));
}

// The process takes the supervision priority on its main thread, which does
// the nodes' housekeeping (monitor samples, HealthStatus, health's FDIR and
// mode manager), before it creates its participant, so that the
// middleware's threads, which deliver every loop sample and every input of
// FDIR, inherit it: a busy program at normal priority beside the flight
// software can then delay neither a loop hop nor FDIR's evidence
// (docs/deployment.md, "Real-time settings").
int run(const CommonOptions& common, double run_for_s, const std::vector<const ComponentRegistration*>& hosted) {
  apply_log_level(common.log_level);
  const auto realtime = start_process_realtime(common.name);
  start_supervision_realtime(common.name, realtime);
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
  run_nodes(nodes, std::chrono::milliseconds(10), seconds(run_for_s));
  nodes.clear();  // every node's endpoints go before the participant
  bool failed = false;
  for (const auto* r : hosted) failed |= r->run_failed && r->run_failed();
  return failed ? 1 : 0;
}

}  // namespace

int run_process(const CommonOptions& common, double run_for_s, const std::vector<const ComponentRegistration*>& hosted) {
  try {
    return run(common, run_for_s, hosted);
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
