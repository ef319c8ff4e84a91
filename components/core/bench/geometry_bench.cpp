// The per-cycle geometry chain: PSD readings -> pose (eq. 9) -> coil
// positions in their yokes (eq. 20) -> force constants (eq. 11).
#include <benchmark/benchmark.h>

#include "mvip/core/actuator_model.hpp"
#include "mvip/core/coil_geometry.hpp"
#include "mvip/core/psd_pose_solver.hpp"

namespace mvip::core {
namespace {

void BM_PoseCoilsForceConstants(benchmark::State& state) {
  const PsdPoseSolver solver({0.10, 0.11, 0.09});
  const CoilGeometry geometry(0.12, 0.10);
  std::array<ActuatorModel, kCoils> models;
  models.fill(calibrated_fem_model(12.312));
  Vec6 psd = solver.measure(axis_to_eq8_order((Vec6() << 1e-3, -2e-3, 5e-4, 0.01, -0.02, 0.03).finished()));
  for (auto _ : state) {
    benchmark::DoNotOptimize(psd);
    const Pose pose = solver.solve_pose(psd);
    const Vec8 q = force_constants(models, geometry.coil_positions_in_yokes(pose));
    benchmark::DoNotOptimize(q);
  }
}
BENCHMARK(BM_PoseCoilsForceConstants);

void BM_CoilPositionsInYokes(benchmark::State& state) {
  const CoilGeometry geometry(0.12, 0.10);
  Pose pose{Vec3(1e-3, -2e-3, 5e-4), Vec3(0.01, -0.02, 0.03)};
  for (auto _ : state) {
    benchmark::DoNotOptimize(pose);
    benchmark::DoNotOptimize(geometry.coil_positions_in_yokes(pose));
  }
}
BENCHMARK(BM_CoilPositionsInYokes);

}  // namespace
}  // namespace mvip::core
