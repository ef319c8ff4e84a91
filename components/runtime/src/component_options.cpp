#include "mvip/runtime/component_options.hpp"

#include <spdlog/spdlog.h>

#include <stdexcept>

namespace mvip::runtime {

void add_common_options(CLI::App& app, CommonOptions& o, const std::string& default_name) {
  o.name = default_name;
  o.platform_file = MVIP_DEFAULT_PLATFORM_FILE;
  app.add_option("--dds", o.dds, "DDS stack: fast or cyclone (default: $MVIP_DDS, else fast)");
  app.add_option("--domain", o.domain, "DDS domain id (default: $MVIP_DDS_DOMAIN, else 0)")
      ->check(CLI::Range(0, 232));
  app.add_option("--name", o.name, "instance name on the bus")->capture_default_str();
  app.add_option("--platform", o.platform_file, "platform parameters (YAML)")->capture_default_str();
  app.add_option("--log-level", o.log_level, "trace, debug, info, warn, error or off")->capture_default_str();
}

bus::ParticipantConfig participant_config(const CommonOptions& o) {
  auto config = bus::default_participant_config(o.name, o.dds);
  if (o.domain) config.domain_id = *o.domain;
  return config;
}

void apply_log_level(const std::string& level) {
  const auto l = spdlog::level::from_str(level);
  if (l == spdlog::level::off && level != "off") {
    throw std::invalid_argument("unknown log level '" + level + "': use trace, debug, info, warn, error or off");
  }
  spdlog::set_level(l);
}

}  // namespace mvip::runtime
