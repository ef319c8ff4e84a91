#include "mvip/bus/participant_config.hpp"

#include <charconv>
#include <cstdlib>
#include <string>

#ifndef MVIP_DDS_CONFIG_DIR
#error "MVIP_DDS_CONFIG_DIR must point at deployment/dds"
#endif

namespace mvip::bus {

namespace {

std::optional<std::string> env(const char* name) {
  const char* v = std::getenv(name);
  if (v == nullptr || *v == '\0') return std::nullopt;
  return std::string(v);
}

std::uint32_t parse_domain(const std::string& text) {
  std::uint32_t value = 0;
  const auto* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  // DDS port mapping (7400 + 250 * domain) leaves room for domains 0..232.
  if (ec != std::errc{} || ptr != end || value > 232) {
    throw BusError("MVIP_DDS_DOMAIN='" + text + "' is not a DDS domain id (0..232)");
  }
  return value;
}

}  // namespace

Stack parse_stack(std::string_view text) {
  if (text == "fast" || text == "fastdds") return Stack::kFastDds;
  if (text == "cyclone" || text == "cyclonedds") return Stack::kCyclone;
  throw BusError("unknown DDS stack '" + std::string(text) + "': valid values are fast, cyclone");
}

const char* to_string(Stack stack) { return stack == Stack::kFastDds ? "fast" : "cyclone"; }

ParticipantConfig default_participant_config(std::string name, std::optional<std::string_view> cli_stack) {
  ParticipantConfig c;
  c.name = std::move(name);
  if (cli_stack) {
    c.stack = parse_stack(*cli_stack);
  } else if (auto e = env("MVIP_DDS")) {
    c.stack = parse_stack(*e);
  }
  if (auto d = env("MVIP_DDS_DOMAIN")) c.domain_id = parse_domain(*d);
  c.fastdds_profile_file = env("MVIP_FASTDDS_PROFILE").value_or(MVIP_DDS_CONFIG_DIR "/fastdds-loopback.xml");
  c.fastdds_profile_name = env("MVIP_FASTDDS_PROFILE_NAME").value_or("mvip_participant");
  c.cyclone_uri = env("CYCLONEDDS_URI").value_or("file://" MVIP_DDS_CONFIG_DIR "/cyclonedds-loopback.xml");
  const std::string security = env("MVIP_SECURITY").value_or("on");
  if (security != "on" && security != "off") {
    throw BusError("MVIP_SECURITY='" + security + "': valid values are on, off");
  }
  c.security = security == "on";
  c.security_dir = env("MVIP_SECURITY_DIR").value_or("");
  return c;
}

}  // namespace mvip::bus
