// The plant component on the bus: a loop thread runs the PlantSimulator under
// a Pacer, publishing mvip/sensor_frame and taking the newest mvip/coil_currents
// and mvip/mode_state from mailboxes the readers' on_data_available callbacks
// (middleware threads) fill. housekeeping() (main thread) publishes events,
// and HealthStatus with the coil mask, fault bits and a 10 Hz ground-truth
// summary in the detail. The simulator is touched only by the loop thread.
#pragma once

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "mvip/plant/pacer.hpp"
#include "mvip/plant/plant_options.hpp"
#include "mvip/plant/plant_simulator.hpp"
#include "mvip/runtime/health_reporter.hpp"
#include "mvip/runtime/loop_statistics.hpp"
#include "mvip/runtime/node.hpp"

namespace mvip::plant {

// Set by the node when the run ended in an error (main turns it into exit code 1).
struct PlantRunOutcome {
  std::atomic<bool> failed{false};
};

class PlantNode : public runtime::Node {
 public:
  // Throws std::invalid_argument on bad options (before any thread starts).
  PlantNode(const runtime::NodeContext& context, const PlantOptions& options, PlantRunOutcome* outcome = nullptr);
  ~PlantNode() override;

  const std::string& name() const override { return name_; }
  void housekeeping(std::uint64_t now_ns) override;
  void stop(std::uint64_t now_ns) override;

 private:
  class BusIo;
  void wait_for_peers();
  void run_loop();
  void finish(const std::string& error);
  void on_currents();
  void on_mode_states();

  std::string name_;
  double duration_s_;
  bool lockstep_;
  std::uint64_t peer_wait_ns_;
  PlantRunOutcome* outcome_;
  PlantSimulator sim_;            // loop thread only
  std::unique_ptr<Pacer> pacer_;  // loop thread only
  runtime::LoopStatisticsTracker loop_stats_;

  std::mutex mutex_;  // guards everything below
  std::condition_variable currents_arrived_;
  std::optional<msg::CoilCurrents> currents_;
  std::optional<msg::Mode> mode_;
  msg::Mode last_mode_ = msg::Mode::kLocked;
  std::vector<msg::CoilCurrents> currents_scratch_;
  std::vector<msg::ModeState> modes_scratch_;
  PlantStatus status_;
  bool started_ = false;
  std::optional<std::string> error_;
  std::vector<msg::Event> events_;
  msg::LoopStatistics loop_snapshot_;
  std::uint64_t event_seq_ = 0;
  std::uint64_t last_truth_ns_ = 0;
  std::string truth_detail_;
  std::atomic<bool> stopping_{false};

  std::unique_ptr<bus::Writer<msg::SensorFrame>> frame_writer_;
  std::unique_ptr<bus::Writer<msg::Event>> event_writer_;
  runtime::HealthReporter health_;
  // Readers after the writers: destroyed first, so no callback outlives what it uses.
  std::unique_ptr<bus::Reader<msg::ModeState>> mode_reader_;
  std::unique_ptr<bus::Reader<msg::CoilCurrents>> currents_reader_;
  std::thread loop_thread_;  // last: started when everything else exists
};

}  // namespace mvip::plant
