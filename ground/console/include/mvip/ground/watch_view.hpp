// One frame of `mvip-ground watch`: the latest PlatformTelemetry (pose in
// um / urad, velocities, the eight currents, power, mode, loop statistics),
// the recent events and the limit flags, each flagged row marked at its end
// ("<< WARN", "<< ALARM"). Plain text; the caller adds the ANSI redraw.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "mvip/ground/console_state.hpp"
#include "mvip/ground/telemetry_limits.hpp"

namespace mvip::ground {

inline constexpr std::size_t kWatchEvents = 6;  // events shown under the telemetry

std::string format_watch_frame(const ConsoleState& state, const TelemetryLimits& limits, std::uint64_t now_ns);

// "\x1b[H\x1b[2J": cursor home, clear screen, before each live frame.
inline constexpr const char* kAnsiClear = "\x1b[H\x1b[2J";

}  // namespace mvip::ground
