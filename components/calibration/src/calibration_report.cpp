// The end of a run (result building) and the health summary of CalibrationRun.
#include <cmath>
#include <cstdio>

#include "mvip/calibration/calibration_run.hpp"

namespace mvip::calibration {
namespace {

std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g", v);
  return buf;
}

}  // namespace

// Stamp: the estimate's (the plant's sample clock, CLOCK_MONOTONIC), but never
// before the ModeState that started the run, so health's run tracker, which
// ignores results older than the run start, always takes it.
RunOutcome CalibrationRun::finish(const msg::StateEstimate& e, std::string abort_reason) {
  RunOutcome out;
  auto& r = out.result;
  r.run_id = run_id_;
  r.stamp_ns = std::max(e.stamp_ns, run_start_stamp_ns_);
  r.converged = abort_reason.empty();
  r.coupling = estimator_.coupling();  // diagnostic even when aborted
  r.rectification = core::Mat6::Identity();
  for (int coil = 0; coil < core::kCoils; ++coil) {  // the model in use: not re-estimated here
    for (int j = 0; j < 10; ++j) r.actuator_coefficients(coil * 10 + j) = platform_.actuators[static_cast<std::size_t>(coil)].g[static_cast<std::size_t>(j)];
  }
  r.convergence = standard_error();  // what convergence was judged on
  r.residual_history = residual_history_;
  phase_ = RunPhase::kFinished;
  last_run_aborted_ = !r.converged;
  summary_ = "run " + std::to_string(run_id_) + (r.converged ? " converged" : " aborted: " + abort_reason);
  out.abort_reason = std::move(abort_reason);
  return out;
}

RunOutcome CalibrationRun::converge(const msg::StateEstimate& e) {
  const double condition = estimator_.condition_number();
  if (!(condition <= config_.max_condition)) {
    return finish(e, "cond(R_cp) " + sci(condition) + " > " + sci(config_.max_condition) + " (a direction was not excited)");
  }
  const core::Mat6 rectification = estimator_.rectification(config_.max_condition);
  RunOutcome out = finish(e, {});
  out.result.rectification = rectification;
  summary_ += " (cond " + sci(condition) + ", " + std::to_string(estimator_.updates()) + " updates)";
  return out;
}

// The detail changes at most once per estimator window (it is built from the
// window figures only): a change triggers a health report at once.
RunHealth CalibrationRun::assess() const {
  using S = msg::ComponentState;
  if (last_input_rejected_) return {S::kDegraded, "last input rejected: " + last_rejection_};
  if (phase_ != RunPhase::kRunning) return {last_run_aborted_ ? S::kDegraded : S::kNominal, summary_};
  const auto window = static_cast<std::uint64_t>(config_.estimator.window);
  const std::uint64_t done = estimator_.updates() / window * window;
  std::string detail = "run " + std::to_string(run_id_) + ": ";
  if (done < config_.min_updates) {
    detail += std::to_string(100 * done / config_.min_updates) + "% of " + std::to_string(config_.min_updates) + " updates";
  } else {
    detail += std::to_string(done) + " updates, standard error " + sci(standard_error_at_window_) + ", change " +
              sci(estimator_.relative_change()) + ", residual " +
              sci(residual_history_.empty() ? INFINITY : residual_history_.back());
  }
  return {S::kNominal, detail};
}

std::string abort_event_text(const RunOutcome& outcome) {
  return "calibration run " + std::to_string(outcome.result.run_id) + " aborted: " + outcome.abort_reason;
}

}  // namespace mvip::calibration
