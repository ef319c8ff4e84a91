#include <benchmark/benchmark.h>

#include <cmath>

#include "mvip/core/coupling_estimator.hpp"
#include "mvip/core/platform_config.hpp"
#include "mvip/core/platform_controller.hpp"

using namespace mvip::core;

static void BM_PlatformControllerStep(benchmark::State& state) {
  const PlatformConfig p;
  PlatformController c(default_tuned_control(), p.mass_kg, p.inertia_kgm2);
  Mat6 r = Mat6::Identity();
  r(0, 1) = 0.1;
  c.set_rectification(r);
  Pose y;
  Vec6 a = Vec6::Constant(1e-3);
  double t = 0.0;
  for (auto _ : state) {
    y.position.x() = 1e-4 * std::sin(t);
    t += 5e-4;
    benchmark::DoNotOptimize(c.step(Pose{}, y, a));
  }
}
BENCHMARK(BM_PlatformControllerStep);

static void BM_CouplingEstimatorUpdate(benchmark::State& state) {
  const PlatformConfig p;
  CouplingEstimator est(p.mass_kg, p.inertia_kgm2);
  Vec6 f = Vec6::LinSpaced(-2.0, 3.0), a = Vec6::Constant(0.1);
  for (auto _ : state) {
    f(0) = -f(0);
    est.update(f, a);
    benchmark::DoNotOptimize(est.coupling().data());
  }
}
BENCHMARK(BM_CouplingEstimatorUpdate);
