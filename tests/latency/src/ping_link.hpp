// One end of a ping-pong: writes on one topic, reads the other. The pinger
// writes pings and reads pongs, the echo the reverse. Implemented once on the
// bus seam and once on each vendor API (bare), so that the two measurements
// differ only by our layer.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>

#include "mvip/bus/participant_config.hpp"

namespace mvip::latency {

struct Ping {
  std::uint64_t seq = 0;
  std::uint64_t stamp_ns = 0;  // the pinger's send time, echoed unchanged
};

class PingLink {
 public:
  virtual ~PingLink() = default;
  // True once the peer's reader and writer matched ours; false on timeout.
  virtual bool wait_for_peer(std::chrono::milliseconds timeout) = 0;
  // Writes one sample of the ping payload (an mvip::CoilCurrents) carrying `ping`.
  virtual void send(const Ping& ping) = 0;
  // The next sample read within `timeout`, or nullopt.
  virtual std::optional<Ping> receive(std::chrono::nanoseconds timeout) = 0;
};

enum class Role { kPinger, kEcho };
enum class Layer { kSeam, kBare };

// The payload: the loop's CoilCurrents, whose XCDR1 body is this many bytes.
inline constexpr std::size_t kCoilCurrentsPayloadBytes = 160;

// The topics of the ping-pong (not part of the flight catalogue).
inline constexpr const char* kPingTopic = "mvip/latency_ping";
inline constexpr const char* kPongTopic = "mvip/latency_pong";

// Confined like every participant of the project (see the implementations);
// throws bus::ConfinementError on an unconfined config.
std::unique_ptr<PingLink> make_seam_link(const bus::ParticipantConfig& config, Role role);
std::unique_ptr<PingLink> make_bare_fastdds_link(const bus::ParticipantConfig& config, Role role);
std::unique_ptr<PingLink> make_bare_cyclone_link(const bus::ParticipantConfig& config, Role role);
std::unique_ptr<PingLink> make_link(const bus::ParticipantConfig& config, Layer layer, Role role);

}  // namespace mvip::latency
