// The sensing component on the bus: mvip/sensor_frame -> StateEstimator ->
// mvip/state_estimate (+ mvip/monitor/state_estimate at 100 Hz), as a
// runtime::LoopRunner stage: the estimator runs on the loop thread only;
// housekeeping assesses health from a copy of it that the loop thread
// publishes at 100 Hz (runtime/loop_runner.hpp).
#pragma once

#include <string>

#include "mvip/runtime/latest_value.hpp"
#include "mvip/runtime/loop_runner.hpp"
#include "mvip/sensing/sensing_health.hpp"
#include "mvip/sensing/state_estimator.hpp"

namespace mvip::sensing {

struct SensingOptions {
  StateEstimatorConfig estimator;
  SensingHealthConfig health;
};

class SensingNode : public runtime::Node, private runtime::LoopStage<msg::SensorFrame, msg::StateEstimate> {
 public:
  SensingNode(const runtime::NodeContext& context, const SensingOptions& options = {});

  const std::string& name() const override { return name_; }
  void housekeeping(std::uint64_t now_ns) override { loop_.housekeeping(now_ns); }
  void stop(std::uint64_t now_ns) override { loop_.stop(now_ns); }

 private:
  // What housekeeping assesses: the estimator and when it last took a frame.
  struct Status {
    StateEstimator estimator;
    std::uint64_t last_frame_ns = 0;
  };

  bool step(const msg::SensorFrame& frame, std::uint64_t now_ns, msg::StateEstimate& out) override;
  void publish_status(std::uint64_t now_ns) override;
  void report(std::uint64_t now_ns, runtime::LoopReport& report) override;

  std::string name_;
  StateEstimator estimator_;       // loop thread
  std::uint64_t last_frame_ns_ = 0;  // loop thread
  runtime::LatestValue<Status> status_;
  SensingHealthMonitor health_monitor_;  // housekeeping thread
  runtime::LoopRunner<msg::SensorFrame, msg::StateEstimate> loop_;  // last: its thread uses everything above
};

}  // namespace mvip::sensing
