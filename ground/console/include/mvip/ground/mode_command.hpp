// What an operator's mode command is made of before it goes on the bus: the
// mode from its name, a command id no other console (or earlier run) uses,
// and how long to follow its acks. DDS-free.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "mvip/bus/messages.hpp"

namespace mvip::ground {

// "levitate" | "isolate" | "calibrate" | "lock" (case-insensitive) -> Mode;
// throws std::invalid_argument naming the valid names on anything else.
msg::Mode parse_mode_name(const std::string& name);

// The command's name as operations.md spells it: "LEVITATE", ..., "LOCK"
// (not the mode LOCKED it requests); other modes by their mode name.
std::string command_name(msg::Mode mode);

// The name of what an ack is about: "ACK_FAULT" for an acknowledgement,
// else command_name(requested_mode).
std::string command_name(const msg::CommandAck& ack);

// "levitate, isolate, calibrate, lock": for help texts and error messages.
std::string valid_mode_names();

// The next command id of this process: increasing (the mode manager drops
// an id not above its issuer's last, docs/operations.md "Command intake"),
// increasing across the runs of one computer too (it follows the wall
// clock), unique across processes (the low 16 bits are the process's own).
// Never 0. Thread-safe; a forked child gets ids of its own.
std::uint64_t make_command_id();

// The pure part of make_command_id: the wall clock's milliseconds in the
// high 48 bits and the process's `tag` in the low 16, above `previous` (an
// earlier id of the same tag): the millisecond part goes one past the
// previous one's when the clock has not moved on (or went back).
std::uint64_t next_command_id(std::uint64_t previous, std::uint64_t wall_ms, std::uint16_t tag);

// How long the console follows a command's acks: its goal timeout (or health's
// default for the mode when 0) plus a margin for the last ack to travel.
std::chrono::milliseconds default_ack_wait(msg::Mode mode, double goal_timeout_s);

}  // namespace mvip::ground
