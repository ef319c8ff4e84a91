// The sensing component on the bus: mvip/sensor_frame -> StateEstimator ->
// mvip/state_estimate. Estimates are computed and written on the middleware's
// thread in the reader's on_data_available callback (lowest latency); health
// and loop statistics are published from housekeeping() on the main thread.
// A mutex guards the estimator between the two.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "mvip/runtime/health_reporter.hpp"
#include "mvip/runtime/loop_statistics.hpp"
#include "mvip/runtime/resend_answer.hpp"
#include "mvip/runtime/node.hpp"
#include "mvip/sensing/sensing_health.hpp"
#include "mvip/sensing/state_estimator.hpp"

namespace mvip::sensing {

struct SensingOptions {
  StateEstimatorConfig estimator;
  SensingHealthConfig health;
};

class SensingNode : public runtime::Node {
 public:
  SensingNode(const runtime::NodeContext& context, const SensingOptions& options = {});

  const std::string& name() const override { return name_; }
  void housekeeping(std::uint64_t now_ns) override;
  void stop(std::uint64_t now_ns) override;

  // Takes and processes every pending frame (the callback body; public for
  // hosts that poll instead).
  void process_pending();

 private:
  std::string name_;
  std::mutex mutex_;
  StateEstimator estimator_;
  SensingHealthMonitor health_monitor_;
  runtime::LoopStatisticsTracker loop_;
  std::uint64_t last_frame_ns_ = 0;
  std::vector<msg::SensorFrame> frames_;
  msg::StateEstimate estimate_;
  runtime::ResendAnswer resend_;  // lock-step: answer a resent input again
  std::unique_ptr<bus::Writer<msg::StateEstimate>> writer_;
  // Interim until the loop runtime writes it off the loop thread: every 20th
  // output again on the 100 Hz monitor topic, for health's FDIR.
  std::unique_ptr<bus::Writer<msg::StateEstimate>> monitor_writer_;
  std::uint64_t outputs_ = 0;
  runtime::HealthReporter health_;
  std::unique_ptr<bus::Reader<msg::SensorFrame>> reader_;  // last: destroyed first, so no callback outlives the members it uses
};

}  // namespace mvip::sensing
