// Item 2 (Fig. 11a): a true 1 mm step of the x setpoint in ISOLATE (no ramp),
// started at a known platform time: overshoot, rise and settling time (2 %).
#pragma once

#include <optional>

#include "mvip/verification/metrics.hpp"
#include "scenario.hpp"

namespace mvip::verification {

class StepScenario final : public Scenario {
 public:
  std::string name() const override { return "step"; }
  std::vector<RunPlan> runs(const ScenarioContext& ctx) const override { return {ctx.plans.step()}; }
  void observe(const ScenarioContext& ctx, const RunPlan& plan, const RunOutcome& run) override;
  Section section(const ScenarioContext& ctx) override;

 private:
  std::optional<StepMetrics> metrics_;
  std::vector<double> t_, x_um_;
  std::string failure_;
};

}  // namespace mvip::verification
