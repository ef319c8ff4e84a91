// Drives a loop node's cycle through the fake bus from a test: input k is
// written, its answer awaited (each cycle one round trip through the loop
// thread), and the node's housekeeping runs from the test thread every
// `housekeeping_every` cycles, concurrently with the loop, as run_nodes
// would. Returns the number of cycles answered (stops at the first input
// not answered within `answer_within`).
#pragma once

#include <chrono>
#include <cstdint>
#include <vector>

#include "mvip/bus/participant.hpp"
#include "mvip/runtime/clock.hpp"
#include "mvip/runtime/node.hpp"

namespace mvip::runtime::testing {

struct DriveSettings {
  std::uint64_t cycles = 100'000;
  std::uint64_t housekeeping_every = 20;  // 100 Hz at 2 kHz
  std::chrono::milliseconds answer_within{2000};
};

// make(k) -> In for cycle k (k from 0); answers(out, k) -> true when `out` answers it.
template <class In, class Out, class Make, class Answers>
std::uint64_t drive_loop(Node& node, bus::Writer<In>& input, bus::Reader<Out>& output, const DriveSettings& settings,
                         Make make, Answers answers) {
  std::vector<bus::Sample<Out>> got;
  got.reserve(64);
  for (std::uint64_t k = 0; k < settings.cycles; ++k) {
    input.write(make(k));
    const std::uint64_t until = monotonic_ns() + static_cast<std::uint64_t>(settings.answer_within.count()) * 1'000'000ull;
    bool answered = false;
    while (!answered && monotonic_ns() < until) {
      if (!output.wait(std::chrono::milliseconds(10))) continue;
      got.clear();
      output.take(got, 64);
      for (const auto& s : got) answered = answered || answers(s.data, k);
    }
    if (!answered) return k;
    if (k % settings.housekeeping_every == 0) node.housekeeping(monotonic_ns());
  }
  return settings.cycles;
}

}  // namespace mvip::runtime::testing
