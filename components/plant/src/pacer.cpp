#include "mvip/plant/pacer.hpp"

#include <algorithm>

namespace mvip::plant {
namespace {

// Behind by more than this many intervals: re-anchor (Beat).
constexpr std::uint64_t kMaxLagPeriods = 10;

void apply_mode(PlantSimulator& sim, PacerIo& io) {
  if (const auto mode = io.take_mode()) sim.set_mode(*mode);
}

}  // namespace

Beat::Beat(std::uint64_t interval_ns) : interval_ns_(interval_ns) {
  if (interval_ns == 0) throw std::invalid_argument("pacer: the frame interval must be > 0");
}

std::uint64_t Beat::wait(PacerIo& io) {
  if (next_ns_ == 0) next_ns_ = io.now_ns() + interval_ns_;
  io.sleep_until(next_ns_);
  return next_ns_;
}

void Beat::advance(std::uint64_t now_ns) {
  next_ns_ += interval_ns_;
  if (now_ns > next_ns_ + kMaxLagPeriods * interval_ns_) {
    next_ns_ = now_ns + interval_ns_;
    ++overruns_;
  }
}

RealtimePacer::RealtimePacer(std::uint64_t period_ns) : beat_(period_ns) {}

StepTiming RealtimePacer::step(PlantSimulator& sim, PacerIo& io) {
  const std::uint64_t due = beat_.wait(io);
  apply_mode(sim, io);
  if (const auto currents = io.take_currents()) sim.apply(*currents);
  msg::SensorFrame frame = sim.next_frame();
  frame.stamp_ns = io.now_ns();
  io.publish(frame);
  beat_.advance(io.now_ns());
  return {due, frame.stamp_ns};
}

LockstepPacer::LockstepPacer(const LockstepConfig& config) : config_(config) {
  if (config.resend_after_ns == 0 || config.give_up_after_ns == 0 || config.first_answer_within_ns == 0)
    throw std::invalid_argument("LockstepPacer: resend_after_ns, give_up_after_ns and first_answer_within_ns must be > 0");
  if (config.resend_after_ns > config.give_up_after_ns)
    throw std::invalid_argument("LockstepPacer: resend_after_ns must not exceed give_up_after_ns");
  if (config.min_frame_interval_ns > 0) beat_.emplace(config.min_frame_interval_ns);
}

StepTiming LockstepPacer::step(PlantSimulator& sim, PacerIo& io) {
  if (beat_) beat_->wait(io);
  apply_mode(sim, io);
  msg::SensorFrame frame = sim.next_frame();
  frame.stamp_ns = io.now_ns();
  io.publish(frame);
  await_answer(sim, io, frame);
  const std::uint64_t done = io.now_ns();
  if (beat_) beat_->advance(done);
  return {frame.stamp_ns, done};
}

void LockstepPacer::await_answer(PlantSimulator& sim, PacerIo& io, const msg::SensorFrame& frame) {
  const std::uint64_t start = frame.stamp_ns;
  const std::uint64_t bound = answered_once_ ? config_.give_up_after_ns : config_.first_answer_within_ns;
  std::uint64_t last_sent = start;
  for (;;) {
    if (const auto currents = io.take_currents(); currents && currents->sensor_seq == frame.seq) {
      sim.apply(*currents);
      answered_once_ = true;
      return;
    }
    const std::uint64_t now = io.now_ns();
    if (now - start >= bound)
      throw PacingError("lock-step: no CoilCurrents with sensor_seq " + std::to_string(frame.seq) + " within " +
                        std::to_string(bound / 1'000'000) + " ms (" + std::to_string(resends_) +
                        " resends so far); is allocation running?");
    if (now - last_sent >= config_.resend_after_ns) {
      io.publish(frame);  // unchanged: same seq, same stamp, same values
      ++resends_;
      last_sent = now;
    }
    io.wait_for_currents(std::min(last_sent + config_.resend_after_ns, start + bound));
  }
}

std::unique_ptr<Pacer> make_pacer(const std::string& pacing, std::uint64_t period_ns, const LockstepConfig& lockstep) {
  if (pacing == "realtime") return std::make_unique<RealtimePacer>(period_ns);
  if (pacing == "lockstep") return std::make_unique<LockstepPacer>(lockstep);
  throw std::invalid_argument("--pacing must be 'realtime' or 'lockstep', got '" + pacing + "'");
}

}  // namespace mvip::plant
