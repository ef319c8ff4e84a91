#include "scenarios/allocation_energy.hpp"

#include "figures.hpp"

namespace mvip::verification {

void AllocationEnergyScenario::observe(const ScenarioContext& ctx, const RunPlan&, const RunOutcome& run) {
  if (!run.ok()) {
    failure_ = run.failure;
    return;
  }
  const Schedule& s = ctx.plans.schedule();
  energy_ = compare_allocators(run.record.window(s.worst_from_s, s.worst_from_s + 1.0), ctx.platform);
}

Section AllocationEnergyScenario::section(const ScenarioContext& ctx) {
  Section sec{"Allocation energy (Fig. 8)",
              "One second of the lock-step worst-case run (as the paper's 1 s): each frame's commanded wrench "
              "re-allocated at its pose by core::CurrentAllocator (minimum energy, the flight allocator) and "
              "core::MinMaxCurrentAllocator; power as sum of I^2 (equal coil resistances: the ratio is the energy ratio).",
              {}, {}};
  if (!energy_) {
    sec.rows.push_back({"worst-case run", "—", "failed", "", "no", failure_});
    return sec;
  }
  sec.rows.push_back({"energy, minimum-energy / min-max allocation", "< 1 (Fig. 8: always less)",
                      fixed(energy_->energy_ratio, 3), "", met_if(energy_->energy_ratio < 1.0, energy_->energy_ratio),
                      "same wrenches at the same poses"});
  plot_time_series(ctx.figure_dir + "/allocation_power.png", "Allocation power, 1 s of the worst case (platform time)",
                   "sum I^2 (A^2)", {thinned("minimum energy", energy_->t_s, energy_->power_min_energy_w, 4000),
                                     thinned("min-max current", energy_->t_s, energy_->power_min_max_w, 4000)});
  sec.images.push_back("allocation_power.png");
  return sec;
}

}  // namespace mvip::verification
