// Junk ModeCommands for the flood test and the flood benchmark
// (docs/security.md "Command intake under a flood", docs/performance.md):
// a holder of a valid console identity sends commands health must answer
// without changing anything. junk_command(k) is the k-th of a repeating mix:
//   k % 4 == 0: an out-of-range requested_mode (6, 7 or 8)   -> REJECTED
//   k % 4 == 1: an out-of-range kind (2 to 6)                -> REJECTED
//   k % 4 == 2: issued long ago (issued_ns 1)                -> REJECTED (stale)
//   k % 4 == 3: `victim` again, byte for byte (a replay of a console's
//               command), else an out-of-range mode       -> duplicate, no ack
// each from its own junk issuer, ids from kJunkIdBase up (far below a
// console's, which follow the wall clock). Beyond each junk issuer's burst
// the first two kinds are REJECTED for the rate instead. No junk command is
// valid: even one that got past the intake's id check would be rejected.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "mvip/bus/participant.hpp"

namespace mvip::security_test {

inline constexpr std::uint64_t kJunkIdBase = 1'000'000;

msg::ModeCommand junk_command(std::uint64_t k, std::uint64_t now_ns, const msg::ModeCommand* victim);
bool is_junk_id(std::uint64_t id, std::uint64_t count);

struct FloodResult {
  std::uint64_t written = 0;
  std::uint64_t refused = 0;  // write() refused by the writer (reader's keep-all history full, 100 ms)
  double seconds = 0.0;
};

// Writes `count` junk commands as fast as the writer takes them.
FloodResult flood(bus::Writer<msg::ModeCommand>& writer, std::uint64_t count, const msg::ModeCommand* victim);

}  // namespace mvip::security_test
