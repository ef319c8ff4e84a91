// Item 8 (section 2.2, eq. 2): the stator shaken at 0.1 g, 3 Hz along x, in
// lock-step and in real time: attenuation at 3 Hz (lock-in) and the peak
// relative displacement against the stroke.
#pragma once

#include <map>

#include "scenario.hpp"

namespace mvip::verification {

class WorstCaseScenario final : public Scenario {
 public:
  explicit WorstCaseScenario(bool with_realtime) : with_realtime_(with_realtime) {}
  std::string name() const override { return "worst-case"; }
  std::vector<RunPlan> runs(const ScenarioContext& ctx) const override;
  void observe(const ScenarioContext& ctx, const RunPlan& plan, const RunOutcome& run) override;
  Section section(const ScenarioContext& ctx) override;
  std::vector<Headline> headlines() const override;

 private:
  struct Measured {
    double attenuation_db, peak_displacement_m;
  };
  bool with_realtime_;
  std::map<std::string, Measured> measured_;
  std::map<std::string, std::string> failures_;
};

}  // namespace mvip::verification
