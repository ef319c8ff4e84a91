// Item 3 (Table 3, Figs. 11b and 12): static noise in ISOLATE with the
// modelled sensor noise and quantisation, the stator at rest: the quiet part
// of the nominal x run (lock-step) and of the real-time run.
#pragma once

#include <map>

#include "mvip/verification/metrics.hpp"
#include "scenario.hpp"

namespace mvip::verification {

class NoiseScenario final : public Scenario {
 public:
  explicit NoiseScenario(bool with_realtime) : with_realtime_(with_realtime) {}
  std::string name() const override { return "noise"; }
  std::vector<RunPlan> runs(const ScenarioContext& ctx) const override;
  void observe(const ScenarioContext& ctx, const RunPlan& plan, const RunOutcome& run) override;
  Section section(const ScenarioContext& ctx) override;
  std::vector<Headline> headlines() const override;

 private:
  struct Measured {
    NoiseMetrics noise;
    double window_s = 0.0;
    std::vector<std::pair<double, double>> spectrum_y;
  };
  bool with_realtime_;
  std::map<std::string, Measured> measured_;  // by run name
  std::map<std::string, std::string> failures_;
};

}  // namespace mvip::verification
