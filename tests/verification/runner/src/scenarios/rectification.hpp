// Item 6 (section 4.4, eqs. 30-31): a payload that shifts the centre of mass
// (the plant's truth.com_offset_m; the flight software keeps the nominal
// model), once without and once after CALIBRATE (the RLS estimate of R_cp,
// applied as R_rt if it converges). For each: the calibration's outcome, the
// x step with the rotation it couples into, and |T| along x at a few tones.
#pragma once

#include <map>
#include <optional>

#include "mvip/verification/metrics.hpp"
#include "scenario.hpp"

namespace mvip::verification {

class RectificationScenario final : public Scenario {
 public:
  std::string name() const override { return "rectification"; }
  std::vector<RunPlan> runs(const ScenarioContext& ctx) const override;
  void observe(const ScenarioContext& ctx, const RunPlan& plan, const RunOutcome& run) override;
  Section section(const ScenarioContext& ctx) override;

  static core::Vec3 com_offset() { return core::Vec3(0.002, -0.002, 0.005); }

 private:
  struct Measured {
    StepMetrics step;
    double max_rotation_rad;
    std::vector<TonePoint> tones;
    std::string calibration;
  };
  std::map<std::string, Measured> measured_;
  std::map<std::string, std::string> failures_;
};

}  // namespace mvip::verification
