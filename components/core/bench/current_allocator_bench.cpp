// Allocation cost per control cycle, with and without the current limit active.
#include <benchmark/benchmark.h>

#include <cmath>

#include "mvip/core/actuation_matrix.hpp"
#include "mvip/core/current_allocator.hpp"
#include "mvip/core/min_max_allocator.hpp"

using namespace mvip::core;

namespace {

Vec8 force_constants() {
  Vec8 q;
  for (int i = 0; i < kCoils; ++i) q(i) = 0.92 * 12.31 * (1.0 + 0.05 * std::sin(3.1 * i));
  return q;
}

// A wrench reachable only with both circulating null-space modes used: the
// unconstrained optimum drives coils 7 and 8 to ~2.5 A, the answer pins them at 2 A.
Vec6 saturating_wrench(const Vec8& q) {
  Vec8 witness;
  witness << 2, 2, 2, -2, 2, 2, -2, 2;
  return actuation_matrix(0.12, 0.10) * q.cwiseProduct(0.85 * witness);
}

void run(benchmark::State& state, const Vec6& wrench, std::size_t expected_saturated) {
  const CurrentAllocator alloc(actuation_matrix(0.12, 0.10), 2.0);
  const Vec8 q = force_constants();
  const AllocationResult check = alloc.allocate(wrench, q, all_coils_healthy());
  if (check.saturated.count() < expected_saturated || !check.feasible) {
    state.SkipWithError("benchmark premise (saturation/feasibility) not met");
    return;
  }
  for (auto _ : state) {
    AllocationResult r = alloc.allocate(wrench, q, all_coils_healthy());
    benchmark::DoNotOptimize(r);
  }
  state.counters["saturated"] = static_cast<double>(check.saturated.count());
  state.counters["iterations"] = check.iterations;
}

void BM_AllocUnsaturated(benchmark::State& state) {
  Vec6 f;
  f << 3.0, -2.0, 5.0, 0.2, -0.1, 0.3;
  run(state, f, 0);
}

void BM_AllocLimitActive(benchmark::State& state) { run(state, saturating_wrench(force_constants()), 2); }

void BM_AllocOutOfReach(benchmark::State& state) {
  const CurrentAllocator alloc(actuation_matrix(0.12, 0.10), 2.0);
  const Vec8 q = force_constants();
  Vec6 f;
  f << 80.0, -60.0, 120.0, 6.0, -4.0, 3.0;
  for (auto _ : state) {
    AllocationResult r = alloc.allocate(f, q, all_coils_healthy());
    benchmark::DoNotOptimize(r);
  }
}

void BM_AllocMinMaxContrast(benchmark::State& state) {
  const MinMaxCurrentAllocator alloc(actuation_matrix(0.12, 0.10), 2.0);
  const Vec8 q = force_constants();
  Vec6 f;
  f << 3.0, -2.0, 5.0, 0.2, -0.1, 0.3;
  for (auto _ : state) {
    AllocationResult r = alloc.allocate(f, q, all_coils_healthy());
    benchmark::DoNotOptimize(r);
  }
}

}  // namespace

BENCHMARK(BM_AllocUnsaturated);
BENCHMARK(BM_AllocLimitActive);
BENCHMARK(BM_AllocOutOfReach);
BENCHMARK(BM_AllocMinMaxContrast);
