#include "mvip/sensing/sensing_node.hpp"

#include "mvip/bus/topics.hpp"
#include "mvip/runtime/clock.hpp"

namespace mvip::sensing {
namespace {

std::uint64_t loop_period_ns(const core::PlatformConfig& p) {
  return static_cast<std::uint64_t>(1e9 / p.control.loop_rate_hz);
}

}  // namespace

SensingNode::SensingNode(const runtime::NodeContext& ctx, const SensingOptions& options)
    : name_(ctx.instance_name),
      estimator_(ctx.platform, options.estimator),
      health_monitor_(options.health),
      loop_(loop_period_ns(ctx.platform)),
      writer_(ctx.participant.create_writer(bus::topics::kStateEstimate)),
      monitor_writer_(ctx.participant.create_writer(bus::topics::kStateEstimateMonitor)),
      health_(ctx.participant, ctx.instance_name),
      reader_(ctx.participant.create_reader(bus::topics::kSensorFrame)) {
  frames_.reserve(256);  // take() appends at most 256: no allocation in the callback
  reader_->on_data_available([this] { process_pending(); });
}

void SensingNode::process_pending() {
  std::lock_guard lock(mutex_);
  frames_.clear();
  reader_->take_data(frames_);
  for (const auto& frame : frames_) {
    if (resend_.answer_repeat(frame.seq, *writer_, estimate_)) continue;
    if (!estimator_.update(frame, estimate_)) continue;
    writer_->write(estimate_);
    if (++outputs_ % 20 == 0) monitor_writer_->write(estimate_);
    resend_.answered(frame.seq);
    const std::uint64_t done = runtime::monotonic_ns();
    loop_.record(frame.stamp_ns, done);
    last_frame_ns_ = done;
  }
}

void SensingNode::housekeeping(std::uint64_t now_ns) {
  std::lock_guard lock(mutex_);
  const auto assessment = health_monitor_.assess(estimator_, last_frame_ns_, now_ns);
  health_.set_state(assessment.state, assessment.detail);
  health_.set_loop(loop_.snapshot());
  health_.tick(now_ns);
}

void SensingNode::stop(std::uint64_t now_ns) {
  std::lock_guard lock(mutex_);
  health_.report_stopping(now_ns);
}

}  // namespace mvip::sensing
