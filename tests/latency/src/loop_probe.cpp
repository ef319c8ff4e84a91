#include "loop_probe.hpp"

#include <atomic>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "mvip/bus/topics.hpp"
#include "mvip/runtime/clock.hpp"

namespace mvip::latency {

namespace {

using runtime::monotonic_ns;

// Owns the readers; the callbacks stamp arrival first thing, then feed the
// matcher (only once `measuring` is set, so start-up is not counted).
class Probe {
 public:
  Probe(bus::Participant& p, const LoopMatcherConfig& config, std::size_t expected)
      : matcher_(config, expected),
        frames_(p.create_reader(bus::topics::kSensorFrame)),
        answers_(p.create_reader(bus::topics::kCoilCurrents)) {
    frame_buffer_.reserve(256);
    answer_buffer_.reserve(256);
    frames_->on_data_available([this] { on_frames(); });
    answers_->on_data_available([this] { on_answers(); });
  }
  ~Probe() {
    answers_.reset();  // deleting a reader waits for its running callback
    frames_.reset();
  }

  bool wait_first_answer(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!answered_.load()) {
      if (std::chrono::steady_clock::now() >= deadline) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return true;
  }
  void start() { measuring_.store(true); }
  void expire() {
    std::lock_guard lock(mutex_);
    matcher_.expire(monotonic_ns());
  }
  LoopMatcher& finish() {
    measuring_.store(false);
    std::lock_guard lock(mutex_);
    matcher_.finish(monotonic_ns());
    return matcher_;
  }

 private:
  void on_frames() {
    const std::uint64_t now = monotonic_ns();
    std::lock_guard lock(mutex_);
    frame_buffer_.clear();
    frames_->take_data(frame_buffer_);
    if (!measuring_.load()) return;
    for (const auto& f : frame_buffer_) matcher_.on_frame(f.seq, f.stamp_ns, now);
  }
  void on_answers() {
    const std::uint64_t now = monotonic_ns();
    std::lock_guard lock(mutex_);
    answer_buffer_.clear();
    answers_->take_data(answer_buffer_);
    if (!answer_buffer_.empty()) answered_.store(true);
    if (!measuring_.load()) return;
    for (const auto& c : answer_buffer_) matcher_.on_answer(c.sensor_seq, c.sensor_stamp_ns, now);
  }

  std::mutex mutex_;
  LoopMatcher matcher_;
  std::atomic<bool> measuring_{false};
  std::atomic<bool> answered_{false};
  std::vector<msg::SensorFrame> frame_buffer_;
  std::vector<msg::CoilCurrents> answer_buffer_;
  std::unique_ptr<bus::Reader<msg::SensorFrame>> frames_;
  std::unique_ptr<bus::Reader<msg::CoilCurrents>> answers_;
};

}  // namespace

LoopResult run_loop_probe(bus::Participant& participant, const LoopProbeConfig& c) {
  const double seconds = std::chrono::duration<double>(c.duration).count();
  Probe probe(participant, c.matcher, static_cast<std::size_t>(seconds * 2100.0) + 16);
  if (!probe.wait_first_answer(c.first_answer_timeout)) {
    throw std::runtime_error("loop: no CoilCurrents on domain " + std::to_string(participant.config().domain_id) +
                             " within " + std::to_string(c.first_answer_timeout.count()) +
                             " ms; are plant, sensing, control and allocation running?");
  }
  if (c.on_start) c.on_start();
  probe.start();
  const std::uint64_t start = monotonic_ns();
  const std::uint64_t end = start + static_cast<std::uint64_t>(c.duration.count());
  while (monotonic_ns() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    probe.expire();
  }
  const LoopMatcher& m = probe.finish();
  return LoopResult{m.latencies().summarize(), m.counts(), (monotonic_ns() - start) / 1e9, m.latencies().sorted()};
}

}  // namespace mvip::latency
