// Allocation energy (paper Fig. 8): the same wrench sequence allocated by the
// minimum-energy QP (core::CurrentAllocator, the flight allocator) and by the
// min-max-current contrast (core::MinMaxCurrentAllocator), each frame at its
// own pose (Q(y, z) of eq. 11 with the controller's actuator model).
#include <cmath>
#include <stdexcept>

#include "channels.hpp"
#include "mvip/core/actuation_matrix.hpp"
#include "mvip/core/actuator_model.hpp"
#include "mvip/core/coil_geometry.hpp"
#include "mvip/core/current_allocator.hpp"
#include "mvip/core/min_max_allocator.hpp"
#include "mvip/verification/metrics.hpp"

namespace mvip::verification {

EnergyComparison compare_allocators(const RunRecord& rec, const core::PlatformConfig& platform,
                                    double coil_resistance_ohm) {
  const char* who = "compare_allocators";
  detail::require_frames(rec, who);
  if (!std::isfinite(coil_resistance_ohm) || !(coil_resistance_ohm > 0.0)) {
    throw std::invalid_argument(std::string(who) + ": coil_resistance_ohm must be finite and > 0");
  }
  const core::Mat68 c_k = core::actuation_matrix(platform.l1_m, platform.l2_m);
  const core::CoilGeometry geometry(platform.l1_m, platform.l2_m);
  const core::CurrentAllocator min_energy(c_k, platform.limits.current_limit_a);
  const core::MinMaxCurrentAllocator min_max(c_k, platform.limits.current_limit_a);
  const core::CoilMask healthy = core::all_coils_healthy();

  EnergyComparison e;
  double energy_min_energy = 0.0, energy_min_max = 0.0;
  for (const auto& f : rec.frames) {
    const core::Vec6 wrench = Eigen::Map<const core::Vec6>(f.wrench.data());
    const core::Vec6 pose = Eigen::Map<const core::Vec6>(f.pose.data());
    if (!wrench.allFinite() || !pose.allFinite()) {
      throw std::invalid_argument(std::string(who) + ": non-finite wrench or pose at frame " + std::to_string(f.frame));
    }
    const core::Vec8 q =
        core::force_constants(platform.actuators, geometry.coil_positions_in_yokes(core::Pose::from_vector(pose)));
    const double p_me = coil_resistance_ohm * min_energy.allocate(wrench, q, healthy).currents.squaredNorm();
    const double p_mm = coil_resistance_ohm * min_max.allocate(wrench, q, healthy).currents.squaredNorm();
    e.t_s.push_back(rec.time_of(f));
    e.power_min_energy_w.push_back(p_me);
    e.power_min_max_w.push_back(p_mm);
    energy_min_energy += p_me;
    energy_min_max += p_mm;
  }
  e.energy_ratio = energy_min_max > 0.0 ? energy_min_energy / energy_min_max : 1.0;
  return e;
}

}  // namespace mvip::verification
