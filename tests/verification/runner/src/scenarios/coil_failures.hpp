// Item 7: transmissibility along x with each single coil open, and with a
// recoverable double failure (one horizontal, one vertical coil: 1 and 2,
// docs/operations.md), against the nominal run at the same tones. The coils
// open at kQuietFromS in ISOLATE; FDIR drops them from the allocation.
#pragma once

#include <map>

#include "mvip/verification/metrics.hpp"
#include "scenario.hpp"

namespace mvip::verification {

class CoilFailureScenario final : public Scenario {
 public:
  std::string name() const override { return "coil-failures"; }
  std::vector<RunPlan> runs(const ScenarioContext& ctx) const override;
  void observe(const ScenarioContext& ctx, const RunPlan& plan, const RunOutcome& run) override;
  Section section(const ScenarioContext& ctx) override;

  static std::vector<std::vector<int>> failures();

 private:
  // What the record says about a failure run's analysis window: the mode of
  // every command, and the largest current any failed coil still carried.
  struct FaultEvidence {
    bool isolating_throughout = false;
    double max_failed_coil_current_a = 0.0;
  };
  std::map<std::string, std::vector<TonePoint>> tones_;  // by run name, nominal-x included
  std::map<std::string, FaultEvidence> evidence_;
  std::map<std::string, std::string> failures_;
};

// 20 log10 |T| of the point nearest f_hz.
double db_at(const std::vector<TonePoint>& points, double f_hz);

}  // namespace mvip::verification
