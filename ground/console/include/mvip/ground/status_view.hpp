// The console's text screens and records, DDS-free: each takes plain
// messages (or a ConsoleState) and the console's clock, and returns text, so
// the same list of acks prints the same way whether it came from the bus or
// from the archive.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mvip/bus/messages.hpp"
#include "mvip/ground/console_state.hpp"

namespace mvip::ground {

// "0xFB  1:ok 2:ok 3:FAIL 4:ok 5:ok 6:ok 7:ok 8:ok" (bit i-1 = coil i healthy).
std::string format_coil_mask(std::uint8_t mask);

// One stage of a command the console sent: "+0.012 s ACCEPTED (mode LOCKED)",
// with ": <reason>" when the ack carries one.
std::string format_stage_line(const msg::CommandAck& ack, double since_sent_s);

// The command history: one line per ack, sorted by stamp (then command id),
// under a header; "no commands" when empty.
std::string format_history(std::vector<msg::CommandAck> acks);

// The `status` screen: mode, every component's health (heartbeat age from
// `now_ns`, console clock), the coil mask, the last acks.
std::string format_status(const ConsoleState& state, std::uint64_t now_ns);
nlohmann::json status_json(const ConsoleState& state, std::uint64_t now_ns);

}  // namespace mvip::ground
