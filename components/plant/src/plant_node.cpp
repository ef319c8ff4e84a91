#include "mvip/plant/plant_node.hpp"

#include <spdlog/spdlog.h>

#include <cerrno>
#include <chrono>
#include <ctime>
#include <utility>

#include "mvip/bus/topics.hpp"
#include "mvip/runtime/clock.hpp"
#include "mvip/runtime/shutdown.hpp"

namespace mvip::plant {
namespace {

constexpr std::uint64_t kTruthPeriodNs = 100'000'000;  // 10 Hz ground-truth summary
constexpr std::size_t kMaxTake = 64;

// Thrown out of a blocking PacerIo call when the node stops.
struct StopRequested {};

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

// The Pacer's world on the loop thread: the clock, the frame writer, the
// currents reader (taken and waited on directly) and the mode mailbox.
class PlantNode::BusIo final : public PacerIo {
 public:
  BusIo(PlantNode& node, const std::atomic<bool>& stop) : node_(node), stop_(stop) {}

  std::uint64_t now_ns() override { return runtime::monotonic_ns(); }

  void sleep_until(std::uint64_t t_ns) override {
    if (stop_.load(std::memory_order_relaxed)) throw StopRequested{};
    const timespec ts{static_cast<time_t>(t_ns / 1'000'000'000ull), static_cast<long>(t_ns % 1'000'000'000ull)};
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    }
  }

  void publish(const msg::SensorFrame& frame) override { node_.frame_writer_->write(frame); }

  // Newest by the frame it answers: a late, reordered sample never replaces a fresher one.
  std::optional<msg::CoilCurrents> take_currents() override {
    std::optional<msg::CoilCurrents> newest;
    auto& scratch = node_.currents_scratch_;
    std::size_t n = 0;
    do {
      scratch.clear();
      n = node_.currents_reader_->take(scratch, kMaxTake);
      for (const auto& s : scratch) {
        if (s.info.valid_data && (!newest || s.data.sensor_seq >= newest->sensor_seq)) newest = s.data;
      }
    } while (n == kMaxTake);
    return newest;
  }

  std::optional<msg::Mode> take_mode() override {
    const auto* state = node_.mode_input_.take();
    if (!state) return std::nullopt;
    node_.mode_ = state->mode;
    return state->mode;
  }

  void wait_for_currents(std::uint64_t deadline_ns) override {
    const std::uint64_t now = now_ns();
    if (deadline_ns > now) node_.currents_reader_->wait(std::chrono::nanoseconds(deadline_ns - now));
    if (stop_.load(std::memory_order_relaxed)) throw StopRequested{};
  }

 private:
  PlantNode& node_;
  const std::atomic<bool>& stop_;
};

PlantNode::PlantNode(const runtime::NodeContext& ctx, const PlantOptions& options, PlantRunOutcome* outcome)
    : name_(ctx.instance_name),
      duration_s_(options.duration_s),
      lockstep_(options.pacing == "lockstep"),
      peer_wait_ns_(options.lockstep_config(runtime::loop_period_ns(ctx.platform)).first_answer_within_ns),
      outcome_(outcome),
      sim_(ctx.platform, options.simulator_config()),
      pacer_(make_pacer(options.pacing, runtime::loop_period_ns(ctx.platform),
                        options.lockstep_config(runtime::loop_period_ns(ctx.platform)))),
      status_(LoopStatus{sim_.status(), msg::Mode::kLocked, false}),
      frame_writer_(ctx.participant.create_writer(bus::topics::kSensorFrame)),
      event_writer_(ctx.participant.create_writer(bus::topics::kEvent)),
      report_(ctx.participant, ctx.instance_name, runtime::loop_period_ns(ctx.platform)),
      mode_input_(ctx.participant, bus::topics::kModeState),
      currents_reader_(ctx.participant.create_reader(bus::topics::kCoilCurrents)) {
  events_scratch_.reserve(256);
  currents_scratch_.reserve(kMaxTake);
  spdlog::info("{}: pacing {}{}, excitation {}, {} scheduled fault(s), duration {} s", name_, pacer_->name(),
               options.max_speed > 0 ? fmt::format(" at most {}x real time", options.max_speed) : "",
               options.excitation, options.faults.size(), duration_s_);
  loop_thread_ = std::make_unique<runtime::LoopThread>("loop-" + name_, ctx.realtime,
                                                       [this](const std::atomic<bool>& stop) { run_loop(stop); });
}

PlantNode::~PlantNode() { loop_thread_.reset(); }

// Lock-step only: frame 1 is worth sending once someone can read it and
// someone can answer (resends of it are ignored by sensing once it has it).
void PlantNode::wait_for_peers(const std::atomic<bool>& stop) {
  const std::uint64_t deadline = runtime::monotonic_ns() + peer_wait_ns_;
  while (!stop && runtime::monotonic_ns() < deadline) {
    if (frame_writer_->matched_readers() >= 1 && currents_reader_->status().matched_writers >= 1) return;
    runtime::wait_for_shutdown(std::chrono::milliseconds(20));
  }
}

void PlantNode::run_loop(const std::atomic<bool>& stop) {
  BusIo io(*this, stop);
  try {
    if (lockstep_) wait_for_peers(stop);
    for (;;) {
      if (stop) return;
      if (duration_s_ > 0 && sim_.time_s() >= duration_s_ - 1e-9) return finish({});
      after_step(pacer_->step(sim_, io));
    }
  } catch (const StopRequested&) {
  } catch (const std::exception& e) {
    finish(e.what());
  }
}

void PlantNode::after_step(const StepTiming& timing) {
  report_.record(timing.input_ns, timing.done_ns);
  status_.publish(LoopStatus{sim_.status(), mode_, true});
  sim_.take_events(events_scratch_);
  for (auto& e : events_scratch_) events_.push(std::move(e));  // moved: no allocation
  events_scratch_.clear();
}

void PlantNode::finish(const std::string& error) {
  {
    std::lock_guard lock(error_mutex_);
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

void PlantNode::publish_events(std::uint64_t now_ns) {
  msg::Event e;
  while (events_.pop(e)) {
    e.seq = ++event_seq_;
    e.stamp_ns = now_ns;
    e.source = clipped(name_, msg::kEventSourceMax);
    e.text = clipped(e.text, msg::kEventTextMax);
    spdlog::log(e.severity >= msg::Severity::kError ? spdlog::level::err : spdlog::level::warn, "{}: event {} {}",
                name_, e.code, e.text);
    event_writer_->write(e);
  }
}

void PlantNode::housekeeping(std::uint64_t now_ns) {
  const LoopStatus& s = status_.latest();
  std::optional<std::string> error;
  {
    std::lock_guard lock(error_mutex_);
    error = error_;
  }
  publish_events(now_ns);
  if (now_ns - last_truth_ns_ >= kTruthPeriodNs) {
    truth_detail_ = summary(s.plant);
    last_truth_ns_ = now_ns;
    spdlog::debug("{}: truth {}", name_, truth_detail_);
  }
  msg::ComponentState state = msg::ComponentState::kNominal;
  if (error) state = msg::ComponentState::kFault;
  else if (!s.started) state = msg::ComponentState::kStarting;
  else if (s.plant.fault_bits != 0) state = msg::ComponentState::kDegraded;
  auto& health = report_.health();
  health.set_state(state, clipped(error ? *error : truth_detail_, msg::kDetailMax));
  health.set_mode(s.mode);
  health.set_faults(s.plant.fault_bits, fault_codes(s.plant.fault_bits));
  health.set_coil_health(s.plant.coil_health_mask);
  report_.publish(now_ns);
}

void PlantNode::stop(std::uint64_t now_ns) {
  if (loop_thread_) loop_thread_->stop();
  housekeeping(now_ns);  // the last events and truth
  report_.report_stopping(now_ns);
}

}  // namespace mvip::plant
