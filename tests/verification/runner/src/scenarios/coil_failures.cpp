#include "scenarios/coil_failures.hpp"

#include <algorithm>
#include <cmath>

#include "figures.hpp"
#include "mvip/bus/messages.hpp"

namespace mvip::verification {

double db_at(const std::vector<TonePoint>& points, double f_hz) {
  const TonePoint* best = nullptr;
  for (const auto& p : points) {
    if (!best || std::abs(std::log(p.frequency_hz / f_hz)) < std::abs(std::log(best->frequency_hz / f_hz))) best = &p;
  }
  return best ? 20.0 * std::log10(best->magnitude) : NAN;
}

std::vector<std::vector<int>> CoilFailureScenario::failures() {
  return {{1}, {2}, {3}, {4}, {5}, {6}, {7}, {8}, {1, 2}};
}

std::vector<RunPlan> CoilFailureScenario::runs(const ScenarioContext& ctx) const {
  std::vector<RunPlan> out = {ctx.plans.nominal('x')};
  for (const auto& coils : failures()) out.push_back(ctx.plans.coil_fault(coils));
  return out;
}

void CoilFailureScenario::observe(const ScenarioContext& ctx, const RunPlan& plan, const RunOutcome& run) {
  if (!run.ok()) {
    failures_[plan.name] = run.failure;
    return;
  }
  const Schedule& s = ctx.plans.schedule();
  const ToneDwell& d = plan.name == "nominal-x" ? s.nominal : s.short_dwell;
  const RunRecord window = run.record.window(d.from_s, d.to_s());
  tones_[plan.name] = transmissibility_tones(window, 0, s.short_dwell.frequencies_hz);
  const auto all = failures();
  const auto failed = std::find_if(all.begin(), all.end(),
                                   [&](const auto& coils) { return ctx.plans.coil_fault(coils).name == plan.name; });
  if (failed == all.end()) return;  // the nominal run
  FaultEvidence e;
  e.isolating_throughout = !window.frames.empty();
  for (const auto& f : window.frames) {
    e.isolating_throughout = e.isolating_throughout && f.mode == static_cast<std::uint8_t>(msg::Mode::kIsolate);
    for (const int coil : *failed) {
      e.max_failed_coil_current_a = std::max(e.max_failed_coil_current_a, std::abs(f.current[coil - 1]));
    }
  }
  evidence_[plan.name] = e;
}

Section CoilFailureScenario::section(const ScenarioContext& ctx) {
  Section sec{"Coil failures (section 2.1)",
              "Coil(s) opened (`--fault coil-open:N@" + fixed(kQuietFromS, 0) + "`) in ISOLATE, then " +
              std::to_string(ctx.plans.schedule().short_dwell.frequencies_hz.size()) + " tones along x read over " +
              fixed(ctx.plans.schedule().short_dwell.length_s, 0) + " s. Nominal: the same tones from the nominal x run "
              "(a longer window). Met: the mode stayed ISOLATE and |T| at 1, 5 and 20 Hz is within 3 dB of nominal.",
              {}, {}};
  const auto nominal = tones_.find("nominal-x");
  std::vector<BodeSeries> series;
  if (nominal != tones_.end()) series.push_back({"tones, nominal", nominal->second});
  for (const auto& coils : failures()) {
    const std::string run = ctx.plans.coil_fault(coils).name;
    const std::string label = "coil" + std::string(coils.size() > 1 ? "s " : " ") + run.substr(6) + " open";
    if (failures_.count(run)) {
      sec.rows.push_back({label, "function maintained", "failed", "", "no", failures_[run]});
      continue;
    }
    const auto& t = tones_[run];
    std::string measured, worst_note;
    double worst = 0.0;
    for (const double f : {1.0, 5.0, 20.0}) {
      const double db = db_at(t, f);
      const double diff = nominal == tones_.end() ? NAN : db - db_at(nominal->second, f);
      worst = std::max(worst, std::abs(diff));
      measured += (measured.empty() ? "" : ", ") + fixed(db, 1) + " (" + (diff >= 0 ? "+" : "") + fixed(diff, 1) + ")";
    }
    const FaultEvidence& e = evidence_[run];
    const std::string note = std::string(e.isolating_throughout ? "stayed in ISOLATE" : "left ISOLATE") +
                             "; failed coil current <= " + fixed(e.max_failed_coil_current_a * 1e3, 2) + " mA";
    const bool held = e.isolating_throughout && e.max_failed_coil_current_a == 0.0;
    sec.rows.push_back({label + ": |T| at 1, 5, 20 Hz (vs nominal)", "function maintained", measured, "dB",
                        met_if(held && worst <= 3.0, nominal == tones_.end() ? NAN : worst), note});
    series.push_back({"tones, " + label, t});
  }
  plot_bode(ctx.figure_dir + "/coil_failures.png", "Transmissibility along x with failed coils", series);
  sec.images.push_back("coil_failures.png");
  return sec;
}

}  // namespace mvip::verification
