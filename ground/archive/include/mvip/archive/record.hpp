// One archived sample and the decoded columns stored next to its CDR so that
// plain SQL can select by mode, command or stage (docs/archive.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mvip/bus/messages.hpp"

namespace mvip::archive {

inline constexpr int kSchemaVersion = 1;

struct Columns {
  std::optional<std::int64_t> stamp_ns;    // the message's own stamp_ns
  std::optional<std::string> mode;         // mode, else current_mode, else requested_mode
  std::optional<std::int64_t> command_id;  // command_id, else active_command_id
  std::optional<std::string> stage;        // CommandAck.stage
  std::optional<std::string> component;    // HealthStatus.component_name, Event.source
  std::optional<std::int64_t> code;        // Event.code
  std::optional<std::string> severity;     // Event.severity
};

struct Record {
  std::int64_t topic_id = 0;
  std::int64_t receive_ns = 0;  // CLOCK_REALTIME when the recorder took it
  std::int64_t source_ns = 0;   // the writer's DDS source timestamp
  std::int64_t seq = 0;         // 1, 2, ... per topic in arrival order
  std::vector<std::uint8_t> cdr;
  Columns columns;
};

// uint64 values are stored as the int64 with the same bits (SQLite integers
// are signed): command id 2^64-1 reads back as -1 in SQL.
inline std::int64_t as_int64(std::uint64_t v) { return static_cast<std::int64_t>(v); }

// Which decoded columns a message fills, found by field name, so no message
// type needs code of its own here.
template <class T>
Columns columns_of(const T& m) {
  Columns c;
  if constexpr (requires { m.stamp_ns; }) c.stamp_ns = as_int64(m.stamp_ns);
  if constexpr (requires { m.mode; }) c.mode = msg::to_string(m.mode);
  else if constexpr (requires { m.current_mode; }) c.mode = msg::to_string(m.current_mode);
  else if constexpr (requires { m.requested_mode; }) c.mode = msg::to_string(m.requested_mode);
  if constexpr (requires { m.command_id; }) c.command_id = as_int64(m.command_id);
  else if constexpr (requires { m.active_command_id; }) c.command_id = as_int64(m.active_command_id);
  if constexpr (requires { m.stage; }) c.stage = msg::to_string(m.stage);
  if constexpr (requires { m.component_name; }) c.component = m.component_name;
  else if constexpr (requires { m.source; }) c.component = m.source;
  if constexpr (requires { m.code; }) c.code = static_cast<std::int64_t>(m.code);
  if constexpr (requires { m.severity; }) c.severity = msg::to_string(m.severity);
  return c;
}

}  // namespace mvip::archive
