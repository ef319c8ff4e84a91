#include "scenarios/allocation_energy.hpp"

#include "figures.hpp"
#include "mvip/bus/messages.hpp"

namespace mvip::verification {
namespace {

// The platform time of the first frame commanded in CALIBRATE; negative if none.
double calibrate_start_s(const RunRecord& r) {
  for (const auto& f : r.frames) {
    if (f.mode == static_cast<std::uint8_t>(msg::Mode::kCalibrate)) return static_cast<double>(f.frame) / r.rate_hz;
  }
  return -1.0;
}

}  // namespace

std::vector<RunPlan> AllocationEnergyScenario::runs(const ScenarioContext& ctx) const {
  std::vector<RunPlan> out = {ctx.plans.worst_case()};
  if (with_calibrate_run_) out.push_back(ctx.plans.com_shift(true));
  return out;
}

void AllocationEnergyScenario::observe(const ScenarioContext& ctx, const RunPlan& plan, const RunOutcome& run) {
  if (!run.ok()) {
    failure_ += (failure_.empty() ? "" : "; ") + plan.name + ": " + run.failure;
    return;
  }
  if (plan.name == ctx.plans.worst_case().name) {
    const Schedule& s = ctx.plans.schedule();
    worst_case_ = compare_allocators(run.record.window(s.worst_from_s, s.worst_from_s + 1.0), ctx.platform);
    return;
  }
  const double t0 = calibrate_start_s(run.record);
  if (t0 >= 0.0) six_axis_ = compare_allocators(run.record.window(t0 + 10.0, t0 + 11.0), ctx.platform);
}

Section AllocationEnergyScenario::section(const ScenarioContext& ctx) {
  Section sec{"Allocation energy (Fig. 8)",
              "One second of commanded wrenches (as the paper's 1 s), each frame's re-allocated at its pose by "
              "core::CurrentAllocator (minimum energy, the flight allocator) and core::MinMaxCurrentAllocator; power "
              "as sum of I^2 (equal coil resistances: the ratio is the energy ratio). Two sequences: the worst case "
              "(a force along x only, which the coils share evenly under both criteria) and, in the full campaign, "
              "10-11 s into a CALIBRATE run, whose sweep and wrench chirp command all six axes at once.",
              {}, {}};
  const auto row = [&](const char* what, const std::optional<EnergyComparison>& e) {
    if (!e) {
      sec.rows.push_back({what, "—", "failed", "", "no", failure_});
      return;
    }
    sec.rows.push_back({std::string("energy, minimum-energy / min-max allocation, ") + what, "< 1 (Fig. 8: always less)",
                        fixed(e->energy_ratio, 3), "", met_if(e->energy_ratio < 1.0, e->energy_ratio),
                        "same wrenches at the same poses"});
  };
  row("worst case (x only)", worst_case_);
  if (with_calibrate_run_) row("six axes (CALIBRATE)", six_axis_);
  const auto& shown = six_axis_ ? six_axis_ : worst_case_;
  if (!shown) return sec;
  plot_time_series(ctx.figure_dir + "/allocation_power.png",
                   std::string("Allocation power, 1 s of ") + (six_axis_ ? "CALIBRATE (six axes)" : "the worst case"),
                   "sum I^2 (A^2)", {thinned("minimum energy", shown->t_s, shown->power_min_energy_w, 4000),
                                     thinned("min-max current", shown->t_s, shown->power_min_max_w, 4000)});
  sec.images.push_back("allocation_power.png");
  return sec;
}

}  // namespace mvip::verification
