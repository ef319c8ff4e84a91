#include "scenarios/rectification.hpp"

#include <algorithm>
#include <cmath>

#include "figures.hpp"
#include "scenarios/coil_failures.hpp"

namespace mvip::verification {

std::vector<RunPlan> RectificationScenario::runs(const ScenarioContext& ctx) const {
  return {ctx.plans.com_shift(false), ctx.plans.com_shift(true)};
}

void RectificationScenario::observe(const ScenarioContext& ctx, const RunPlan& plan, const RunOutcome& run) {
  if (!run.ok()) {
    failures_[plan.name] = run.failure + (run.calibration.empty() ? "" : " (CALIBRATE: " + run.calibration + ")");
    return;
  }
  const double at = ctx.plans.com_step_at_s(plan.calibrate);
  const Schedule& s = ctx.plans.schedule();
  const RunRecord w = run.record.window(at - 1.0, at + (s.step_to_s - s.step_at_s));
  double rot = 0.0;
  for (const auto& f : w.frames) rot = std::max({rot, std::abs(f.pose[3]), std::abs(f.pose[4]), std::abs(f.pose[5])});
  const ToneDwell d = ctx.plans.com_dwell(plan.calibrate);
  measured_[plan.name] = Measured{step_metrics(w, 0, at, s.step_m), rot,
                                  transmissibility_tones(run.record.window(d.from_s, d.to_s()), 0, d.frequencies_hz),
                                  plan.calibrate ? run.calibration : "not run"};
}

Section RectificationScenario::section(const ScenarioContext& ctx) {
  const core::Vec3 c = com_offset();
  Section sec{"Rectification with a shifted centre of mass (section 4.4)",
              "The simulated payload's centre of mass is moved by (" + fixed(c.x() * 1e3, 0) + ", " +
              fixed(c.y() * 1e3, 0) + ", " + fixed(c.z() * 1e3, 0) + ") mm (plant only, `--platform` with "
              "truth.com_offset_m); the flight software keeps the nominal model. Run 1: ISOLATE directly. Run 2: "
              "CALIBRATE first (health goal timeout " + fixed(ctx.plans.schedule().calibrate_timeout_s, 0) +
              " s), then ISOLATE. Coupling: the largest rotation during the 1 mm x step.",
              {}, {}};
  for (const auto& [run, why] : failures_) sec.rows.push_back({run + " run", "—", "failed", "", "no", why});
  std::vector<BodeSeries> series;
  for (const auto& [run, m] : measured_) {
    const std::string tag = run == "com-shift" ? " (no calibration)" : " (after CALIBRATE)";
    sec.rows.push_back({"CALIBRATE outcome" + tag, "converges", m.calibration, "", run == "com-shift" ? "—" :
                        (m.calibration.rfind("COMPLETED", 0) == 0 ? "yes" : "no"), ""});
    sec.rows.push_back({"rotation coupled into a 1 mm x step" + tag, "—", fixed(m.max_rotation_rad * 1e6, 1), "urad", "—", ""});
    sec.rows.push_back({"x step overshoot / settling" + tag, "—", fixed(m.step.overshoot_percent, 1) + " % / " +
                        fixed(m.step.settling_time_s * 1e3, 0) + " ms", "", "—", ""});
    sec.rows.push_back({"|T| at 1 / 5 / 20 Hz" + tag, "—", fixed(db_at(m.tones, 1.0), 1) + " / " +
                        fixed(db_at(m.tones, 5.0), 1) + " / " + fixed(db_at(m.tones, 20.0), 1), "dB", "—", ""});
    series.push_back({"tones, " + run, m.tones});
  }
  plot_bode(ctx.figure_dir + "/rectification.png", "Transmissibility along x, shifted centre of mass", series);
  sec.images.push_back("rectification.png");
  return sec;
}

}  // namespace mvip::verification
