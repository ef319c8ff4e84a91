// Item 4 (Fig. 13): the 6 mm circle in the x-y plane, tracking error per axis
// against the reference the control's own SetpointProgram gives each frame,
// and contour error.
#pragma once

#include <optional>

#include "mvip/verification/metrics.hpp"
#include "scenario.hpp"

namespace mvip::verification {

class ContourScenario final : public Scenario {
 public:
  std::string name() const override { return "contour"; }
  std::vector<RunPlan> runs(const ScenarioContext& ctx) const override { return {ctx.plans.contour()}; }
  void observe(const ScenarioContext& ctx, const RunPlan& plan, const RunOutcome& run) override;
  Section section(const ScenarioContext& ctx) override;
  std::vector<Headline> headlines() const override;

 private:
  std::optional<ContourMetrics> metrics_;
  std::vector<double> t_, x_mm_, y_mm_, ex_um_, ey_um_;
  std::string failure_;
};

// The reference (x, y) of each frame of `rec`, in frame order: the control's
// SetpointProgram for `setpoint` replayed frame by frame, in ISOLATE from isolate_at_s.
std::vector<std::array<double, 2>> replay_reference(const RunRecord& rec, const std::string& setpoint,
                                                    double start_at_s, double isolate_at_s);

}  // namespace mvip::verification
