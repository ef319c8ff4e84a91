#include "mvip/ground/mode_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <mutex>
#include <stdexcept>
#include <utility>

#include "mvip/health/mode_manager_config.hpp"

namespace mvip::ground {
namespace {

// The names an operator types; LOCKING and EMERGENCY_LOCKED are entered by
// the mode manager only, so they have no name here.
constexpr std::array<std::pair<const char*, msg::Mode>, 4> kModeNames{{
    {"levitate", msg::Mode::kLevitate},
    {"isolate", msg::Mode::kIsolate},
    {"calibrate", msg::Mode::kCalibrate},
    {"lock", msg::Mode::kLocked},
}};

// Margin past the goal timeout: health fails a command at its first
// housekeeping step after the deadline, then the ack has to cross the bus.
constexpr std::chrono::milliseconds kAckMargin{5000};

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

std::uint64_t wall_clock_ns() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

}  // namespace

msg::Mode parse_mode_name(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const auto& [text, mode] : kModeNames) {
    if (lower == text) return mode;
  }
  throw std::invalid_argument("unknown mode '" + name + "': valid modes are " + valid_mode_names());
}

std::string command_name(msg::Mode mode) {
  for (const auto& [text, m] : kModeNames) {
    if (m != mode) continue;
    std::string upper = text;
    std::transform(upper.begin(), upper.end(), upper.begin(), [](unsigned char c) { return std::toupper(c); });
    return upper;
  }
  return msg::to_string(mode);
}

std::string command_name(const msg::CommandAck& ack) {
  return ack.kind == msg::CommandKind::kAckFault ? "ACK_FAULT" : command_name(ack.requested_mode);
}

std::string valid_mode_names() {
  std::string names;
  for (const auto& [text, mode] : kModeNames) names += (names.empty() ? "" : ", ") + std::string(text);
  return names;
}

std::uint64_t next_command_id(std::uint64_t previous, std::uint64_t wall_ms, std::uint16_t tag) {
  const std::uint64_t previous_ms = previous >> 16;
  const std::uint64_t floor_ms = previous == 0 ? 1 : previous_ms + 1;
  const std::uint64_t ms = std::max<std::uint64_t>(wall_ms & 0xFFFF'FFFF'FFFFull, floor_ms);
  return ms << 16 | tag;
}

std::uint64_t make_command_id() {
  // The tag is drawn again whenever the pid changes, so a forked child
  // (same memory, same last id) does not repeat its parent's ids.
  static std::mutex mutex;
  static pid_t owner = 0;
  static std::uint16_t tag = 0;
  static std::uint64_t last = 0;
  std::lock_guard lock(mutex);
  const pid_t pid = ::getpid();
  if (pid != owner) {
    owner = pid;
    tag = static_cast<std::uint16_t>(splitmix64(wall_clock_ns() ^ splitmix64(static_cast<std::uint64_t>(pid))));
    last = 0;
  }
  last = next_command_id(last, wall_clock_ns() / 1'000'000, tag);
  return last;
}

std::chrono::milliseconds default_ack_wait(msg::Mode mode, double goal_timeout_s) {
  const health::ModeTimeouts defaults{};
  double goal_s = goal_timeout_s;
  if (goal_s <= 0.0) {
    switch (mode) {
      case msg::Mode::kLevitate: goal_s = defaults.levitate_s; break;
      case msg::Mode::kIsolate: goal_s = defaults.isolate_s; break;
      case msg::Mode::kCalibrate: goal_s = defaults.calibrate_s; break;
      default: goal_s = defaults.lock_s; break;
    }
  }
  return std::chrono::milliseconds(static_cast<std::int64_t>(goal_s * 1000.0)) + kAckMargin;
}

}  // namespace mvip::ground
