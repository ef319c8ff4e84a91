// What every integration test does with a running flight system: wait for
// health's first ModeState, command a mode and print its stages, and report
// the logs of every process when something fails.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "flight_system.hpp"
#include "mvip/ground/command_client.hpp"
#include "platform_probe.hpp"

namespace mvip::integration {

using namespace std::chrono_literals;

inline constexpr double kLoopRateHz = 2000.0;

// A running system with the test's probe and command client on it.
struct RunningSystem {
  explicit RunningSystem(FlightSystemSpec spec, const std::string& probe_stack = "fast")
      : system(std::move(spec)), probe(probe_stack, system.spec().domain), client(probe.participant(), "it") {}

  // Commands `mode` and returns the outcome, printing every stage.
  ground::CommandOutcome command(msg::Mode mode, std::chrono::milliseconds wait = 60s) {
    auto outcome = client.command_mode(mode, 0.0, wait, [&](const msg::CommandAck& a) {
      std::printf("  %s: %s%s%s\n", msg::to_string(mode), msg::to_string(a.stage), a.reason.empty() ? "" : ": ",
                  a.reason.c_str());
    });
    return outcome;
  }

  // The operator's ack-fault (an ACK_FAULT command), printing every stage.
  ground::CommandOutcome acknowledge_fault(std::chrono::milliseconds wait = 15s) {
    return client.command(msg::CommandKind::kAckFault, msg::Mode::kLocked, 0.0, wait, [&](const msg::CommandAck& a) {
      std::printf("  ACK_FAULT: %s%s%s\n", msg::to_string(a.stage), a.reason.empty() ? "" : ": ", a.reason.c_str());
    });
  }

  // True once the command completed; a failure message with the logs otherwise.
  ::testing::AssertionResult completes(msg::Mode mode, std::chrono::milliseconds wait = 60s) {
    const auto outcome = command(mode, wait);
    if (outcome.final_stage == msg::AckStage::kCompleted && !outcome.timed_out) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << msg::to_string(mode) << " did not complete ("
                                         << (outcome.timed_out ? "no final ack" : msg::to_string(outcome.final_stage))
                                         << ": " << outcome.reason << ")\n" << system.logs();
  }

  FlightSystem system;
  PlatformProbe probe;
  ground::CommandClient client;
};

// Health is up and has published LOCKED, the loop is running, and health
// hears it (its HealthStatus without kHealthLoopNotHeard): what gates
// LEVITATE. Health's endpoint discovery can finish seconds after the probe's
// on a loaded machine (Fast DDS repairs missed announcements every 3 s), so
// this waits for health's own word rather than for the probe's streams.
inline ::testing::AssertionResult ready(RunningSystem& s) {
  if (!s.probe.wait_for_mode(msg::Mode::kLocked, 20s)) {
    return ::testing::AssertionFailure() << "no LOCKED ModeState within 20 s\n" << s.system.logs();
  }
  if (s.probe.collect_estimates(100, 20s).size() < 100) {
    return ::testing::AssertionFailure() << "no state estimates within 20 s\n" << s.system.logs();
  }
  if (!s.probe.wait_for_health("health", kHealthLoopNotHeard, 20s)) {
    return ::testing::AssertionFailure() << "health did not hear the loop within 20 s\n" << s.system.logs();
  }
  return ::testing::AssertionSuccess();
}

// Estimates until the platform's clock passes `platform_s` (bounded by wall time).
inline void wait_platform_time(PlatformProbe& probe, double platform_s, std::chrono::milliseconds wall_bound) {
  const auto until = std::chrono::steady_clock::now() + wall_bound;
  while (std::chrono::steady_clock::now() < until) {
    const auto batch = probe.collect_estimates(200, 1s);
    if (!batch.empty() && static_cast<double>(batch.back().sensor_seq) / kLoopRateHz >= platform_s) return;
  }
}

}  // namespace mvip::integration
