// Item 5 (Fig. 8): the same wrench sequence allocated by the minimum-energy
// allocator (the flight one) and by a min-max-current allocator; power over
// time and the energy ratio. The sequence: the lock-step worst-case run (0.1 g
// at 3 Hz), whose wrenches are large enough for the two to differ; a
// contour's are a few mN in orbit.
#pragma once

#include <optional>

#include "mvip/verification/metrics.hpp"
#include "scenario.hpp"

namespace mvip::verification {

class AllocationEnergyScenario final : public Scenario {
 public:
  std::string name() const override { return "allocation-energy"; }
  std::vector<RunPlan> runs(const ScenarioContext& ctx) const override { return {ctx.plans.worst_case()}; }
  void observe(const ScenarioContext& ctx, const RunPlan& plan, const RunOutcome& run) override;
  Section section(const ScenarioContext& ctx) override;

 private:
  std::optional<EnergyComparison> energy_;
  std::string failure_;
};

}  // namespace mvip::verification
