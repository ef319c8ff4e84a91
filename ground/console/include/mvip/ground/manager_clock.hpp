// The mode manager's clock as a console estimates it, for ModeCommand's
// issued_ns (health checks it against its own clock, docs/operations.md
// "Command intake"). Every ModeState carries the manager's clock when it
// was written (clock_ns); heard at local time t, clock_ns - t is the offset
// minus the sample's travel time, so the largest such offset of the current
// epoch is the closest (travel only makes it smaller). A console on the
// manager's computer gets about its own clock. DDS-free.
#pragma once

#include <cstdint>
#include <optional>

#include "mvip/bus/messages.hpp"

namespace mvip::ground {

class ManagerClock {
 public:
  // `local_ns`: the console's CLOCK_MONOTONIC when the sample was heard.
  void heard(const msg::ModeState& state, std::uint64_t local_ns);
  bool known() const { return offset_ns_.has_value(); }
  // The manager's clock now, or `local_ns` itself before any ModeState
  // (right when the console runs on the manager's computer).
  std::uint64_t now_ns(std::uint64_t local_ns) const;

 private:
  std::uint64_t epoch_ = 0;
  std::optional<std::int64_t> offset_ns_;  // manager - local
};

}  // namespace mvip::ground
