#include "mvip/sensing/sensing_node.hpp"

#include "mvip/bus/topics.hpp"
#include "mvip/runtime/clock.hpp"

namespace mvip::sensing {

SensingNode::SensingNode(const runtime::NodeContext& ctx, const SensingOptions& options)
    : name_(ctx.instance_name),
      estimator_(ctx.platform, options.estimator),
      status_(Status{estimator_, 0}),
      health_monitor_(options.health),
      loop_(ctx, {bus::topics::kSensorFrame, bus::topics::kStateEstimate, bus::topics::kStateEstimateMonitor}, *this) {}

bool SensingNode::step(const msg::SensorFrame& frame, std::uint64_t now_ns, msg::StateEstimate& out) {
  if (!estimator_.update(frame, out)) return false;
  last_frame_ns_ = now_ns;
  return true;
}

void SensingNode::publish_status(std::uint64_t) { status_.publish(Status{estimator_, last_frame_ns_}); }

void SensingNode::report(std::uint64_t now_ns, runtime::LoopReport& report) {
  const Status& s = status_.latest();
  const auto assessment = health_monitor_.assess(s.estimator, s.last_frame_ns, now_ns);
  report.health().set_state(assessment.state, assessment.detail);
}

}  // namespace mvip::sensing
