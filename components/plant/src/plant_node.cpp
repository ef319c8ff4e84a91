#include "mvip/plant/plant_node.hpp"

#include <spdlog/spdlog.h>

#include <cerrno>
#include <cmath>
#include <utility>
#include <chrono>
#include <ctime>

#include "mvip/bus/topics.hpp"
#include "mvip/runtime/clock.hpp"
#include "mvip/runtime/shutdown.hpp"

namespace mvip::plant {
namespace {

constexpr std::uint64_t kTruthPeriodNs = 100'000'000;  // 10 Hz ground-truth summary

// Thrown out of a blocking PacerIo call when the node stops.
struct StopRequested {};

std::uint64_t period_ns(const core::PlatformConfig& p) {
  return static_cast<std::uint64_t>(std::llround(1e9 / p.control.loop_rate_hz));
}

std::string clipped(std::string s, std::size_t max) {
  if (s.size() > max) s.resize(max);
  return s;
}

std::vector<std::uint32_t> fault_codes(std::uint32_t bits) {
  std::vector<std::uint32_t> codes;
  if (bits & kFaultWatchdog) codes.push_back(kEventWatchdog);
  if (bits & kFaultContact) codes.push_back(kEventContact);
  if (bits & kFaultInjected) codes.push_back(kEventFaultInjected);
  return codes;
}

}  // namespace

class PlantNode::BusIo final : public PacerIo {
 public:
  explicit BusIo(PlantNode& node) : node_(node) {}

  std::uint64_t now_ns() override { return runtime::monotonic_ns(); }

  void sleep_until(std::uint64_t t_ns) override {
    if (node_.stopping_) throw StopRequested{};
    timespec ts{static_cast<time_t>(t_ns / 1'000'000'000ull), static_cast<long>(t_ns % 1'000'000'000ull)};
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    }
  }

  void publish(const msg::SensorFrame& frame) override { node_.frame_writer_->write(frame); }

  std::optional<msg::CoilCurrents> take_currents() override {
    std::lock_guard lock(node_.mutex_);
    return std::exchange(node_.currents_, std::nullopt);
  }

  std::optional<msg::Mode> take_mode() override {
    std::lock_guard lock(node_.mutex_);
    return std::exchange(node_.mode_, std::nullopt);
  }

  void wait_for_currents(std::uint64_t deadline_ns) override {
    std::unique_lock lock(node_.mutex_);
    const std::uint64_t now = now_ns();
    if (deadline_ns > now)
      node_.currents_arrived_.wait_for(lock, std::chrono::nanoseconds(deadline_ns - now),
                                       [this] { return node_.currents_.has_value() || node_.stopping_; });
    if (node_.stopping_) throw StopRequested{};
  }

 private:
  PlantNode& node_;
};

PlantNode::PlantNode(const runtime::NodeContext& ctx, const PlantOptions& options, PlantRunOutcome* outcome)
    : name_(ctx.instance_name),
      duration_s_(options.duration_s),
      lockstep_(options.pacing == "lockstep"),
      peer_wait_ns_(options.lockstep_config().first_answer_within_ns),
      outcome_(outcome),
      sim_(ctx.platform, options.simulator_config()),
      pacer_(make_pacer(options.pacing, period_ns(ctx.platform), options.lockstep_config())),
      loop_stats_(period_ns(ctx.platform)),
      frame_writer_(ctx.participant.create_writer(bus::topics::kSensorFrame)),
      event_writer_(ctx.participant.create_writer(bus::topics::kEvent)),
      health_(ctx.participant, ctx.instance_name),
      mode_reader_(ctx.participant.create_reader(bus::topics::kModeState)),
      currents_reader_(ctx.participant.create_reader(bus::topics::kCoilCurrents)) {
  currents_scratch_.reserve(256);  // take() appends at most 256: no allocation in the callback
  modes_scratch_.reserve(256);
  events_.reserve(256);
  status_ = sim_.status();
  mode_reader_->on_data_available([this] { on_mode_states(); });
  on_mode_states();  // a transient-local ModeState already there applies before frame 1
  currents_reader_->on_data_available([this] { on_currents(); });
  spdlog::info("{}: pacing {}, excitation {}, {} scheduled fault(s), duration {} s", name_, pacer_->name(),
               options.excitation, options.faults.size(), duration_s_);
  loop_thread_ = std::thread([this] { run_loop(); });
}

PlantNode::~PlantNode() {
  stopping_ = true;
  currents_arrived_.notify_all();
  if (loop_thread_.joinable()) loop_thread_.join();
}

void PlantNode::on_currents() {
  std::lock_guard lock(mutex_);
  currents_scratch_.clear();
  currents_reader_->take_data(currents_scratch_);
  for (const auto& c : currents_scratch_) {
    // Newest by the frame it answers: a late, reordered sample never replaces a fresher one.
    if (!currents_ || c.sensor_seq >= currents_->sensor_seq) currents_ = c;
  }
  if (!currents_scratch_.empty()) currents_arrived_.notify_all();
}

void PlantNode::on_mode_states() {
  std::lock_guard lock(mutex_);
  modes_scratch_.clear();
  mode_reader_->take_data(modes_scratch_);
  if (modes_scratch_.empty()) return;
  mode_ = modes_scratch_.back().mode;
  last_mode_ = *mode_;
}

// Lock-step only: frame 1 is worth sending once someone can read it and
// someone can answer (resends of it are ignored by sensing once it has it).
void PlantNode::wait_for_peers() {
  const std::uint64_t deadline = runtime::monotonic_ns() + peer_wait_ns_;
  while (!stopping_ && runtime::monotonic_ns() < deadline) {
    if (frame_writer_->matched_readers() >= 1 && currents_reader_->status().matched_writers >= 1) return;
    runtime::wait_for_shutdown(std::chrono::milliseconds(20));
  }
}

void PlantNode::run_loop() {
  BusIo io(*this);
  try {
    if (lockstep_) wait_for_peers();
    for (;;) {
      if (stopping_) return;
      if (duration_s_ > 0 && sim_.time_s() >= duration_s_ - 1e-9) return finish({});
      const StepTiming timing = pacer_->step(sim_, io);
      std::lock_guard lock(mutex_);
      loop_stats_.record(timing.input_ns, timing.done_ns);
      status_ = sim_.status();
      sim_.take_events(events_);
      started_ = true;
    }
  } catch (const StopRequested&) {
  } catch (const std::exception& e) {
    finish(e.what());
  }
}

void PlantNode::finish(const std::string& error) {
  {
    std::lock_guard lock(mutex_);
    if (!error.empty()) error_ = error;
  }
  if (error.empty()) {
    spdlog::info("{}: {} simulated seconds done", name_, duration_s_);
  } else {
    spdlog::error("{}: {}", name_, error);
    if (outcome_) outcome_->failed = true;
  }
  runtime::request_shutdown();
}

void PlantNode::housekeeping(std::uint64_t now_ns) {
  std::vector<msg::Event> events;
  PlantStatus status;
  std::optional<std::string> error;
  bool started = false;
  msg::Mode mode;
  msg::LoopStatistics loop;
  {
    std::lock_guard lock(mutex_);
    events.swap(events_);
    events_.reserve(256);
    status = status_;
    error = error_;
    started = started_;
    mode = last_mode_;
    loop = loop_stats_.snapshot();
  }
  for (auto& e : events) {
    e.seq = ++event_seq_;
    e.stamp_ns = now_ns;
    e.source = clipped(name_, msg::kEventSourceMax);
    e.text = clipped(e.text, msg::kEventTextMax);
    spdlog::log(e.severity >= msg::Severity::kError ? spdlog::level::err : spdlog::level::warn, "{}: event {} {}",
                name_, e.code, e.text);
    event_writer_->write(e);
  }
  if (now_ns - last_truth_ns_ >= kTruthPeriodNs) {
    truth_detail_ = summary(status);
    last_truth_ns_ = now_ns;
    spdlog::debug("{}: truth {}", name_, truth_detail_);
  }
  msg::ComponentState state = msg::ComponentState::kNominal;
  if (error) state = msg::ComponentState::kFault;
  else if (!started) state = msg::ComponentState::kStarting;
  else if (status.fault_bits != 0) state = msg::ComponentState::kDegraded;
  health_.set_state(state, clipped(error ? *error : truth_detail_, msg::kDetailMax));
  health_.set_mode(mode);
  health_.set_faults(status.fault_bits, fault_codes(status.fault_bits));
  health_.set_coil_health(status.coil_health_mask);
  health_.set_loop(loop);
  health_.tick(now_ns);
}

void PlantNode::stop(std::uint64_t now_ns) {
  stopping_ = true;
  currents_arrived_.notify_all();
  if (loop_thread_.joinable()) loop_thread_.join();
  housekeeping(now_ns);  // the last events and truth
  health_.report_stopping(now_ns);
}

}  // namespace mvip::plant
