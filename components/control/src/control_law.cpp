#include "mvip/control/control_law.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mvip::control {

using msg::Mode;

namespace {

const ControlLawConfig& validated(const ControlLawConfig& c) {
  if (!(std::isfinite(c.telemetry_rate_hz) && c.telemetry_rate_hz > 0.0)) {
    throw std::invalid_argument("ControlLawConfig: telemetry_rate_hz must be finite and > 0");
  }
  if (!(c.max_rectification_condition >= 1.0)) {
    throw std::invalid_argument("ControlLawConfig: max_rectification_condition must be >= 1");
  }
  return c;
}

bool is_locked(Mode m) { return m == Mode::kLocked || m == Mode::kEmergencyLocked; }

const char* non_finite_field(const msg::StateEstimate& e) {
  if (!e.pose.allFinite()) return "pose is not finite";
  if (!e.velocity.allFinite()) return "velocity is not finite";
  if (!e.floater_accel.allFinite()) return "floater_accel is not finite";
  return nullptr;
}

}  // namespace

ControlLaw::ControlLaw(const core::PlatformConfig& platform, const ControlLawConfig& config)
    : controller_(platform.control, platform.mass_kg, platform.inertia_kgm2),
      linearisation_(platform),
      setpoints_(config.setpoint),
      sweep_(config.sweep),
      excitation_(config.excitation, platform.mass_kg, platform.inertia_kgm2),
      approach_(config.approach, 1.0 / platform.control.loop_rate_hz),
      config_(validated(config)),
      mass_kg_(platform.mass_kg),
      telemetry_period_ns_(static_cast<std::uint64_t>(std::llround(1e9 / config.telemetry_rate_hz))),
      frame_period_ns_(static_cast<std::uint64_t>(std::llround(1e9 / platform.control.loop_rate_hz))) {
  controller_.set_mode(core::ControlMode::kLevitate);
}

void ControlLaw::set_mode_state(const msg::ModeState& state) {
  mode_ = state.mode;
  mode_known_ = true;
  coil_mask_ = state.coil_health_mask;
  // Acceleration compensation only in ISOLATE (operations.md, "States").
  controller_.set_mode(mode_ == Mode::kIsolate ? core::ControlMode::kIsolate : core::ControlMode::kLevitate);
}

RectificationOutcome ControlLaw::apply_calibration(const msg::CalibrationResult& result) {
  std::ostringstream why;
  why << "calibration run " << result.run_id << ": ";
  const auto refuse = [&](const std::string& reason) {
    ++counters_.rectifications_refused;
    return RectificationOutcome{false, why.str() + reason};
  };
  if (!result.converged) return refuse("not converged");
  if (!result.rectification.allFinite()) return refuse("rectification is not finite");
  const Eigen::JacobiSVD<core::Mat6> svd(result.rectification);
  const auto& s = svd.singularValues();
  const double condition = s(0) / s(core::kDof - 1);
  if (!(s(core::kDof - 1) > 0.0) || !(condition <= config_.max_rectification_condition)) {
    std::ostringstream c;
    c << "rectification condition number " << condition << " exceeds " << config_.max_rectification_condition;
    return refuse(c.str());
  }
  controller_.set_rectification(result.rectification);
  ++counters_.rectifications_applied;
  return {true, {}};
}

// Clamped: nothing of the last floating period may reach the next one.
void ControlLaw::reset_running_state() {
  armed_ = false;  // the next floating step restarts the loops from rest
  sweeping_ = false;
  setpoints_ = SetpointProgram(config_.setpoint);
  approach_.on_locked();
}

bool ControlLaw::accept_seq(std::uint64_t seq) {
  if (!have_seq_ || seq > last_seq_) {
    have_seq_ = true;
    last_seq_ = seq;
    return true;
  }
  if (last_seq_ - seq > config_.restart_window) {  // sensing restarted: follow it
    ++counters_.restarts;
    last_seq_ = seq;
    return true;
  }
  return false;
}

// Time into the current CALIBRATE run: the sweep and the wrench chirp share it.
double ControlLaw::calibration_time_s(std::uint64_t frame_ns) const {
  return frame_ns > sweep_start_ns_ ? static_cast<double>(frame_ns - sweep_start_ns_) * 1e-9 : 0.0;
}

core::Pose ControlLaw::setpoint_at(std::uint64_t stamp_ns) {
  const core::Pose base = setpoints_.at(mode_, static_cast<double>(stamp_ns) * 1e-9);
  if (mode_ != Mode::kCalibrate) {
    sweeping_ = false;
    return base;
  }
  if (!sweeping_) {  // a new run starts at phase 0, at the centre
    sweeping_ = true;
    sweep_start_ns_ = stamp_ns;
  }
  return core::Pose::from_vector(base.as_vector() + sweep_.at(calibration_time_s(stamp_ns)));
}

StepOutcome ControlLaw::step(const msg::StateEstimate& estimate, std::uint64_t now_ns, msg::WrenchCommand& out) {
  if (!accept_seq(estimate.seq)) {
    ++counters_.ignored;
    return StepOutcome::kIgnored;
  }
  if (const char* why = non_finite_field(estimate)) {
    ++counters_.rejected;
    last_rejection_ = why;
    last_step_rejected_ = true;
    return StepOutcome::kRejected;
  }
  last_step_rejected_ = false;
  approach_.observe_stator(estimate.stator_accel);
  core::Vec6 wrench = core::Vec6::Zero();
  StepOutcome outcome = StepOutcome::kZeroLocked;
  if (is_locked(mode_)) {
    reset_running_state();
    ++counters_.zero_locked;
  } else {
    const core::Pose measured = core::Pose::from_vector(estimate.pose);
    if (!armed_) {  // bumpless lift-off: integrators and filters from rest at the clamped pose
      controller_.reset(measured);
      armed_ = true;
    }
    // Rotational accelerations are not measured (one triaxial accelerometer
    // per body): their compensation input is 0.
    core::Vec6 accel;
    accel << estimate.floater_accel, core::Vec3::Zero();
    // Setpoints run on the platform's clock, the frame count, not on the
    // stamps: in lock-step the stamps are wall time at whatever speed the
    // machine runs, and a sweep or circle timed by them would not be the one
    // the physics sees (nor the same twice). In real time the two agree.
    const std::uint64_t frame_ns = estimate.sensor_seq * frame_period_ns_;
    const bool locking = mode_ == Mode::kLocking;
    const core::Pose reference = approach_.setpoint(locking, setpoint_at(frame_ns));
    core::Vec6 virtual_wrench = controller_.step(reference, measured, accel);
    approach_.follow(locking);  // a lift-off's following fades out; LOCKING's fades in
    virtual_wrench.head<3>() += approach_.feed_forward(mass_kg_);
    wrench = linearisation_.command_wrench(virtual_wrench, estimate.pose, estimate.velocity);
    if (sweeping_) wrench += excitation_.at(calibration_time_s(frame_ns));  // in the WrenchCommand: the RLS regressor sees it
    outcome = StepOutcome::kCommanded;
    ++counters_.commanded;
  }
  out.seq = ++seq_;
  out.stamp_ns = now_ns;
  out.wrench = wrench;
  out.pose = estimate.pose;
  out.mode = mode_;
  out.sensor_seq = estimate.sensor_seq;
  out.sensor_stamp_ns = estimate.stamp_ns;
  last_estimate_ = estimate;
  last_command_ = out;
  schedule_telemetry(estimate.stamp_ns);
  return outcome;
}

// Due every telemetry period on the estimates' own stamps; the schedule
// advances by whole periods so the mean rate is exact, and re-syncs after a
// gap or a stamp that went backwards (a restarted sensing).
void ControlLaw::schedule_telemetry(std::uint64_t stamp_ns) {
  const std::uint64_t period = telemetry_period_ns_;
  const bool resync = !telemetry_scheduled_ || stamp_ns >= next_telemetry_ns_ + period ||
                      stamp_ns + period < next_telemetry_ns_;
  if (resync) {
    next_telemetry_ns_ = stamp_ns + period;
    telemetry_scheduled_ = true;
    telemetry_pending_ = true;
  } else if (stamp_ns >= next_telemetry_ns_) {
    next_telemetry_ns_ += period;
    telemetry_pending_ = true;
  }
}

bool ControlLaw::take_telemetry(const msg::LoopStatistics& loop, msg::PlatformTelemetry& out) {
  if (!telemetry_pending_) return false;
  telemetry_pending_ = false;
  out.seq = ++telemetry_seq_;
  out.stamp_ns = last_command_.stamp_ns;
  out.mode = mode_;
  out.pose = last_estimate_.pose;
  out.velocity = last_estimate_.velocity;
  out.floater_accel = last_estimate_.floater_accel;
  out.stator_accel = last_estimate_.stator_accel;
  out.wrench = last_command_.wrench;
  out.current = currents_;
  out.power_w = currents_.squaredNorm() * kCoilResistanceOhm;
  out.coil_health_mask = coil_mask_;
  out.loop = loop;
  return true;
}

ControlHealth ControlLaw::assess() const {
  if (!have_seq_) return {msg::ComponentState::kStarting, "waiting for mvip/state_estimate"};
  if (!mode_known_) return {msg::ComponentState::kStarting, "waiting for mvip/mode_state (zero wrench)"};
  if (last_step_rejected_) {
    return {msg::ComponentState::kDegraded, std::string("last state estimate rejected: ") + last_rejection_};
  }
  return {msg::ComponentState::kNominal, {}};
}

}  // namespace mvip::control
