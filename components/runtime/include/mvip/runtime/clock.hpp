// The clock every stamp on the bus uses: CLOCK_MONOTONIC in nanoseconds, the
// same for all processes of one computer, so latency across processes is a
// subtraction.
#pragma once

#include <cstdint>
#include <ctime>

namespace mvip::runtime {

inline std::uint64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000ull + static_cast<std::uint64_t>(ts.tv_nsec);
}

}  // namespace mvip::runtime
