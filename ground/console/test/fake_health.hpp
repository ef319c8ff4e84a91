// A stand-in for mvip-health in the test process: answers ModeCommands by a
// fixed script and publishes ModeState, its HealthStatus and telemetry every
// 100 ms, so the console can be tested end to end without the flight
// processes. Script by requested mode:
//   LEVITATE  -> ACCEPTED, EXECUTING, COMPLETED
//   CALIBRATE -> ACCEPTED, EXECUTING, FAILED ("run 1 ended without converging")
//   ISOLATE   -> REJECTED (health's reason for ISOLATE from LOCKED)
//   LOCK      -> ACCEPTED, EXECUTING, and never an end (the timeout path)
// Acks are paced 40 ms apart: the ack topic is keep-last 1 per command, and
// the tests assert every stage.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <set>
#include <thread>

#include "mvip/bus/participant.hpp"
#include "mvip/runtime/clock.hpp"

namespace mvip::ground::test {

inline constexpr const char* kIsolateRefusal =
    "ISOLATE is not allowed from LOCKED; mode LOCKED accepts: LEVITATE, LOCK";

class FakeHealth {
 public:
  explicit FakeHealth(bus::Participant& p)
      : commands_(p.create_reader(bus::topics::kModeCommand)),
        acks_(p.create_writer(bus::topics::kCommandAck)),
        modes_(p.create_writer(bus::topics::kModeState)),
        health_(p.create_writer(bus::topics::kHealthStatus)),
        telemetry_(p.create_writer(bus::topics::kPlatformTelemetry)),
        thread_([this] { run(); }) {}
  ~FakeHealth() {
    stop_ = true;
    thread_.join();
  }
  int commands_answered() const { return answered_; }

 private:
  void run() {
    using namespace std::chrono_literals;
    const auto end = std::chrono::steady_clock::now() + 50s;  // bounded whatever the test does
    auto next_publish = std::chrono::steady_clock::now();
    while (!stop_ && std::chrono::steady_clock::now() < end) {
      if (commands_->wait(20ms)) answer_commands();
      if (std::chrono::steady_clock::now() >= next_publish) {
        publish_state();
        next_publish += 100ms;
      }
    }
  }

  void answer_commands() {
    std::vector<msg::ModeCommand> cmds;
    commands_->take_data(cmds);
    for (const auto& c : cmds) {
      if (!seen_.insert(c.command_id).second) continue;  // a repeat: health drops it too
      ++answered_;
      switch (c.requested_mode) {
        case msg::Mode::kLevitate: send(c, {msg::AckStage::kAccepted, msg::AckStage::kExecuting, msg::AckStage::kCompleted}); break;
        case msg::Mode::kCalibrate: send(c, {msg::AckStage::kAccepted, msg::AckStage::kExecuting, msg::AckStage::kFailed}, "run 1 ended without converging"); break;
        case msg::Mode::kIsolate: send(c, {msg::AckStage::kRejected}, kIsolateRefusal); break;
        default: send(c, {msg::AckStage::kAccepted, msg::AckStage::kExecuting}); break;
      }
    }
  }

  void send(const msg::ModeCommand& c, std::initializer_list<msg::AckStage> stages, const std::string& reason = {}) {
    for (const auto stage : stages) {
      msg::CommandAck a;
      a.command_id = c.command_id;
      a.stage = stage;
      a.requested_mode = c.requested_mode;
      a.current_mode = stage == msg::AckStage::kCompleted ? c.requested_mode : msg::Mode::kLocked;
      a.stamp_ns = runtime::monotonic_ns();
      a.issuer = c.issuer;
      a.ack_slot = msg::ack_slot_of(c.command_id);
      if (stage == msg::AckStage::kRejected || stage == msg::AckStage::kFailed) a.reason = reason;
      acks_->write(a);
      std::this_thread::sleep_for(std::chrono::milliseconds(40));
    }
  }

  void publish_state() {
    msg::ModeState m;
    m.seq = ++seq_;
    m.epoch = 1;
    m.stamp_ns = runtime::monotonic_ns();
    m.clock_ns = m.stamp_ns;
    m.coil_health_mask = 0xFB;  // coil 3 out
    modes_->write(m);
    msg::HealthStatus h;
    h.component_name = "health";
    h.stamp_ns = m.stamp_ns;
    h.state = msg::ComponentState::kNominal;
    h.heartbeat = seq_;
    h.detail = "fake";
    health_->write(h);
    msg::PlatformTelemetry t;
    t.seq = seq_;
    t.stamp_ns = m.stamp_ns;
    t.pose[0] = 1.5e-3;  // a WARN row
    t.current[1] = 0.5;
    telemetry_->write(t);
  }

  std::unique_ptr<bus::Reader<msg::ModeCommand>> commands_;
  std::unique_ptr<bus::Writer<msg::CommandAck>> acks_;
  std::unique_ptr<bus::Writer<msg::ModeState>> modes_;
  std::unique_ptr<bus::Writer<msg::HealthStatus>> health_;
  std::unique_ptr<bus::Writer<msg::PlatformTelemetry>> telemetry_;
  std::set<std::uint64_t> seen_;
  std::uint64_t seq_ = 0;
  std::atomic<int> answered_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;  // last: starts once everything above exists
};

}  // namespace mvip::ground::test
