// Item 5 (Fig. 8): the same wrench sequence allocated by the minimum-energy
// allocator (the flight one) and by a min-max-current allocator; power over
// time and the energy ratio. Two sequences: 1 s of the lock-step worst-case
// run (0.1 g at 3 Hz along x: large, but a single force direction, which the
// eight coils share evenly under both criteria), and in the full campaign 1 s
// of a CALIBRATE run, whose sweep and chirp command all six axes at once, as
// the paper's Fig. 8 input does.
#pragma once

#include <optional>

#include "mvip/verification/metrics.hpp"
#include "scenario.hpp"

namespace mvip::verification {

class AllocationEnergyScenario final : public Scenario {
 public:
  explicit AllocationEnergyScenario(bool with_calibrate_run) : with_calibrate_run_(with_calibrate_run) {}
  std::string name() const override { return "allocation-energy"; }
  std::vector<RunPlan> runs(const ScenarioContext& ctx) const override;
  void observe(const ScenarioContext& ctx, const RunPlan& plan, const RunOutcome& run) override;
  Section section(const ScenarioContext& ctx) override;

 private:
  bool with_calibrate_run_;
  std::optional<EnergyComparison> worst_case_;  // 1 s of the worst case
  std::optional<EnergyComparison> six_axis_;    // 1 s of CALIBRATE
  std::string failure_;
};

}  // namespace mvip::verification
