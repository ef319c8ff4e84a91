// Item 1 (paper Fig. 15): floater over stator acceleration along x, y and z,
// by stepped sines (one multi-tone dwell per axis, each tone read by lock-in)
// and, in the full campaign, by a logarithmic sweep (Welch H1). Cut-off,
// peak and the fitted slopes come from the tones.
#pragma once

#include <map>

#include "mvip/verification/metrics.hpp"
#include "scenario.hpp"

namespace mvip::verification {

class TransmissibilityScenario final : public Scenario {
 public:
  explicit TransmissibilityScenario(std::string axes, bool with_sweep) : axes_(std::move(axes)), with_sweep_(with_sweep) {}
  std::string name() const override { return "transmissibility"; }
  std::vector<RunPlan> runs(const ScenarioContext& ctx) const override;
  void observe(const ScenarioContext& ctx, const RunPlan& plan, const RunOutcome& run) override;
  Section section(const ScenarioContext& ctx) override;
  std::vector<Headline> headlines() const override;

  // The stepped-sine points of an axis (empty if its run failed); the failure
  // and rectification scenarios compare against the x points.
  const std::vector<TonePoint>& tones(char axis) const;

 private:
  std::string axes_;
  bool with_sweep_;
  std::map<char, std::vector<TonePoint>> tones_, sweeps_;
  std::map<char, std::string> failures_;
};

}  // namespace mvip::verification
