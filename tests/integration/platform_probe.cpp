#include "platform_probe.hpp"

#include <cmath>
#include <thread>

#include "mvip/core/tone_fit.hpp"

namespace mvip::integration {

using Clock = std::chrono::steady_clock;

PlatformProbe::PlatformProbe(const std::string& stack, std::uint32_t domain) {
  auto config = bus::default_participant_config("it_probe", stack);
  config.domain_id = domain;
  participant_ = bus::create_participant(config);
  mode_reader_ = participant_->create_reader(bus::topics::kModeState);
  event_reader_ = participant_->create_reader(bus::topics::kEvent);
  estimate_reader_ = participant_->create_reader(bus::topics::kStateEstimate);
  health_reader_ = participant_->create_reader(bus::topics::kHealthStatus);
}

void PlatformProbe::drain() {
  std::vector<msg::ModeState> states;
  mode_reader_->take_data(states);
  if (!states.empty()) mode_ = states.back();
  event_reader_->take_data(events_);
}

std::optional<msg::ModeState> PlatformProbe::mode_state() {
  drain();
  return mode_;
}

bool PlatformProbe::wait_for_mode(msg::Mode mode, std::chrono::milliseconds timeout) {
  const auto until = Clock::now() + timeout;
  while (Clock::now() < until) {
    drain();
    if (mode_ && mode_->mode == mode) return true;
    mode_reader_->wait(std::chrono::milliseconds(20));
  }
  return false;
}

std::vector<msg::StateEstimate> PlatformProbe::collect_estimates(std::size_t frames,
                                                                 std::chrono::milliseconds wall_bound) {
  std::vector<msg::StateEstimate> discard;
  estimate_reader_->take_data(discard, 100000);  // only from now on
  std::vector<msg::StateEstimate> out;
  out.reserve(frames);
  const auto until = Clock::now() + wall_bound;
  while (out.size() < frames && Clock::now() < until) {
    if (estimate_reader_->wait(std::chrono::milliseconds(20))) estimate_reader_->take_data(out, frames - out.size());
  }
  return out;
}

bool PlatformProbe::wait_for_health(const std::string& component, std::uint32_t fault_bits,
                                    std::chrono::milliseconds timeout) {
  const auto until = Clock::now() + timeout;
  std::vector<msg::HealthStatus> reports;
  while (Clock::now() < until) {
    reports.clear();
    health_reader_->take_data(reports);
    for (const auto& r : reports) {
      if (r.component_name == component && r.state != msg::ComponentState::kFault && (r.fault_bits & fault_bits) == 0) {
        return true;
      }
    }
    health_reader_->wait(std::chrono::milliseconds(20));
  }
  return false;
}

std::vector<msg::Event> PlatformProbe::events() {
  drain();
  return events_;
}

std::optional<msg::Event> PlatformProbe::wait_for_event(std::uint32_t code, const std::string& text,
                                                        std::chrono::milliseconds timeout) {
  const auto until = Clock::now() + timeout;
  while (true) {
    drain();
    for (const auto& e : events_) {
      if (e.code == code && e.text.find(text) != std::string::npos) return e;
    }
    if (Clock::now() >= until) return std::nullopt;
    event_reader_->wait(std::chrono::milliseconds(20));
  }
}

AxisNoise pose_noise(const std::vector<msg::StateEstimate>& estimates) {
  AxisNoise n{};
  if (estimates.empty()) return n;
  core::Vec6 mean = core::Vec6::Zero();
  for (const auto& e : estimates) mean += e.pose;
  mean /= static_cast<double>(estimates.size());
  core::Vec6 sq = core::Vec6::Zero();
  for (const auto& e : estimates) sq += (e.pose - mean).cwiseAbs2();
  for (int i = 0; i < 6; ++i) n.rms[i] = std::sqrt(sq[i] / static_cast<double>(estimates.size()));
  return n;
}

double max_abs_pose_translation(const std::vector<msg::StateEstimate>& estimates) {
  double m = 0.0;
  for (const auto& e : estimates) m = std::max(m, e.pose.head<3>().cwiseAbs().maxCoeff());
  return m;
}

double acceleration_transmissibility(const std::vector<msg::StateEstimate>& estimates, int axis,
                                     double frequency_hz, double rate_hz) {
  core::ToneFit floater(frequency_hz);
  core::ToneFit stator(frequency_hz);
  for (const auto& e : estimates) {
    const double t = static_cast<double>(e.sensor_seq) / rate_hz;
    floater.add(t, e.floater_accel[axis]);
    stator.add(t, e.stator_accel[axis]);
  }
  return floater.amplitude() / stator.amplitude();
}

}  // namespace mvip::integration
