// The static mode x command table of docs/operations.md ("Modes"). The
// ModeManager adds the dynamic preconditions (settled, fault cleared,
// controllable, busy) on top; this file is the part a table test can check
// cell by cell.
#pragma once

#include <cstdint>
#include <string>

#include "mvip/bus/messages.hpp"

namespace mvip::health {

// True for the values a wire enum may take (the IDL has six modes).
bool is_known_mode(std::uint32_t raw);

// The ground may request LEVITATE, ISOLATE, CALIBRATE or LOCKED (the LOCK
// command). LOCKING and EMERGENCY_LOCKED are entered by the mode manager only.
bool is_commandable(msg::Mode requested);

// Modes in which the coils carry the floater (clamps open).
bool is_floating(msg::Mode mode);

// Whether `current` accepts a command for `requested`, before the dynamic
// preconditions. LOCK is accepted in every mode; EMERGENCY_LOCKED accepts no
// other mode command (the operator's ACK_FAULT, not a mode, leaves it).
bool table_allows(msg::Mode current, msg::Mode requested);

// "LEVITATE, LOCK": the commands `current` accepts, for rejection reasons
// ("LOCK, ACK_FAULT" in EMERGENCY_LOCKED).
std::string allowed_commands(msg::Mode current);

// The operator's name of a command: "LOCK" for kLocked, else the mode name.
std::string command_name(msg::Mode requested);

}  // namespace mvip::health
