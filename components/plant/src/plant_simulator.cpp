#include "mvip/plant/plant_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace mvip::plant {
namespace {

constexpr std::size_t kMaxPendingEvents = 256;  // a flood of bounces must not grow memory
const char* kAxisNames[core::kDof] = {"x", "y", "z", "rx", "ry", "rz"};

core::PlatformConfig with_gravity(core::PlatformConfig p, const std::optional<bool>& gravity) {
  if (gravity) p.gravity_on = *gravity;
  return p;
}

std::uint64_t watchdog_frames(double timeout_s, double period_s) {
  if (!std::isfinite(timeout_s) || timeout_s <= 0)
    throw std::invalid_argument("plant: watchdog_timeout_s must be > 0, got " + std::to_string(timeout_s));
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(timeout_s / period_s)));
}

std::vector<ScheduledFault> sorted(std::vector<ScheduledFault> faults) {
  std::stable_sort(faults.begin(), faults.end(),
                   [](const auto& a, const auto& b) { return a.at_s < b.at_s; });
  return faults;
}

}  // namespace

std::string summary(const PlantStatus& s) {
  const core::Vec6 p = s.relative.as_vector();
  char buf[msg::kDetailMax + 1];
  std::snprintf(buf, sizeof buf, "%s lift=%d c=%llu t=%.3f pose=%.2e,%.2e,%.2e,%.2e,%.2e,%.2e",
                s.locked ? "locked" : "free", s.lifted_off ? 1 : 0,
                static_cast<unsigned long long>(s.contacts), s.time_s, p[0], p[1], p[2], p[3], p[4], p[5]);
  return buf;  // snprintf truncates at kDetailMax
}

PlantSimulator::PlantSimulator(const core::PlatformConfig& platform, const PlantSimulatorConfig& config)
    : period_s_(1.0 / platform.control.loop_rate_hz),
      watchdog_frames_(watchdog_frames(config.watchdog_timeout_s, period_s_)),
      capture_(config.capture),
      model_(with_gravity(platform, config.gravity)),
      sensors_(with_gravity(platform, config.gravity), config.seed),
      schedule_(sorted(config.faults)),
      source_id_(config.source_id),
      dwell_frames_(static_cast<std::uint64_t>(std::llround(std::max(0.0, config.capture.dwell_s) / period_s_))) {
  model_.set_excitation(core::make_excitation(config.excitation));
  for (const auto& f : schedule_) {
    if (f.index < 0 || f.index >= (f.target == ScheduledFault::Target::kCoil ? core::kCoils : core::kSensorChannels))
      throw std::invalid_argument("plant: fault '" + f.spec + "' has an index out of range");
  }
  events_.reserve(kMaxPendingEvents);
  engage_lock();
}

void PlantSimulator::engage_lock() {
  model_.engage_lock();
  locked_ = true;
}

msg::SensorFrame PlantSimulator::next_frame() {
  apply_due_faults();
  model_.advance(period_s_);
  ++frames_;
  check_watchdog();
  if (capturing_ && !locked_) capture_if_held(model_.state());
  const core::PlantState truth = model_.state();
  collect_contacts();
  const core::SensorSample sample = sensors_.sample(truth);
  msg::SensorFrame frame;
  frame.seq = frames_;
  frame.psd = sample.psd;
  frame.floater_accel = sample.floater_accel;
  frame.stator_accel = sample.stator_accel;
  frame.valid_mask = static_cast<std::uint16_t>(sample.valid.to_ulong());
  frame.source_id = source_id_;
  return frame;
}

void PlantSimulator::apply(const msg::CoilCurrents& currents) {
  if (!currents.current.allFinite()) throw std::invalid_argument("plant: CoilCurrents.current is not finite");
  last_command_frame_ = frames_;
  if (!watchdog_tripped_) model_.set_currents(currents.current);
}

void PlantSimulator::capture_if_held(const core::PlantState& truth) {
  const core::Vec6 p = truth.relative.as_vector();
  const core::Vec6& v = truth.relative_rates;
  const bool inside = p.head<3>().cwiseAbs().maxCoeff() <= capture_.position_m &&
                      p.tail<3>().cwiseAbs().maxCoeff() <= capture_.angle_rad &&
                      v.head<3>().cwiseAbs().maxCoeff() <= capture_.velocity_mps &&
                      v.tail<3>().cwiseAbs().maxCoeff() <= capture_.rate_radps;
  inside_frames_ = inside ? inside_frames_ + 1 : 0;
  if (inside_frames_ > dwell_frames_) engage_lock();
}

void PlantSimulator::set_mode(msg::Mode mode) {
  if (mode != msg::Mode::kLocking) inside_frames_ = 0;  // each LOCKING dwells afresh
  capturing_ = mode == msg::Mode::kLocking;
  if (capturing_) return;
  const bool lock_mode = mode == msg::Mode::kLocked || mode == msg::Mode::kEmergencyLocked;
  if (lock_mode) {
    if (!locked_) engage_lock();
    watchdog_tripped_ = false;  // the mode manager has taken the platform back: re-armed
    return;
  }
  if (!locked_ || watchdog_tripped_) return;
  model_.release_lock();
  locked_ = false;
  last_command_frame_ = frames_;  // the watchdog counts from the release at the latest
  contact_since_release_ = false;
}

void PlantSimulator::apply_due_faults() {
  const double now = time_s();
  while (next_fault_ < schedule_.size() && schedule_[next_fault_].at_s <= now + 1e-9) {
    const ScheduledFault& f = schedule_[next_fault_++];
    if (f.target == ScheduledFault::Target::kCoil) {
      model_.set_coil_fault(f.index, f.coil);
      coil_health_.reset(static_cast<std::size_t>(f.index));
    } else {
      sensors_.set_channel_fault(f.index, f.sensor);
      sensor_fault_active_ = true;
    }
    raise(msg::Severity::kWarning, kEventFaultInjected, "fault injected: " + f.spec);
  }
}

void PlantSimulator::check_watchdog() {
  if (watchdog_tripped_ || locked_) return;
  if (frames_ - last_command_frame_ < watchdog_frames_) return;
  watchdog_tripped_ = true;
  model_.set_currents(core::Vec8::Zero());
  engage_lock();
  char text[96];
  std::snprintf(text, sizeof text, "watchdog: no coil currents for %.1f ms while levitated; coils off, lock engaged",
                static_cast<double>(frames_ - last_command_frame_) * period_s_ * 1e3);
  raise(msg::Severity::kCritical, kEventWatchdog, text);
}

void PlantSimulator::collect_contacts() {
  for (const core::ContactEvent& c : model_.take_contacts()) {
    ++contacts_;
    contact_since_release_ = true;
    char text[120];
    std::snprintf(text, sizeof text, "end-stop contact on %s (%s stop) at t=%.4f s, penetration %.3g",
                  kAxisNames[c.axis], c.direction > 0 ? "+" : "-", c.time_s, c.penetration);
    raise(msg::Severity::kError, kEventContact, text);
  }
}

void PlantSimulator::raise(msg::Severity severity, std::uint32_t code, std::string text) {
  if (events_.size() >= kMaxPendingEvents) return;
  msg::Event e;
  e.severity = severity;
  e.code = code;
  e.text = std::move(text);
  events_.push_back(std::move(e));
}

void PlantSimulator::take_events(std::vector<msg::Event>& out) {
  for (auto& e : events_) out.push_back(std::move(e));
  events_.clear();
}

PlantStatus PlantSimulator::status() const {
  const core::PlantState s = model_.state();
  PlantStatus st;
  st.time_s = time_s();
  st.frames = frames_;
  st.locked = s.locked;
  st.lifted_off = !s.locked && s.in_contact.none();
  st.watchdog_tripped = watchdog_tripped_;
  st.contacts = contacts_;
  st.coil_health_mask = static_cast<std::uint8_t>(coil_health_.to_ulong());
  st.relative = s.relative;
  if (watchdog_tripped_) st.fault_bits |= kFaultWatchdog;
  if (contact_since_release_) st.fault_bits |= kFaultContact;
  if (coil_health_ != core::all_coils_healthy() || sensor_fault_active_) st.fault_bits |= kFaultInjected;
  return st;
}

}  // namespace mvip::plant
