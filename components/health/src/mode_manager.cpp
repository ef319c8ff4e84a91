// ModeManager: goals, deadlines, emergency lock, state and events.
#include "mvip/health/mode_manager.hpp"

#include <sstream>
#include <stdexcept>

#include "mvip/health/mode_rules.hpp"

namespace mvip::health {

using msg::AckStage;
using msg::Mode;

namespace {

void require_positive(double v, const char* name) {
  if (!(v > 0.0)) throw std::invalid_argument(std::string("ModeManagerConfig: ") + name + " must be > 0");
}

const ModeManagerConfig& validated(const ModeManagerConfig& c) {
  require_positive(c.settled.position_m, "settled.position_m");
  require_positive(c.settled.angle_rad, "settled.angle_rad");
  require_positive(c.settled.velocity_mps, "settled.velocity_mps");
  require_positive(c.settled.rate_radps, "settled.rate_radps");
  if (!(c.settled.hold_s >= 0.0)) throw std::invalid_argument("ModeManagerConfig: settled.hold_s must be >= 0");
  if (!(c.settled.exit_factor >= 1.0)) throw std::invalid_argument("ModeManagerConfig: settled.exit_factor must be >= 1");
  if (!(c.settled.exit_persist_s >= 0.0)) throw std::invalid_argument("ModeManagerConfig: settled.exit_persist_s must be >= 0");
  if (!(c.settled.motion_cutoff_hz >= 0.0)) throw std::invalid_argument("ModeManagerConfig: settled.motion_cutoff_hz must be >= 0");
  require_positive(c.settled.max_excursion_m, "settled.max_excursion_m");
  require_positive(c.settled.shaken_accel_rms_mps2, "settled.shaken_accel_rms_mps2");
  require_positive(c.settled.shake_window_s, "settled.shake_window_s");
  if (!(c.lift_off_follow_s >= 0.0)) throw std::invalid_argument("ModeManagerConfig: lift_off_follow_s must be >= 0");
  const auto& t = c.timeouts;
  for (auto [v, name] : {std::pair{t.levitate_s, "timeouts.levitate_s"}, {t.isolate_s, "timeouts.isolate_s"},
                         {t.calibrate_s, "timeouts.calibrate_s"}, {t.lock_s, "timeouts.lock_s"}}) {
    require_positive(v, name);
    if (v > t.max_timeout_s) {
      throw std::invalid_argument(std::string("ModeManagerConfig: ") + name + " exceeds timeouts.max_timeout_s");
    }
  }
  return c;
}

const char* yes_no(bool b) { return b ? "yes" : "no"; }

}  // namespace

ModeManager::ModeManager(ModeManagerConfig config, std::uint64_t start_ns)
    : config_(validated(config)), stamp_ns_(start_ns), settle_(config.settled) {}

std::vector<msg::CommandAck> ModeManager::update(const PlatformObservation& obs, std::uint64_t now_ns) {
  last_obs_ = obs;
  if (!obs.fault_active) fault_cleared_ = true;
  track_lift_off(obs, now_ns);
  settle_.observe(obs, now_ns);
  std::vector<msg::CommandAck> acks;
  check_goal(now_ns, acks);
  check_deadline(now_ns, acks);
  return acks;
}

// The lift-off's stator following (control) has faded out once the floater
// has been lifted off lift_off_follow_s of platform time; a settle hold begun while it still
// followed proves nothing about the free floater, so it restarts then.
void ModeManager::track_lift_off(const PlatformObservation& obs, std::uint64_t now_ns) {
  if (!obs.lifted_off) {
    lifted_off_since_s_.reset();
    following_faded_ = false;
    return;
  }
  // The platform's clock (frames) when the observation has it, else health's own.
  const double now_s = obs.platform_s >= 0.0 ? obs.platform_s : static_cast<double>(now_ns) * 1e-9;
  if (!lifted_off_since_s_ || now_s < *lifted_off_since_s_) lifted_off_since_s_ = now_s;
  if (!following_faded_ && now_s - *lifted_off_since_s_ >= config_.lift_off_follow_s) {
    following_faded_ = true;
    settle_.reset();
  }
}

void ModeManager::check_goal(std::uint64_t now_ns, std::vector<msg::CommandAck>& acks) {
  const auto& o = last_obs_;
  // LOCKING holds the centre until the clamps close; LOCKED then switches
  // the coils off, and the LOCK completes once they are.
  if (mode_ == Mode::kLocking && o.clamped) {
    locking_deadline_ns_.reset();
    set_mode(Mode::kLocked, now_ns);
  }
  if (!active_) return;
  switch (mode_) {
    case Mode::kLocked:
      if (o.clamped && o.coils_off) acks.push_back(finish(AckStage::kCompleted, now_ns));
      break;
    case Mode::kLevitate:  // LEVITATE, or a converged CALIBRATE handing back (below)
      if (o.lifted_off && following_faded_ && settle_.settled()) acks.push_back(finish(AckStage::kCompleted, now_ns));
      break;
    case Mode::kIsolate:
      if (o.compensation_active && settle_.settled()) acks.push_back(finish(AckStage::kCompleted, now_ns));
      break;
    case Mode::kCalibrate:
      if (o.calibration == CalibrationProgress::kConverged) {
        // The sweep leaves the floater off centre: the command completes once
        // LEVITATE has brought it back and it is settled, so that the ISOLATE
        // an operator sends next is accepted first time.
        settle_.reset();
        set_mode(Mode::kLevitate, now_ns);
      } else if (o.calibration == CalibrationProgress::kAborted) {
        set_mode(Mode::kLevitate, now_ns);
        acks.push_back(finish(AckStage::kFailed, now_ns, "calibration aborted: " + o.calibration_detail));
      }
      break;
    default: break;
  }
}

// A command past its deadline FAILS; the mode then falls back to the nearest
// safe mode: LEVITATE -> LOCKING, ISOLATE/CALIBRATE -> LEVITATE, LOCKING -> EMERGENCY_LOCKED.
void ModeManager::check_deadline(std::uint64_t now_ns, std::vector<msg::CommandAck>& acks) {
  if (active_ && now_ns >= active_->deadline_ns) {
    const Mode requested = active_->cmd.requested_mode;
    std::ostringstream why;
    why << command_name(requested) << " goal not reached within " << timeout_for(active_->cmd) << " s ("
        << goal_progress() << ")";
    acks.push_back(finish(AckStage::kFailed, now_ns, why.str()));
    if (requested == Mode::kLevitate) enter_locking(now_ns);
    if (requested == Mode::kIsolate || requested == Mode::kCalibrate) set_mode(Mode::kLevitate, now_ns);
    if (requested == Mode::kLocked) enter_emergency("controlled lock timed out: " + why.str(), now_ns);
    return;
  }
  if (!active_ && locking_deadline_ns_ && now_ns >= *locking_deadline_ns_) {
    enter_emergency("controlled lock after a failed LEVITATE timed out", now_ns);
  }
}

std::string ModeManager::goal_progress() const {
  const auto& o = last_obs_;
  std::ostringstream s;
  // Terse: CommandAck.reason holds 200 characters, and the slow motion the
  // settle bands judge is what an operator needs when "settled: no".
  s.precision(3);
  s << "lifted off: " << yes_no(o.lifted_off) << ", settled: " << yes_no(settle_.settled());
  if (o.estimate_valid) {
    const auto& slow = settle_.slow_motion();
    s << " (" << (settle_.judging_slow_motion() ? "shaken" : "quiet") << " stator; slow " << slow.pose.head<3>().cwiseAbs().maxCoeff() * 1e6 << " um "
      << slow.pose.tail<3>().cwiseAbs().maxCoeff() * 1e3 << " mrad " << slow.velocity.head<3>().cwiseAbs().maxCoeff() * 1e3
      << " mm/s " << slow.velocity.tail<3>().cwiseAbs().maxCoeff() * 1e3 << " mrad/s)";
  }
  s << ", compensation: " << yes_no(o.compensation_active) << ", clamped: " << yes_no(o.clamped)
    << ", coils off: " << yes_no(o.coils_off) << ", lift-off following faded: " << yes_no(following_faded_);
  if (o.estimate_valid) {
    s << ", |pos| " << o.pose.head<3>().cwiseAbs().maxCoeff() * 1e3 << " mm, |vel| "
      << o.velocity.head<3>().cwiseAbs().maxCoeff() * 1e3 << " mm/s";
  }
  return s.str();
}

std::vector<msg::CommandAck> ModeManager::order_emergency_lock(const std::string& reason, std::uint64_t now_ns) {
  std::vector<msg::CommandAck> acks;
  fault_cleared_ = false;
  emergency_reason_ = reason;
  if (active_) acks.push_back(finish(AckStage::kFailed, now_ns, "emergency lock: " + reason));
  if (mode_ != Mode::kEmergencyLocked) enter_emergency(reason, now_ns);
  return acks;
}

void ModeManager::set_coil_health(std::uint8_t mask, std::uint64_t now_ns) {
  if (mask == coil_mask_) return;
  coil_mask_ = mask;
  touch(now_ns);
}

msg::CommandAck ModeManager::finish(AckStage stage, std::uint64_t now_ns, const std::string& reason) {
  const msg::ModeCommand cmd = active_->cmd;
  active_.reset();
  touch(now_ns);
  return ack(cmd, stage, now_ns, reason);
}

void ModeManager::enter_locking(std::uint64_t now_ns) {
  if (!last_obs_.controllable) {
    enter_emergency("platform uncontrollable: emergency lock instead of a controlled return", now_ns);
    return;
  }
  const auto lock_ns = static_cast<std::uint64_t>(config_.timeouts.lock_s * 1e9);
  locking_deadline_ns_ = now_ns + lock_ns;
  set_mode(Mode::kLocking, now_ns);
}

void ModeManager::enter_emergency(const std::string& reason, std::uint64_t now_ns) {
  fault_cleared_ = false;
  emergency_reason_ = reason;
  locking_deadline_ns_.reset();
  settle_.reset();
  set_mode(Mode::kEmergencyLocked, now_ns);
  emit(msg::Severity::kCritical, 400, "emergency lock: " + reason, now_ns);
}

void ModeManager::set_mode(Mode mode, std::uint64_t now_ns) {
  if (mode == mode_) return;
  emit(msg::Severity::kInfo, 100, std::string("mode ") + msg::to_string(mode_) + " -> " + msg::to_string(mode),
       now_ns);
  mode_ = mode;
  touch(now_ns);
}

void ModeManager::touch(std::uint64_t now_ns) {
  ++seq_;
  stamp_ns_ = now_ns;
}

void ModeManager::emit(msg::Severity severity, std::uint32_t code, const std::string& text, std::uint64_t now_ns) {
  msg::Event e;
  e.seq = ++event_seq_;
  e.stamp_ns = now_ns;
  e.severity = severity;
  e.source = "health";
  e.code = code;
  e.text = text.substr(0, msg::kEventTextMax);
  events_.push_back(std::move(e));
}

msg::ModeState ModeManager::state() const {
  msg::ModeState s;
  s.seq = seq_;
  s.stamp_ns = stamp_ns_;
  s.mode = mode_;
  s.coil_health_mask = coil_mask_;
  s.active_command_id = active_ ? active_->cmd.command_id : 0;
  return s;
}

std::optional<std::uint64_t> ModeManager::deadline_ns() const {
  if (active_) return active_->deadline_ns;
  return locking_deadline_ns_;
}

std::vector<msg::Event> ModeManager::take_events() {
  std::vector<msg::Event> out;
  out.swap(events_);
  return out;
}

}  // namespace mvip::health
