// Command-line options every component and tool shares, so that `--dds`,
// `--domain` and `--platform` mean the same thing everywhere.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "mvip/bus/participant_config.hpp"

namespace mvip::runtime {

struct CommonOptions {
  std::optional<std::string> dds;  // fast | cyclone (else MVIP_DDS, else fast)
  std::optional<std::uint32_t> domain;
  std::string name;                // participant / instance name
  std::string platform_file;       // platform YAML (deployment/platform/default.yaml)
  std::string log_level = "info";
};

// Adds --dds, --domain, --name, --platform and --log-level to `app`.
void add_common_options(CLI::App& app, CommonOptions& options, const std::string& default_name);

// The participant configuration those options select. Throws bus::BusError
// with a clear message on a bad --dds value or environment variable.
bus::ParticipantConfig participant_config(const CommonOptions& options);

// Applies --log-level to spdlog; throws std::invalid_argument on an unknown level.
void apply_log_level(const std::string& level);

}  // namespace mvip::runtime
