// Which DDS stack a process uses and how its participant is confined to the
// network. Chosen at run time (--dds flag, MVIP_DDS), never by editing code.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace mvip::bus {

class BusError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Raised instead of creating a participant that could announce itself
// outside the configured interfaces (the project's hard network rule).
class ConfinementError : public BusError {
 public:
  using BusError::BusError;
};

enum class Stack { kFastDds, kCyclone };

// "fast" / "fastdds" / "cyclone" / "cyclonedds" (case-sensitive). Throws
// BusError naming the valid values on anything else.
Stack parse_stack(std::string_view text);
const char* to_string(Stack stack);

struct ParticipantConfig {
  Stack stack = Stack::kFastDds;
  std::uint32_t domain_id = 0;
  std::string name;                     // participant name, e.g. "control"
  std::vector<std::string> partitions;  // DDS partitions for every endpoint
  std::string fastdds_profile_file;     // Fast DDS XML with the confined transport
  std::string fastdds_profile_name;     // participant profile inside that file
  std::string cyclone_uri;              // value for CYCLONEDDS_URI (file://... or inline XML)
  // DDS Security (docs/security.md): on unless explicitly off. The
  // participant's files are found in security_dir by its name and stack
  // (security.hpp) and checked before the participant is created.
  bool security = true;
  std::string security_dir;
};

// The shipped default for `name`: stack from `cli_stack` if given, else the
// MVIP_DDS environment variable, else Fast DDS; domain from MVIP_DDS_DOMAIN
// (default 0); Fast DDS profile from MVIP_FASTDDS_PROFILE, Cyclone config from
// CYCLONEDDS_URI, each falling back to the loopback files in deployment/dds;
// DDS Security on with the files in MVIP_SECURITY_DIR, off only when
// MVIP_SECURITY=off (the explicit opt-out, docs/security.md).
// Throws BusError on a malformed value.
ParticipantConfig default_participant_config(std::string name,
                                             std::optional<std::string_view> cli_stack = std::nullopt);

}  // namespace mvip::bus
