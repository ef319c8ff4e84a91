#include "pingpong.hpp"

#include <stdexcept>
#include <thread>

#include "mvip/runtime/clock.hpp"

namespace mvip::latency {

namespace {

using runtime::monotonic_ns;

void sleep_until_ns(std::uint64_t t) {
  const std::uint64_t now = monotonic_ns();
  if (t > now) std::this_thread::sleep_for(std::chrono::nanoseconds(t - now));
}

// Waits for the pong of `ping`; its round trip in ns, or 0 when lost.
std::uint64_t await_pong(PingLink& link, const Ping& ping, std::uint64_t timeout_ns, PingResult& r) {
  const std::uint64_t deadline = ping.stamp_ns + timeout_ns;
  for (std::uint64_t now = monotonic_ns(); now < deadline; now = monotonic_ns()) {
    const auto pong = link.receive(std::chrono::nanoseconds(deadline - now));
    if (!pong) break;
    const std::uint64_t arrival = monotonic_ns();
    if (pong->seq == ping.seq && pong->stamp_ns == ping.stamp_ns) return std::max<std::uint64_t>(arrival - ping.stamp_ns, 1);
    ++r.stale;
  }
  return 0;
}

}  // namespace

PingResult run_pinger(PingLink& link, const PingerConfig& c) {
  if (!link.wait_for_peer(c.peer_timeout)) {
    throw std::runtime_error("ping-pong: no echo matched within " + std::to_string(c.peer_timeout.count()) + " ms");
  }
  const auto period = static_cast<std::uint64_t>(c.period.count());
  PingResult r;
  r.round_trips = LatencySamples(static_cast<std::size_t>(c.duration / c.period) + 1);
  std::uint64_t next = monotonic_ns();
  const std::uint64_t end = next + static_cast<std::uint64_t>(c.duration.count());
  for (std::uint64_t seq = 1; next < end; ++seq, next += period) {
    sleep_until_ns(next);
    const Ping ping{seq, monotonic_ns()};
    link.send(ping);
    const std::uint64_t rtt = await_pong(link, ping, static_cast<std::uint64_t>(c.reply_timeout.count()), r);
    if (seq <= c.warmup_pings) continue;
    ++r.sent;
    if (rtt == 0) {
      ++r.lost;
    } else {
      r.round_trips.add(rtt);
    }
    // A slow round trip must not turn into a burst of catch-up pings.
    if (const auto now = monotonic_ns(); now > next + period) next = now - period + 1;
  }
  return r;
}

std::uint64_t run_echo(PingLink& link, std::chrono::nanoseconds max_duration, const std::function<bool()>& stop,
                       std::chrono::milliseconds peer_timeout) {
  if (!link.wait_for_peer(peer_timeout)) {
    throw std::runtime_error("ping-pong echo: no pinger matched within " + std::to_string(peer_timeout.count()) + " ms");
  }
  const std::uint64_t end = monotonic_ns() + static_cast<std::uint64_t>(max_duration.count());
  std::uint64_t echoed = 0;
  while (!stop() && monotonic_ns() < end) {
    if (const auto ping = link.receive(std::chrono::milliseconds(50))) {
      link.send(*ping);
      ++echoed;
    }
  }
  return echoed;
}

}  // namespace mvip::latency
