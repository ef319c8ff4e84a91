#include "scenarios/transmissibility.hpp"

#include <cmath>

#include "figures.hpp"
#include "mvip/core/loop_analysis.hpp"
#include "mvip/verification/model.hpp"

namespace mvip::verification {
namespace {

int axis_index(char axis) { return axis - 'x'; }

// The analysis of the loop as flown (mvip-analyze loop), read on the same
// tones with the same summary, so the two rows differ only by the loop.
std::vector<FigureRow> analysis_rows(const ScenarioContext& ctx, char a, const std::vector<TonePoint>& tones) {
  std::vector<double> f;
  for (const auto& t : tones) f.push_back(t.frequency_hz);
  const BodeSummary m = summarise_bode(model_transmissibility(ctx.platform, axis_index(a), f));
  const std::string ax(1, a);
  const std::string how = "mvip-analyze loop --axis " + ax + ": the loop as flown, read on the same tones";
  return {{ax + ": cut-off, analysis", "—", fixed(m.cutoff_hz, 2), "Hz", "—", how},
          {ax + ": slopes 1-10 / 10-100 Hz, analysis", "—",
           fixed(m.slope_1_10_db_per_dec, 1) + " / " + fixed(m.slope_10_100_db_per_dec, 1), "dB/dec", "—", how}};
}

}  // namespace

std::vector<RunPlan> TransmissibilityScenario::runs(const ScenarioContext& ctx) const {
  std::vector<RunPlan> out;
  for (const char a : axes_) out.push_back(ctx.plans.nominal(a));
  if (with_sweep_) for (const char a : axes_) out.push_back(ctx.plans.sweep(a));
  return out;
}

void TransmissibilityScenario::observe(const ScenarioContext& ctx, const RunPlan& plan, const RunOutcome& run) {
  const char axis = plan.name.back();
  const bool sweep = plan.name.rfind("sweep-", 0) == 0;
  if (!run.ok()) {
    failures_[axis] += plan.name + ": " + run.failure + " ";
    return;
  }
  const Schedule& s = ctx.plans.schedule();
  if (sweep) {
    const RunRecord w = run.record.window(s.sweep_onset_s, s.sweep_onset_s + s.sweep_length_s);
    sweeps_[axis] = transmissibility_sweep(w, axis_index(axis), s.sweep_f0_hz, s.sweep_f1_hz, 40);
  } else {
    const RunRecord w = run.record.window(s.nominal.from_s, s.nominal.to_s());
    tones_[axis] = transmissibility_tones(w, axis_index(axis), s.nominal.frequencies_hz);
  }
}

const std::vector<TonePoint>& TransmissibilityScenario::tones(char axis) const {
  static const std::vector<TonePoint> none;
  const auto it = tones_.find(axis);
  return it == tones_.end() ? none : it->second;
}

Section TransmissibilityScenario::section(const ScenarioContext& ctx) {
  Section sec{"Transmissibility (Fig. 15)", "", {}, {}};
  const ToneDwell& d = ctx.plans.schedule().nominal;
  sec.text = "Stator shaken along each axis by " + std::to_string(d.frequencies_hz.size()) +
             " simultaneous tones (2 mm of stator travel shared, at most 1 m/s^2 per tone, frequencies on multiples of 1/" +
             fixed(d.length_s, 0) + " s so each lock-in window is orthogonal), read by lock-in over " + fixed(d.length_s, 0) +
             " s after a 3 s settle." + std::string(with_sweep_ ? " The log sweep (0.002 m/s^2, 0.2-100 Hz in 40 s) is "
             "plotted beside it; its high-frequency end is below the accelerometer noise (low coherence), so the figures "
             "come from the tones." : "");
  for (const char a : axes_) {
    const std::string ax(1, a);
    if (failures_.count(a)) sec.rows.push_back(FigureRow{ax + " run", "—", "failed", "", "no", failures_[a]});
    const auto& t = tones(a);
    if (t.empty()) continue;
    const BodeSummary b = summarise_bode(t);
    sec.rows.push_back({ax + ": cut-off frequency", a == 'x' ? "0.8" : "—", fixed(b.cutoff_hz, 2), "Hz",
                        a == 'x' ? met_if(std::abs(b.cutoff_hz - 0.8) <= 0.2, b.cutoff_hz) : "—",
                        a == 'x' ? "met if within 0.2 Hz of the paper's; -3 dB point, see Differences" : ""});
    sec.rows.push_back({ax + ": resonance peak", "—", fixed(b.peak_db, 1) + " at " + fixed(b.peak_hz, 2) + " Hz", "dB", "—", ""});
    sec.rows.push_back({ax + ": slope 1-10 Hz", "-40", fixed(b.slope_1_10_db_per_dec, 1), "dB/dec",
                        met_if(b.slope_1_10_db_per_dec <= -40.0, b.slope_1_10_db_per_dec), ""});
    sec.rows.push_back({ax + ": slope 10-100 Hz", "-40 (goal)", fixed(b.slope_10_100_db_per_dec, 1), "dB/dec",
                        met_if(b.slope_10_100_db_per_dec <= -40.0, b.slope_10_100_db_per_dec), ""});
    for (auto& row : analysis_rows(ctx, a, t)) sec.rows.push_back(std::move(row));
    std::vector<BodeSeries> series = {{"tones (stepped sines, lock-in)", t}};
    series.push_back({"analysis (mvip-analyze loop)", model_transmissibility(ctx.platform, axis_index(a), log_grid(0.1, 100.0, 200))});
    if (sweeps_.count(a)) series.push_back({"log sweep (H1)", sweeps_[a]});
    const std::string png = "transmissibility_" + ax + ".png";
    plot_bode(ctx.figure_dir + "/" + png, "Transmissibility along " + ax, series);
    sec.images.push_back(png);
  }
  return sec;
}

std::vector<Headline> TransmissibilityScenario::headlines() const {
  const auto& t = tones('x');
  if (t.empty()) return {{"x_slope_1_10_db_per_dec", NAN}, {"x_cutoff_hz", NAN}};
  const BodeSummary b = summarise_bode(t);
  return {{"x_slope_1_10_db_per_dec", b.slope_1_10_db_per_dec}, {"x_cutoff_hz", b.cutoff_hz}};
}

}  // namespace mvip::verification
