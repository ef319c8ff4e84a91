#include "scenarios/step_response.hpp"

#include "figures.hpp"

namespace mvip::verification {

void StepScenario::observe(const ScenarioContext& ctx, const RunPlan&, const RunOutcome& run) {
  if (!run.ok()) {
    failure_ = run.failure;
    return;
  }
  const Schedule& s = ctx.plans.schedule();
  const RunRecord w = run.record.window(s.step_at_s - 1.0, s.step_to_s);
  metrics_ = step_metrics(w, 0, s.step_at_s, s.step_m);
  for (const auto& f : w.frames) {
    t_.push_back(w.time_of(f) - s.step_at_s);
    x_um_.push_back(f.pose[0] * 1e6);
  }
}

Section StepScenario::section(const ScenarioContext& ctx) {
  const Schedule& s = ctx.plans.schedule();
  Section sec{"Step response along x (Fig. 11a)",
              "ISOLATE, a true step of " + fixed(s.step_m * 1e3, 1) + " mm in the x setpoint (`--setpoint step:...`, "
              "no ramp) at platform time " + fixed(s.step_at_s, 1) + " s (`--setpoint-start-at-s`). Settling: the last "
              "entry into +-2 % of the step. The paper shows the response without numbers.",
              {}, {}};
  if (!metrics_) {
    sec.rows.push_back(FigureRow{"step run", "—", "failed", "", "no", failure_});
    return sec;
  }
  sec.rows.push_back({"overshoot", "—", fixed(metrics_->overshoot_percent, 1), "%", "—", ""});
  sec.rows.push_back({"rise time (10-90 %)", "—", fixed(metrics_->rise_time_s * 1e3, 0), "ms", "—", ""});
  sec.rows.push_back({"settling time (2 %)", "—", fixed(metrics_->settling_time_s * 1e3, 0), "ms", "—", ""});
  sec.rows.push_back({"final value", fixed(s.step_m * 1e3, 3), fixed(metrics_->final_value * 1e3, 4), "mm", "—", "the command"});
  plot_time_series(ctx.figure_dir + "/step_x.png", "Step of the x setpoint in ISOLATE (time from the step)", "x (um)",
                   {thinned("x", t_, x_um_, 4000)});
  sec.images.push_back("step_x.png");
  return sec;
}

}  // namespace mvip::verification
