#include "mvip/health/mode_rules.hpp"

#include <array>

namespace mvip::health {

using msg::Mode;

namespace {
constexpr std::array<Mode, 4> kCommands{Mode::kLevitate, Mode::kIsolate, Mode::kCalibrate, Mode::kLocked};
}  // namespace

bool is_known_mode(std::uint32_t raw) { return raw < msg::enum_count<Mode>(); }

bool is_commandable(Mode requested) {
  for (Mode c : kCommands) {
    if (c == requested) return true;
  }
  return false;
}

bool is_floating(Mode mode) {
  return mode == Mode::kLevitate || mode == Mode::kIsolate || mode == Mode::kCalibrate ||
         mode == Mode::kLocking;
}

bool table_allows(Mode current, Mode requested) {
  if (requested == Mode::kLocked) return is_known_mode(static_cast<std::uint32_t>(current));
  switch (current) {
    case Mode::kLocked: return requested == Mode::kLevitate;
    case Mode::kEmergencyLocked: return false;  // leaves by ACK_FAULT (to LOCKED)
    case Mode::kLevitate: return requested == Mode::kIsolate || requested == Mode::kCalibrate;
    case Mode::kIsolate: return requested == Mode::kLevitate;
    case Mode::kCalibrate:  // leaves by itself when the run ends
    case Mode::kLocking: return false;
  }
  return false;
}

std::string allowed_commands(Mode current) {
  std::string out;
  for (Mode c : kCommands) {
    if (!table_allows(current, c)) continue;
    if (!out.empty()) out += ", ";
    out += command_name(c);
  }
  if (current == Mode::kEmergencyLocked) out += ", ACK_FAULT";
  return out;
}

std::string command_name(Mode requested) {
  return requested == Mode::kLocked ? "LOCK" : msg::to_string(requested);
}

}  // namespace mvip::health
