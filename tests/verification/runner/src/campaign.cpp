#include "campaign.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

#include "mvip/core/platform_config_loader.hpp"
#include "scenarios/allocation_energy.hpp"
#include "scenarios/contour.hpp"
#include "scenarios/coil_failures.hpp"
#include "scenarios/noise.hpp"
#include "scenarios/rectification.hpp"
#include "scenarios/step_response.hpp"
#include "scenarios/transmissibility.hpp"
#include "scenarios/worst_case.hpp"

namespace mvip::verification {

std::vector<std::unique_ptr<Scenario>> scenarios_for(Subset subset) {
  std::vector<std::unique_ptr<Scenario>> s;
  const bool full = subset == Subset::kFull;
  s.push_back(std::make_unique<TransmissibilityScenario>(full ? "xyz" : "x", full));
  s.push_back(std::make_unique<NoiseScenario>(full));
  if (full) s.push_back(std::make_unique<StepScenario>());
  s.push_back(std::make_unique<ContourScenario>());
  s.push_back(std::make_unique<WorstCaseScenario>(full));
  s.push_back(std::make_unique<AllocationEnergyScenario>(full));
  if (full) s.push_back(std::make_unique<CoilFailureScenario>());
  if (full) s.push_back(std::make_unique<RectificationScenario>());
  return s;
}

Campaign::Campaign(CampaignOptions options, core::PlatformConfig platform)
    : options_(std::move(options)), platform_(std::move(platform)) {
  if (options_.domain_count == 0 || options_.domain_base + options_.domain_count > 233) {
    throw std::invalid_argument("campaign: DDS domains " + std::to_string(options_.domain_base) + ".." +
                                std::to_string(options_.domain_base + options_.domain_count - 1) + " outside 0..232");
  }
}

std::string Campaign::write_com_platform(const core::PlatformConfig& nominal, const core::Vec3& offset,
                                         const std::string& dir) {
  core::PlatformConfig shifted = nominal;
  shifted.truth.com_offset_m = offset;
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/com_shift_platform.yaml";
  std::ofstream out(path);
  out << "# mvip-verify: the default platform with the payload's centre of mass shifted (plant only)\n"
      << core::to_yaml(shifted);
  if (!out) throw std::runtime_error("cannot write " + path);
  return path;
}

CampaignResult Campaign::run(std::vector<std::unique_ptr<Scenario>> scenarios, const Progress& progress) {
  const auto started = std::chrono::steady_clock::now();
  const RunPlans plans(options_.subset,
                       write_com_platform(platform_, RectificationScenario::com_offset(), options_.work_dir));
  const ScenarioContext ctx{plans, options_.figure_dir, platform_};
  std::vector<RunPlan> order;
  std::set<std::string> seen;
  for (const auto& s : scenarios) {
    for (auto& p : s->runs(ctx)) {
      if (seen.insert(p.name).second) order.push_back(std::move(p));
    }
  }
  CampaignResult result;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const RunPlan& plan = order[i];
    const RunEnvironment env{options_.dds, options_.domain_base + static_cast<std::uint32_t>(i % options_.domain_count),
                             options_.tap_dds};
    progress("run " + std::to_string(i + 1) + "/" + std::to_string(order.size()) + " " + plan.name + " (" + plan.pacing +
             ", domain " + std::to_string(env.domain) + ", to " + fixed(plan.end_s, 1) + " s platform time)");
    const RunOutcome out = execute(plan, env);
    const double platform_s = out.record.frames.empty() ? 0.0 : out.record.time_of(out.record.frames.back());
    result.timings.push_back({plan.name, plan.pacing, out.ok() ? "ok" : out.failure, out.wall_s, platform_s,
                              out.counts.frames, out.counts.missing_wrench, out.counts.missing_currents});
    progress("  " + std::string(out.ok() ? "ok" : "FAILED: " + out.failure) + " in " + fixed(out.wall_s, 1) +
             " s wall, ISOLATE at " + fixed(out.isolate_at_s, 2) + " s" + (out.calibration.empty() ? "" :
             ", CALIBRATE " + out.calibration) + (out.ok() ? "" : "\n" + out.logs));
    for (const auto& s : scenarios) {
      for (const auto& p : s->runs(ctx)) {
        if (p.name != plan.name) continue;
        try {
          s->observe(ctx, plan, out);
        } catch (const std::exception& e) {  // a run too short or broken for a metric: say so, go on
          RunOutcome broken;
          broken.failure = std::string("analysis: ") + e.what();
          s->observe(ctx, plan, broken);
        }
      }
    }
  }
  for (const auto& s : scenarios) {
    try {
      result.sections.push_back(s->section(ctx));
    } catch (const std::exception& e) {  // e.g. nothing to plot: the section says so, the others still appear
      result.sections.push_back(Section{s->name(), "", {{s->name(), "—", "failed", "", "no", e.what()}}, {}});
    }
    for (const auto& h : s->headlines()) result.headlines.push_back(h);
  }
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace mvip::verification
