#include "scenarios/contour.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "figures.hpp"
#include "mvip/control/setpoint_program.hpp"

namespace mvip::verification {

std::vector<std::array<double, 2>> replay_reference(const RunRecord& rec, const std::string& setpoint,
                                                    double start_at_s, double isolate_at_s) {
  control::SetpointSpec spec = control::parse_setpoint_spec(setpoint);
  spec.start_at_s = start_at_s;
  control::SetpointProgram program(spec);
  program.at(msg::Mode::kLevitate, 0.0);
  std::vector<std::array<double, 2>> out;
  for (const auto& f : rec.frames) {
    const double t = rec.time_of(f);
    const auto p = program.at(t >= isolate_at_s ? msg::Mode::kIsolate : msg::Mode::kLevitate, t);
    out.push_back({p.position.x(), p.position.y()});
  }
  return out;
}

void ContourScenario::observe(const ScenarioContext& ctx, const RunPlan& plan, const RunOutcome& run) {
  if (!run.ok()) {
    failure_ = run.failure;
    return;
  }
  const Schedule& s = ctx.plans.schedule();
  // From the run's start: the program is stateful and must see every frame in order.
  const RunRecord upto = run.record.window(0.0, s.contour_to_s);
  const auto ref = replay_reference(upto, plan.control_args.at(1), s.contour_start_s, run.isolate_at_s);
  std::map<std::uint64_t, std::array<double, 2>> by_frame;
  for (std::size_t i = 0; i < upto.frames.size(); ++i) by_frame[upto.frames[i].frame] = ref[i];
  const RunRecord w = run.record.window(s.contour_from_s, s.contour_to_s);
  metrics_ = contour_metrics(w, [&](std::uint64_t f) { return by_frame.at(f); }, 0.0, 0.0, 0.003);
  for (const auto& f : w.frames) {
    t_.push_back(w.time_of(f));
    x_mm_.push_back(f.pose[0] * 1e3);
    y_mm_.push_back(f.pose[1] * 1e3);
    ex_um_.push_back((f.pose[0] - by_frame.at(f.frame)[0]) * 1e6);
    ey_um_.push_back((f.pose[1] - by_frame.at(f.frame)[1]) * 1e6);
  }
}

Section ContourScenario::section(const ScenarioContext& ctx) {
  const Schedule& s = ctx.plans.schedule();
  Section sec{"Contouring (Fig. 13)",
              "ISOLATE, `--setpoint circle:0.006:" + fixed(s.contour_period_s, 0) + "` from platform time " +
              fixed(s.contour_start_s, 0) + " s (1 s ramp to the rim); measured over one turn after 5 s of transient (" +
              fixed(s.contour_from_s, 0) + "-" + fixed(s.contour_to_s, 0) + " s). Reference: the control's "
              "SetpointProgram replayed frame by frame. Contour error: distance of (x, y) from the circle. The I-PD law "
              "(docs/algorithms.md) feeds the setpoint through the integral term only, so the floater follows a moving "
              "setpoint with a lag and a smaller radius that grow with the circle's speed (integrator corner ~0.12 Hz, "
              "docs/algorithms/control.md): the tracking error measures that design, not the actuator model's accuracy "
              "the paper uses Fig. 13 to show; the paper's circle speed is not given.",
              {}, {}};
  if (!metrics_) {
    sec.rows.push_back(FigureRow{"contour run", "—", "failed", "", "no", failure_});
    return sec;
  }
  const double track = std::max(metrics_->max_tracking_error_x, metrics_->max_tracking_error_y) * 1e6;
  sec.rows.push_back({"max tracking error x / y", "< 2", fixed(metrics_->max_tracking_error_x * 1e6, 2) + " / " +
                      fixed(metrics_->max_tracking_error_y * 1e6, 2), "um", met_if(track < 2.0, track), ""});
  sec.rows.push_back({"rms tracking error x / y", "—", fixed(metrics_->rms_tracking_error_x * 1e6, 2) + " / " +
                      fixed(metrics_->rms_tracking_error_y * 1e6, 2), "um", "—", ""});
  sec.rows.push_back({"max / rms contour error", "< 2", fixed(metrics_->max_contour_error * 1e6, 2) + " / " +
                      fixed(metrics_->rms_contour_error * 1e6, 2), "um", met_if(metrics_->max_contour_error < 2e-6,
                      metrics_->max_contour_error), ""});
  plot_xy(ctx.figure_dir + "/contour_xy.png", "Contour in the x-y plane", "x (mm)", "y (mm)",
          {thinned("floater", x_mm_, y_mm_, 4000)});
  plot_time_series(ctx.figure_dir + "/contour_error.png", "Tracking error (platform time)", "error (um)",
                   {thinned("x", t_, ex_um_, 4000), thinned("y", t_, ey_um_, 4000)});
  sec.images.insert(sec.images.end(), {"contour_xy.png", "contour_error.png"});
  return sec;
}

std::vector<Headline> ContourScenario::headlines() const {
  if (!metrics_) return {{"contour_tracking_error_um", NAN}};
  return {{"contour_tracking_error_um",
           std::max(metrics_->max_tracking_error_x, metrics_->max_tracking_error_y) * 1e6}};
}

}  // namespace mvip::verification
