// One 2 kHz loop period of the simulator: PlantModel::advance(0.0005) (five
// RK4 substeps at 10 kHz) plus one SensorModel sample. Real-time factor =
// 500 us / time per iteration; the simulator needs >= 50x.
#include <benchmark/benchmark.h>

#include "mvip/core/plant_model.hpp"
#include "mvip/core/sensor_model.hpp"

using namespace mvip::core;

namespace {

void plant_loop_period(benchmark::State& st, const char* excitation) {
  PlatformConfig c;
  c.gravity_on = true;
  c.cable.stiffness = Vec6::Constant(50.0);
  c.cable.damping = Vec6::Constant(0.5);
  c.truth.com_offset_m = Vec3(0.001, -0.002, 0.005);
  PlantModel plant(c);
  SensorModel sensors(c, 1);
  plant.set_excitation(make_excitation(excitation));
  Vec8 currents;
  currents << 0.1, 0.8, -0.1, 0.8, 0.1, 0.8, -0.1, 0.8;  // roughly holds 1 g
  plant.set_currents(currents);
  for (auto _ : st) {
    plant.advance(0.0005);
    const PlantState state = plant.state();
    SensorSample s = sensors.sample(state);
    benchmark::DoNotOptimize(s);
    // Open loop it drifts; re-centre so every iteration does the same work.
    if (state.relative.position.norm() > 2e-3) plant.set_relative_state(Pose{});
  }
  st.counters["real_time_factor"] = benchmark::Counter(
      0.0005 * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(plant_loop_period, random, "random:z:1e-3:0.5:50:3");
BENCHMARK_CAPTURE(plant_loop_period, worst_case, "worst-case:x");
BENCHMARK_CAPTURE(plant_loop_period, none, "none");

}  // namespace
