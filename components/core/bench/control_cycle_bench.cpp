// One full flight control cycle as the 2 kHz loop runs it, end to end in the
// core: PSD pose solution (eq. 9), six I-PD loops with acceleration
// compensation, feedback linearisation (eq. 17), coil positions in the yokes
// (eq. 20), force constants (eq. 11) and the constrained allocation
// (eqs. 21-26). Target: median <= 5 us.
#include <benchmark/benchmark.h>

#include "mvip/core/actuation_matrix.hpp"
#include "mvip/core/actuator_model.hpp"
#include "mvip/core/coil_geometry.hpp"
#include "mvip/core/current_allocator.hpp"
#include "mvip/core/feedback_linearisation.hpp"
#include "mvip/core/platform_config_loader.hpp"
#include "mvip/core/platform_controller.hpp"
#include "mvip/core/psd_pose_solver.hpp"

namespace {

using namespace mvip::core;

struct ControlCycle {
  PlatformConfig config = load_platform_config(MVIP_DEFAULT_PLATFORM_FILE);
  PsdPoseSolver pose_solver{config.psd_arms_m};
  PlatformController controller{config.control, config.mass_kg, config.inertia_kgm2};
  FeedbackLinearisation linearisation{config};
  CoilGeometry geometry{config.l1_m, config.l2_m};
  CurrentAllocator allocator{actuation_matrix(config.l1_m, config.l2_m), config.limits.current_limit_a};

  Vec8 run(const Vec6& psd, const Vec6& accel, const Vec6& velocity) {
    const Pose pose = pose_solver.solve_pose(psd);
    const Vec6 virtual_wrench = controller.step(Pose{}, pose, accel);
    const Vec6 wrench = linearisation.command_wrench(virtual_wrench, pose.as_vector(), velocity);
    const Vec8 q = force_constants(config.actuators, geometry.coil_positions_in_yokes(pose));
    return allocator.allocate(wrench, q, all_coils_healthy()).currents;
  }
};

void BM_FullControlCycle(benchmark::State& state) {
  ControlCycle cycle;
  Vec6 psd;
  psd << 1e-4, -2e-4, 5e-5, 3e-4, -1e-4, 2e-4;  // a floater off centre by a few 0.1 mm
  const Vec6 accel = (Vec6() << 1e-3, -2e-3, 5e-4, 0, 0, 0).finished();
  const Vec6 velocity = (Vec6() << 1e-4, 0, -1e-4, 0, 1e-3, 0).finished();
  int k = 0;
  for (auto _ : state) {
    psd(0) = 1e-4 + 1e-7 * (k++ & 15);  // keep the loops' state moving
    benchmark::DoNotOptimize(cycle.run(psd, accel, velocity));
  }
}
BENCHMARK(BM_FullControlCycle);

}  // namespace
