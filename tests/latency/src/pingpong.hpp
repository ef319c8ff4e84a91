// The two loops of a ping-pong over any PingLink (DDS-free: unit-tested with
// an in-memory link).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>

#include "latency_samples.hpp"
#include "ping_link.hpp"

namespace mvip::latency {

struct PingerConfig {
  std::chrono::nanoseconds duration{std::chrono::seconds(1)};
  // One ping per loop period, like the loop's traffic (not back-to-back).
  std::chrono::nanoseconds period{500'000};
  std::chrono::nanoseconds reply_timeout{5'000'000};  // ten periods: then the ping is lost
  std::uint64_t warmup_pings = 100;                   // first pings not recorded
  std::chrono::milliseconds peer_timeout{10'000};
};

struct PingResult {
  LatencySamples round_trips;  // ns
  std::uint64_t sent = 0;      // recorded pings (after warm-up)
  std::uint64_t lost = 0;      // no pong within reply_timeout
  std::uint64_t stale = 0;     // pongs of earlier pings, skipped
};

// Throws std::runtime_error when the peer does not appear within peer_timeout.
PingResult run_pinger(PingLink& link, const PingerConfig& config);

// Echoes every ping until `stop()` is true or `max_duration` passed; returns
// the number echoed. Throws std::runtime_error when no pinger appears in time.
std::uint64_t run_echo(PingLink& link, std::chrono::nanoseconds max_duration, const std::function<bool()>& stop,
                       std::chrono::milliseconds peer_timeout = std::chrono::milliseconds(10'000));

}  // namespace mvip::latency
