#include "mvip/calibration/calibration_run.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

namespace mvip::calibration {
namespace {

using msg::Mode;

// PSD channels 0..5 and the floater accelerometer 6..8 must all be valid.
constexpr std::uint16_t kNeededChannels = 0x01FF;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("CalibrationConfig: " + what);
}

const CalibrationConfig& validated(const CalibrationConfig& c) {
  require(c.min_updates >= 1, "min_updates must be >= 1");
  require(std::isfinite(c.max_standard_error) && c.max_standard_error > 0.0, "max_standard_error must be finite and > 0");
  require(std::isfinite(c.max_relative_change) && c.max_relative_change > 0.0, "max_relative_change must be finite and > 0");
  require(std::isfinite(c.max_normalised_residual) && c.max_normalised_residual > 0.0,
          "max_normalised_residual must be finite and > 0");
  require(c.max_condition >= 1.0 && std::isfinite(c.max_condition), "max_condition must be finite and >= 1");
  require(std::isfinite(c.timeout_s) && c.timeout_s > 0.0, "timeout_s must be finite and > 0");
  require(std::isfinite(c.max_translation_m) && c.max_translation_m > 0.0, "max_translation_m must be finite and > 0");
  require(std::isfinite(c.max_angle_rad) && c.max_angle_rad > 0.0, "max_angle_rad must be finite and > 0");
  return c;
}

const char* non_finite_field(const msg::StateEstimate& e) {
  if (!e.pose.allFinite()) return "pose is not finite";
  if (!e.velocity.allFinite()) return "velocity is not finite";
  if (!e.floater_accel.allFinite()) return "floater_accel is not finite";
  return nullptr;
}

const char* non_finite_field(const msg::WrenchCommand& c) {
  if (!c.wrench.allFinite()) return "wrench is not finite";
  if (!c.pose.allFinite()) return "pose is not finite";
  return nullptr;
}

}  // namespace

CalibrationRun::CalibrationRun(const core::PlatformConfig& p, const CalibrationConfig& config)
    : platform_(p),
      config_(validated(config)),
      estimator_(p.mass_kg, p.inertia_kgm2, config.estimator),
      cable_(p.cable, p.mass_kg, false, 0.0),
      rotation_(p.control.loop_rate_hz, config.filter_cutoff_hz, low_pass_stages(config.filter_stages, "CalibrationConfig")),
      regressor_filter_(low_pass_alpha(config.filter_cutoff_hz, p.control.loop_rate_hz, "CalibrationConfig"), config.filter_stages),
      output_filter_(low_pass_alpha(config.filter_cutoff_hz, p.control.loop_rate_hz, "CalibrationConfig"), config.filter_stages) {
  noise_inflation_ = low_pass_noise_inflation(low_pass_alpha(config.filter_cutoff_hz, p.control.loop_rate_hz, "CalibrationConfig"),
                                              config.filter_stages);
  entry_scale_.tail<3>().setConstant(std::sqrt(p.inertia_kgm2.trace() / (3.0 * p.mass_kg)));
  inertia_inverse_.topLeftCorner<3, 3>() = core::Mat3::Identity() / p.mass_kg;
  inertia_inverse_.bottomRightCorner<3, 3>() = p.inertia_kgm2.inverse();
  residual_history_.reserve(msg::kResidualHistoryMax);
}

void CalibrationRun::on_mode_state(const msg::ModeState& state) {
  const bool was_calibrating = mode_ == Mode::kCalibrate;
  mode_ = state.mode;
  if (mode_ == Mode::kCalibrate && !was_calibrating) {
    start_run(state.stamp_ns);
  } else if (mode_ != Mode::kCalibrate && phase_ != RunPhase::kIdle) {
    if (phase_ == RunPhase::kRunning) {  // ended early by the mode manager: no result
      summary_ = "idle; run " + std::to_string(run_id_) + " ended by leaving CALIBRATE";
      last_run_aborted_ = false;
    }
    phase_ = RunPhase::kIdle;
  }
}

void CalibrationRun::start_run(std::uint64_t stamp_ns) {
  ++run_id_;
  ++counters_.runs;
  phase_ = RunPhase::kRunning;
  run_start_stamp_ns_ = stamp_ns;
  have_first_estimate_ = false;
  estimator_.reset();
  rotation_.reset();
  restart_filters();
  commands_.fill(Slot{});
  residual_history_.clear();
  standard_error_at_window_ = INFINITY;
  last_run_aborted_ = false;
}

bool CalibrationRun::accept_seq(bool& have, std::uint64_t& last, std::uint64_t seq) {
  if (have && seq <= last && last - seq <= config_.restart_window) {
    ++counters_.ignored;
    return false;
  }
  have = true;  // newer, or a drop beyond the window: a restarted peer
  last = seq;
  return true;
}

void CalibrationRun::reject(const std::string& why) {
  ++counters_.rejected;
  last_input_rejected_ = true;
  last_rejection_ = why;
}

void CalibrationRun::on_command(const msg::WrenchCommand& c) {
  if (const char* why = non_finite_field(c)) return reject("wrench command " + std::to_string(c.seq) + ": " + why);
  if (!accept_seq(have_command_seq_, last_command_seq_, c.seq)) return;
  last_input_rejected_ = false;
  if (phase_ != RunPhase::kRunning || c.mode != Mode::kCalibrate) return;
  commands_[c.sensor_seq % kCommandSlots] = Slot{true, c.sensor_seq, c.wrench};
}

const CalibrationRun::Slot* CalibrationRun::command_for(std::uint64_t sensor_seq) const {
  const Slot& s = commands_[sensor_seq % kCommandSlots];
  return s.used && s.sensor_seq == sensor_seq ? &s : nullptr;
}

void CalibrationRun::restart_filters() {
  rotation_.restart_filter();
  regressor_filter_.reset();
  output_filter_.reset();
}

std::optional<RunOutcome> CalibrationRun::on_estimate(const msg::StateEstimate& e) {
  if (const char* why = non_finite_field(e)) {
    reject("state estimate " + std::to_string(e.seq) + ": " + why);
    return std::nullopt;
  }
  if (!accept_seq(have_estimate_seq_, last_estimate_seq_, e.seq)) return std::nullopt;
  last_input_rejected_ = false;
  if (phase_ != RunPhase::kRunning) return std::nullopt;
  if (auto why = check_run_limits(e)) return finish(e, *why);
  if (auto why = feed(e)) return finish(e, *why);
  if (estimator_.updates() >= config_.min_updates && standard_error() <= config_.max_standard_error) {
    return converge(e);
  }
  return std::nullopt;
}

// SE(j, k) * s_k / s_j: the error of entry (j, k) in output j per unit of
// input k, both in "force at the radius of gyration" units, so that force and
// torque entries are judged alike (cf. rectification.md).
double CalibrationRun::standard_error() const {
  const core::Mat6 se = estimator_.standard_errors(noise_inflation_);
  return (entry_scale_.cwiseInverse().asDiagonal() * se * entry_scale_.asDiagonal()).maxCoeff();
}

std::optional<std::string> CalibrationRun::check_run_limits(const msg::StateEstimate& e) {
  if (!have_first_estimate_) {
    have_first_estimate_ = true;
    first_estimate_ns_ = e.stamp_ns;
  }
  const double elapsed_s = e.stamp_ns > first_estimate_ns_ ? 1e-9 * static_cast<double>(e.stamp_ns - first_estimate_ns_) : 0.0;
  const auto fmt = [](double v) { return std::to_string(v); };
  if (elapsed_s > config_.timeout_s) {
    return "not converged within " + fmt(config_.timeout_s) + " s (" + std::to_string(estimator_.updates()) +
           " updates, change " + fmt(estimator_.relative_change()) + ", residual " + fmt(estimator_.normalised_residual()) + ")";
  }
  const double translation = e.pose.head<3>().norm(), angle = e.pose.tail<3>().norm();
  if (translation > config_.max_translation_m) {
    return "floater left the safe envelope: |translation| " + fmt(translation * 1e3) + " mm > " + fmt(config_.max_translation_m * 1e3) + " mm";
  }
  if (angle > config_.max_angle_rad) {
    return "floater left the safe envelope: |angle| " + fmt(angle * 1e3) + " mrad > " + fmt(config_.max_angle_rad * 1e3) + " mrad";
  }
  return std::nullopt;
}

// One pair (command of frame k-1, estimate of frame k) into the estimator.
// A frame that cannot be paired restarts every filter, so that the filtered
// regressor and output always come from the same samples.
std::optional<std::string> CalibrationRun::feed(const msg::StateEstimate& e) {
  const Slot* command = e.sensor_seq > 0 ? command_for(e.sensor_seq - 1) : nullptr;
  const auto rotational = rotation_.update(e.sensor_seq, e.velocity.tail<3>());
  if (!command || (e.valid_mask & kNeededChannels) != kNeededChannels) {
    ++counters_.unpaired;
    restart_filters();
    return std::nullopt;
  }
  if (!rotational) {  // first of a chain: the rotational filter restarted, so do the others
    restart_filters();
    return std::nullopt;
  }
  core::Vec6 measured;  // proper acceleration; the rotational part is added filtered
  measured << e.floater_accel, core::Vec3::Zero();
  const core::Vec6 cable_accel = inertia_inverse_ * cable_.modelled_passive_wrench(e.pose, e.velocity);
  core::Vec6 output = output_filter_.step(measured - cable_accel);
  output.tail<3>() += *rotational;
  const core::Vec6& regressor = regressor_filter_.step(command->wrench);
  try {
    estimator_.update(regressor, output);
  } catch (const std::invalid_argument& error) {
    return std::string("estimator refused the data: ") + error.what();
  }
  const auto window = static_cast<std::uint64_t>(config_.estimator.window);
  if (estimator_.updates() % window == 0) {
    if (residual_history_.size() == msg::kResidualHistoryMax) residual_history_.erase(residual_history_.begin());
    residual_history_.push_back(estimator_.normalised_residual());
    standard_error_at_window_ = standard_error();
  }
  return std::nullopt;
}

}  // namespace mvip::calibration
