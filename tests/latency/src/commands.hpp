// The measurements behind the subcommands of mvip-latency (main.cpp only
// parses and prints).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "latency_report.hpp"
#include "mvip/bus/participant_config.hpp"
#include "ping_link.hpp"

namespace mvip::latency {

struct ToolOptions {
  std::optional<std::string> dds;      // fast | cyclone (else MVIP_DDS, else fast)
  std::optional<std::uint32_t> domain;  // else MVIP_DDS_DOMAIN, else 0
  double duration_s = 10.0;
  std::size_t payload_bytes = kCoilCurrentsPayloadBytes;
  std::vector<std::string> watch;  // NAME=PID of processes whose CPU the loop measurement reports
};

// Throws std::invalid_argument on a payload size other than the CoilCurrents one.
Layer parse_layer(const std::string& text);
bus::ParticipantConfig tool_config(const ToolOptions& options, const std::string& name);

LoopReport measure_loop(const ToolOptions& options);
// Spawns this executable as the echo (always reaped), pings it, stops it.
PingReport measure_pingpong(const ToolOptions& options, Layer layer);
// The echo side; returns the process exit code.
int serve_echo(const ToolOptions& options, Layer layer);

}  // namespace mvip::latency
