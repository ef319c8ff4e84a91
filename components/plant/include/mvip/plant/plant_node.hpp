// The plant component on the bus: a loop thread (runtime::LoopThread, with
// the process's real-time settings) runs the PlantSimulator under a Pacer,
// publishing mvip/sensor_frame. Real time: absolute clock_nanosleep at
// 2 kHz. Lock-step: each frame waits (Reader::wait) for its CoilCurrents.
// The loop thread takes the currents from their reader itself and the
// newest ModeState from a wait-free mailbox; it hands the simulator's
// status (LatestValue) and events (lock-free ring) to housekeeping (main
// thread), which publishes events, and HealthStatus with the coil mask,
// fault bits, loop statistics and a 10 Hz ground-truth summary in the
// detail. The simulator is touched only by the loop thread.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "mvip/plant/pacer.hpp"
#include "mvip/plant/plant_options.hpp"
#include "mvip/plant/plant_simulator.hpp"
#include "mvip/runtime/latest_input.hpp"
#include "mvip/runtime/latest_value.hpp"
#include "mvip/runtime/loop_report.hpp"
#include "mvip/runtime/loop_thread.hpp"
#include "mvip/runtime/node.hpp"
#include "mvip/runtime/spsc_ring.hpp"

namespace mvip::plant {

// Set by the node when the run ended in an error (main turns it into exit code 1).
struct PlantRunOutcome {
  std::atomic<bool> failed{false};
};

class PlantNode : public runtime::Node {
 public:
  // Throws std::invalid_argument on bad options (before any thread starts),
  // runtime::RealtimeError when required real-time settings are refused.
  PlantNode(const runtime::NodeContext& context, const PlantOptions& options, PlantRunOutcome* outcome = nullptr);
  ~PlantNode() override;

  const std::string& name() const override { return name_; }
  void housekeeping(std::uint64_t now_ns) override;
  void stop(std::uint64_t now_ns) override;

 private:
  class BusIo;
  // What the loop thread hands to housekeeping after every step.
  struct LoopStatus {
    PlantStatus plant;
    msg::Mode mode = msg::Mode::kLocked;
    bool started = false;
  };
  void wait_for_peers(const std::atomic<bool>& stop);
  void run_loop(const std::atomic<bool>& stop);
  void after_step(const StepTiming& timing);
  void finish(const std::string& error);
  void publish_events(std::uint64_t now_ns);

  std::string name_;
  double duration_s_;
  bool lockstep_;
  std::uint64_t peer_wait_ns_;
  PlantRunOutcome* outcome_;
  PlantSimulator sim_;            // loop thread only
  std::unique_ptr<Pacer> pacer_;  // loop thread only
  msg::Mode mode_ = msg::Mode::kLocked;  // loop thread: last applied
  std::vector<msg::Event> events_scratch_;  // loop thread, reserved
  std::vector<bus::Sample<msg::CoilCurrents>> currents_scratch_;  // loop thread, reserved

  runtime::LatestValue<LoopStatus> status_;
  runtime::SpscRing<msg::Event, 64> events_;
  std::mutex error_mutex_;  // the run's end only (never per cycle)
  std::optional<std::string> error_;

  // Housekeeping thread.
  std::uint64_t event_seq_ = 0;
  std::uint64_t last_truth_ns_ = 0;
  std::string truth_detail_;

  std::unique_ptr<bus::Writer<msg::SensorFrame>> frame_writer_;
  std::unique_ptr<bus::Writer<msg::Event>> event_writer_;
  runtime::LoopReport report_;
  runtime::LatestInput<msg::ModeState> mode_input_;
  std::unique_ptr<bus::Reader<msg::CoilCurrents>> currents_reader_;
  std::unique_ptr<runtime::LoopThread> loop_thread_;  // last: started when everything else exists
};

}  // namespace mvip::plant
