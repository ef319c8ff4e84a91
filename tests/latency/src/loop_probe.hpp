// Listens to the running loop (SensorFrame and the CoilCurrents answering
// it) on a participant and feeds a LoopMatcher for a bounded time.
#pragma once

#include <chrono>
#include <functional>
#include <vector>

#include "loop_matcher.hpp"
#include "mvip/bus/participant.hpp"

namespace mvip::latency {

struct LoopProbeConfig {
  std::chrono::nanoseconds duration{std::chrono::seconds(10)};
  std::chrono::milliseconds first_answer_timeout{20'000};  // the chain must be running by then
  LoopMatcherConfig matcher;
  std::function<void()> on_start;  // called as measuring starts (the CPU meter's start)
};

struct LoopResult {
  LatencySummary latency;
  LoopCounts counts;
  double seconds = 0.0;  // measured span
  std::vector<std::uint64_t> sorted_ns;  // every latency, for the CDF
};

// Throws std::runtime_error when no CoilCurrents arrive within first_answer_timeout.
LoopResult run_loop_probe(bus::Participant& participant, const LoopProbeConfig& config);

}  // namespace mvip::latency
