// One CALIBRATE run of the coupling estimate (eqs. 30-31), DDS-free
// (docs/components/calibration.md).
//
// Entering CALIBRATE starts a run (run_id + 1, estimator reset); leaving it
// ends the run silently. During the run each estimate of frame k is paired
// with control's command of frame k-1 (the acceleration that command caused)
// and fed to core::CouplingEstimator with
//   regressor  phi = F_C, the wrench handed to the allocator, and
//   output     y   = [m a_proper; J w_dot] - F_d,model(q_k, q_dot_k)
// (the accelerometer reads proper acceleration, so gravity never appears;
// the cable force the plant adds is the model's), both through the same
// low-pass. A run ends once: converged after min_updates (result, converged),
// or aborted (result with converged = false and the reason) on timeout,
// envelope exit, estimator refusal or cond(R_cp) > max_condition.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mvip/bus/messages.hpp"
#include "mvip/calibration/low_pass.hpp"
#include "mvip/calibration/rotational_acceleration.hpp"
#include "mvip/core/coupling_estimator.hpp"
#include "mvip/core/feedback_linearisation.hpp"
#include "mvip/core/platform_config.hpp"

namespace mvip::calibration {

struct CalibrationConfig {
  // lambda = 1: a run identifies one constant matrix from all its data; P0
  // large so the prior R = I weighs nothing after a few hundred samples.
  core::CouplingEstimatorConfig estimator{1.0, 1e4, 6e4, 2000};
  std::uint64_t min_updates = 60'000;     // 30 s at 2 kHz: one full 0.1 -> 2 Hz half-sweep
  // Convergence: every R_cp entry's standard error (from the covariance, the
  // residual noise and the filter's noise inflation), made dimensionless with
  // the radius of gyration for the torque rows and columns, below this.
  double max_standard_error = 5e-3;
  double max_relative_change = 1e-3;      // diagnostic only (reported, not judged)
  double max_normalised_residual = 0.05;  // diagnostic only (reported, not judged)
  double max_condition = 100.0;           // cond_2(R_cp) accepted at the end
  double timeout_s = 240.0;               // of estimate time, under health's 300 s
  double max_translation_m = 2e-3;        // |[x y z]| envelope
  double max_angle_rad = 20e-3;           // |[rx ry rz]| envelope
  double filter_cutoff_hz = 10.0;         // shared low-pass, 4x the sweep's top frequency
  int filter_stages = 3;                  // cascaded one-poles: band-limits the differentiated rates' noise
  std::uint64_t restart_window = 2000;    // seq drop taken as a restarted peer
};

enum class RunPhase { kIdle, kRunning, kFinished };

struct RunCounters {
  std::uint64_t runs = 0;
  std::uint64_t ignored = 0;   // repeated or older seq
  std::uint64_t rejected = 0;  // non-finite input
  std::uint64_t unpaired = 0;  // estimate in a run without a usable command or channels
};

// A finished run: the result to publish and, when aborted, why.
struct RunOutcome {
  msg::CalibrationResult result;
  std::string abort_reason;  // empty when converged
};

struct RunHealth {
  msg::ComponentState state = msg::ComponentState::kNominal;
  std::string detail;
};

class CalibrationRun {
 public:
  // Throws std::invalid_argument naming the bad parameter.
  explicit CalibrationRun(const core::PlatformConfig& platform, const CalibrationConfig& config = {});

  void on_mode_state(const msg::ModeState& state);
  void on_command(const msg::WrenchCommand& command);
  // A finished run's outcome, exactly once per run.
  std::optional<RunOutcome> on_estimate(const msg::StateEstimate& estimate);

  RunHealth assess() const;
  // The largest dimensionless standard error of an R_cp entry (infinity before any update).
  double standard_error() const;
  RunPhase phase() const { return phase_; }
  std::uint64_t run_id() const { return run_id_; }
  const core::CouplingEstimator& estimator() const { return estimator_; }
  const RunCounters& counters() const { return counters_; }
  const std::string& last_rejection() const { return last_rejection_; }

 private:
  struct Slot {
    bool used = false;
    std::uint64_t sensor_seq = 0;
    core::Vec6 wrench = core::Vec6::Zero();
  };
  static constexpr std::size_t kCommandSlots = 16;

  void start_run(std::uint64_t stamp_ns);
  bool accept_seq(bool& have, std::uint64_t& last, std::uint64_t seq);
  void reject(const std::string& why);
  const Slot* command_for(std::uint64_t sensor_seq) const;
  void restart_filters();
  std::optional<std::string> check_run_limits(const msg::StateEstimate& e);
  std::optional<std::string> feed(const msg::StateEstimate& e);
  RunOutcome finish(const msg::StateEstimate& e, std::string abort_reason);
  RunOutcome converge(const msg::StateEstimate& e);

  core::PlatformConfig platform_;
  CalibrationConfig config_;
  core::CouplingEstimator estimator_;
  core::FeedbackLinearisation cable_;  // gravity off: the cable force model only
  core::Mat6 inertia_inverse_ = core::Mat6::Identity();  // blockdiag(M, J)^-1
  core::Vec6 entry_scale_ = core::Vec6::Ones();  // 1 for forces, the radius of gyration for torques
  double noise_inflation_ = 1.0;                  // of white noise through the shared filter
  RotationalAccelerationEstimator rotation_;
  LowPass<6> regressor_filter_;
  LowPass<6> output_filter_;

  msg::Mode mode_ = msg::Mode::kLocked;
  RunPhase phase_ = RunPhase::kIdle;
  std::uint64_t run_id_ = 0;
  std::uint64_t run_start_stamp_ns_ = 0;
  bool have_first_estimate_ = false;
  std::uint64_t first_estimate_ns_ = 0;
  std::array<Slot, kCommandSlots> commands_{};
  std::vector<double> residual_history_;
  double standard_error_at_window_ = INFINITY;  // for the health detail: whole windows only
  std::string summary_ = "idle";  // health detail between runs
  bool last_run_aborted_ = false;

  bool have_command_seq_ = false;
  std::uint64_t last_command_seq_ = 0;
  bool have_estimate_seq_ = false;
  std::uint64_t last_estimate_seq_ = 0;
  bool last_input_rejected_ = false;
  std::string last_rejection_;
  RunCounters counters_;
};

// "calibration run 3 aborted: <reason>", the text of Event 800.
std::string abort_event_text(const RunOutcome& outcome);

}  // namespace mvip::calibration
