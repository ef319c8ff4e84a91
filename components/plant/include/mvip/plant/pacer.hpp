// How the plant's loop meets time. A Pacer runs one loop period per step():
// take the mode and currents that arrived, advance the simulator one frame,
// publish it. RealtimePacer holds the 2 kHz beat on the clock; LockstepPacer
// waits for each frame's answer instead (deterministic; as fast as the loop
// answers, or capped at a multiple of real time). Both talk to the world
// only through PacerIo, which the node implements on the bus and tests
// implement with a fake clock and transport.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "mvip/bus/messages.hpp"
#include "mvip/plant/plant_simulator.hpp"

namespace mvip::plant {

class PacerIo {
 public:
  virtual ~PacerIo() = default;
  virtual std::uint64_t now_ns() = 0;  // CLOCK_MONOTONIC on the bus
  virtual void sleep_until(std::uint64_t t_ns) = 0;
  virtual void publish(const msg::SensorFrame& frame) = 0;
  // The newest sample that arrived since the last call, if any (non-blocking).
  virtual std::optional<msg::CoilCurrents> take_currents() = 0;
  virtual std::optional<msg::Mode> take_mode() = 0;
  // Returns when currents may have arrived or at `deadline_ns`, whichever is first.
  virtual void wait_for_currents(std::uint64_t deadline_ns) = 0;
};

// The lock-step loop cannot go on (nothing answers): the run stops with an error.
class PacingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What one step measured, on the PacerIo clock: the loop statistics' input
// (scheduled wake-up, or frame publish in lock-step) and completion times.
struct StepTiming {
  std::uint64_t input_ns = 0;
  std::uint64_t done_ns = 0;
};

class Pacer {
 public:
  virtual ~Pacer() = default;
  virtual StepTiming step(PlantSimulator& sim, PacerIo& io) = 0;
  virtual std::string name() const = 0;
};

// A beat on the absolute clock: frame k is due at t0 + k * interval. After a
// stall of more than a few intervals it re-anchors on the present instead of
// bursting frames to catch up (a burst would hand the controller stale,
// bunched samples, and run the simulated world faster than the real one).
class Beat {
 public:
  // Throws std::invalid_argument if interval_ns is 0.
  explicit Beat(std::uint64_t interval_ns);
  // Sleeps until the next frame is due and returns that time.
  std::uint64_t wait(PacerIo& io);
  // The frame is done: the next one is due one interval later, or now after a stall.
  void advance(std::uint64_t now_ns);
  std::uint64_t overruns() const { return overruns_; }

 private:
  std::uint64_t interval_ns_;
  std::uint64_t next_ns_ = 0;
  std::uint64_t overruns_ = 0;  // times the beat was re-anchored after falling behind
};

class RealtimePacer final : public Pacer {
 public:
  // Throws std::invalid_argument if period_ns is 0.
  explicit RealtimePacer(std::uint64_t period_ns);
  StepTiming step(PlantSimulator& sim, PacerIo& io) override;
  std::string name() const override { return "realtime"; }
  std::uint64_t overruns() const { return beat_.overruns(); }

 private:
  Beat beat_;
};

struct LockstepConfig {
  std::uint64_t resend_after_ns = 50'000'000;          // resend frame k unchanged
  std::uint64_t give_up_after_ns = 1'000'000'000;      // no answer to frame k at all
  std::uint64_t first_answer_within_ns = 10'000'000'000;  // frame 1: peers may still be starting
  // Frames never closer together than this (0: as fast as the loop answers).
  // The loop period caps the platform's clock at real time, so that a peer
  // acting on the wall clock (an operator, a test) sees the platform's time
  // pass no faster than its own, while a stall of the flight software still
  // only delays the simulated world instead of tripping its watchdog.
  std::uint64_t min_frame_interval_ns = 0;
};

class LockstepPacer final : public Pacer {
 public:
  // Throws std::invalid_argument on a zero or inconsistent bound.
  explicit LockstepPacer(const LockstepConfig& config = {});
  // Throws PacingError when frame k got no CoilCurrents with sensor_seq == k in time.
  StepTiming step(PlantSimulator& sim, PacerIo& io) override;
  std::string name() const override { return "lockstep"; }
  std::uint64_t resends() const { return resends_; }

 private:
  // Waits for frame `seq`'s answer, resending it unchanged; applies it.
  void await_answer(PlantSimulator& sim, PacerIo& io, const msg::SensorFrame& frame);

  LockstepConfig config_;
  std::optional<Beat> beat_;
  bool answered_once_ = false;
  std::uint64_t resends_ = 0;
};

// "realtime" or "lockstep"; throws std::invalid_argument otherwise.
std::unique_ptr<Pacer> make_pacer(const std::string& pacing, std::uint64_t period_ns,
                                  const LockstepConfig& lockstep = {});

}  // namespace mvip::plant
