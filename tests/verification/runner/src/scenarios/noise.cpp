#include "scenarios/noise.hpp"

#include <algorithm>
#include <cmath>

#include "figures.hpp"

namespace mvip::verification {
namespace {

constexpr double kG = 9.81;

double max_of(const double* v, int n) { return *std::max_element(v, v + n); }

}  // namespace

std::vector<RunPlan> NoiseScenario::runs(const ScenarioContext& ctx) const {
  std::vector<RunPlan> out = {ctx.plans.nominal('x')};
  if (with_realtime_) out.push_back(ctx.plans.realtime());
  return out;
}

// The window: from 1 s after ISOLATE completed to 0.5 s before the excitation starts.
void NoiseScenario::observe(const ScenarioContext& ctx, const RunPlan& plan, const RunOutcome& run) {
  if (!run.ok()) {
    failures_[plan.name] = run.failure;
    return;
  }
  const double onset = plan.name == "realtime" ? ctx.plans.schedule().realtime_onset_s : ctx.plans.schedule().nominal.onset_s;
  const double from = run.isolate_at_s + 1.0, to = onset - 0.5;
  if (to - from < 2.0) {
    failures_[plan.name] = "quiet window too short (" + fixed(to - from, 1) + " s)";
    return;
  }
  const RunRecord w = run.record.window(from, to);
  measured_[plan.name] = Measured{noise_metrics(w), to - from, acceleration_spectrum(w, 1)};
}

Section NoiseScenario::section(const ScenarioContext& ctx) {
  Section sec{"Static noise (Table 3, Figs. 11b and 12)",
              "ISOLATE, stator at rest, modelled sensor noise and quantisation; rms about the mean over the quiet window "
              "(from 1 s after ISOLATE completed to 0.5 s before the excitation). Translation and rotation: the largest of "
              "the three axes. Acceleration: floater accelerometer, peak-to-peak and the largest line of the Hann-windowed "
              "amplitude spectrum (DC excluded).",
              {}, {}};
  for (const auto& [run, why] : failures_) sec.rows.push_back(FigureRow{"noise, " + run, "—", "failed", "", "no", why});
  for (auto& [run, m] : measured_) {
    const std::string where = run == "realtime" ? " (real time)" : " (lock-step)";
    const double pos_um = max_of(m.noise.pose_rms.data(), 3) * 1e6;
    const double rot_urad = max_of(m.noise.pose_rms.data() + 3, 3) * 1e6;
    const double pp_mg = max_of(m.noise.accel_peak_to_peak.data(), 3) / kG * 1e3;
    const double peak_ug = max_of(m.noise.largest_spectral_peak.data(), 3) / kG * 1e6;
    const std::string span = fixed(m.window_s, 1) + " s window";
    sec.rows.push_back({"position noise rms" + where, "1", fixed(pos_um, 3), "um", met_if(pos_um <= 1.0, pos_um), span});
    sec.rows.push_back({"rotation noise rms" + where, "30", fixed(rot_urad, 2), "urad", met_if(rot_urad <= 30.0, rot_urad), span});
    sec.rows.push_back({"acceleration noise peak-to-peak" + where, "< 1", fixed(pp_mg, 3), "mg", met_if(pp_mg < 1.0, pp_mg), ""});
    sec.rows.push_back({"largest acceleration spectral peak" + where, "< 20", fixed(peak_ug, 2), "ug",
                        met_if(peak_ug < 20.0, peak_ug), "the paper's 55 Hz mains line has no counterpart in the model"});
    if (run != "realtime") {
      std::vector<double> f, a;
      for (const auto& [hz, amp] : m.spectrum_y) {
        f.push_back(hz);
        a.push_back(amp / kG * 1e6);
      }
      plot_lines(ctx.figure_dir + "/noise_spectrum_y.png", "Floater y acceleration spectrum in ISOLATE (Fig. 12)",
                 PlotAxes{"frequency (Hz)", "amplitude (ug)", true, true}, {{"y", f, a}});
      sec.images.push_back("noise_spectrum_y.png");
    }
  }
  return sec;
}

std::vector<Headline> NoiseScenario::headlines() const {
  const auto it = measured_.find("nominal-x");
  if (it == measured_.end()) return {{"position_noise_um", NAN}, {"rotation_noise_urad", NAN}};
  const auto& r = it->second.noise.pose_rms;
  return {{"position_noise_um", max_of(r.data(), 3) * 1e6}, {"rotation_noise_urad", max_of(r.data() + 3, 3) * 1e6}};
}

}  // namespace mvip::verification
