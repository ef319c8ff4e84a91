// Who may do what on the bus: the one source of the DDS Security
// permissions and governance (deployment/pki generates both from this table;
// docs/security.md is the human version). Each topic of topics.hpp has the
// roles that may write it and the protection its samples get on the wire.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mvip/bus/topics.hpp"

namespace mvip::bus {

// An identity's role. A process hosting several components holds the union
// of their roles. kRecorder reads everything and writes nothing (the
// recorder, test probes); kReplay writes everything, but only on the replay
// domain its permissions name.
enum class Role { kPlant, kSensing, kControl, kAllocation, kHealth, kCalibration, kGround, kRecorder, kReplay };

// How a topic's samples travel (governance data_protection_kind):
// the command path is encrypted; the loop topics NONE (docs/security.md:
// Fast DDS 2.9 failed to decode SIGN payloads across processes).
enum class Protection { kNone, kSign, kEncrypt };

struct TopicAccess {
  TopicSpec topic;
  std::vector<Role> writers;  // every authenticated role may read
  Protection protection;
};

// Every topic of topics.hpp, the monitor topics included.
const std::vector<TopicAccess>& access_table();

// "plant", "sensing", "control", "allocation", "health", "calibration",
// "ground", "recorder", "replay"; nullopt otherwise.
std::optional<Role> parse_role(std::string_view name);
const char* to_string(Role role);
const char* to_string(Protection protection);

// The topics `roles` may write (sorted by name, no duplicates).
std::vector<std::string> topics_written_by(std::span<const Role> roles);

}  // namespace mvip::bus
