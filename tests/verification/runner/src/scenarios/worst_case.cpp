#include "scenarios/worst_case.hpp"

#include <algorithm>
#include <cmath>

#include "mvip/verification/metrics.hpp"

namespace mvip::verification {
namespace {

constexpr double kStrokeM = 5e-3;  // half of the 10 mm range each way
constexpr double kEq2DisplacementM = 0.1 * 9.81 / (4 * M_PI * M_PI * 9.0);  // A / omega^2 at 3 Hz

}  // namespace

std::vector<RunPlan> WorstCaseScenario::runs(const ScenarioContext& ctx) const {
  std::vector<RunPlan> out = {ctx.plans.worst_case()};
  if (with_realtime_) out.push_back(ctx.plans.realtime());
  return out;
}

void WorstCaseScenario::observe(const ScenarioContext& ctx, const RunPlan& plan, const RunOutcome& run) {
  if (!run.ok()) {
    failures_[plan.name] = run.failure;
    return;
  }
  const Schedule& s = ctx.plans.schedule();
  const double shift = plan.name == "realtime" ? s.realtime_onset_s - s.worst_onset_s : 0.0;
  const RunRecord w = run.record.window(s.worst_from_s + shift, s.worst_to_s + shift);
  const auto t = transmissibility_tones(w, 0, {3.0});
  double peak = 0.0;
  // From the onset: the transient right after it is the largest excursion.
  for (const auto& f : run.record.window(s.worst_onset_s + shift, s.worst_to_s + shift).frames) {
    peak = std::max({peak, std::abs(f.pose[0]), std::abs(f.pose[1]), std::abs(f.pose[2])});
  }
  measured_[plan.name] = Measured{20.0 * std::log10(t.at(0).magnitude), peak};
}

Section WorstCaseScenario::section(const ScenarioContext&) {
  Section sec{"Worst case: 0.1 g at 3 Hz (section 2.2, eq. 2)",
              "Stator acceleration 0.981 m/s^2 at 3 Hz along x from rest (the onset steps the stator's velocity). "
              "Attenuation: floater over stator acceleration at 3 Hz by lock-in over 4 s from 2 s after the onset. "
              "Peak relative displacement: the largest |x|, |y|, |z| of the relative pose from the onset on. Eq. 2's "
              "stator displacement amplitude is " + fixed(kEq2DisplacementM * 1e3, 2) + " mm.",
              {}, {}};
  for (const auto& [run, why] : failures_) sec.rows.push_back(FigureRow{run + " run", "—", "failed", "", "no", why});
  for (const auto& [run, m] : measured_) {
    const std::string where = run == "realtime" ? " (real time)" : " (lock-step)";
    sec.rows.push_back({"attenuation at 3 Hz" + where, "-40 dB/dec from 0.8 Hz: about -23", fixed(m.attenuation_db, 1),
                        "dB", met_if(m.attenuation_db <= -20.0, m.attenuation_db), "met if <= -20 dB"});
    sec.rows.push_back({"peak relative displacement" + where, "within the 5 mm stroke",
                        fixed(m.peak_displacement_m * 1e3, 2), "mm", met_if(m.peak_displacement_m < kStrokeM,
                        m.peak_displacement_m), ""});
  }
  return sec;
}

std::vector<Headline> WorstCaseScenario::headlines() const {
  const auto it = measured_.find("worst-case");
  if (it == measured_.end()) return {{"worst_case_attenuation_db", NAN}, {"worst_case_peak_displacement_mm", NAN}};
  return {{"worst_case_attenuation_db", it->second.attenuation_db},
          {"worst_case_peak_displacement_mm", it->second.peak_displacement_m * 1e3}};
}

}  // namespace mvip::verification
