// Helpers shared by the plant tests: a simulator on the shipped platform and
// a loop that answers every frame like the allocation component would.
#pragma once

#include <algorithm>
#include <vector>

#include "mvip/plant/plant_simulator.hpp"

namespace mvip::plant::test {

inline msg::CoilCurrents currents(const core::Vec8& amps, std::uint64_t sensor_seq = 0) {
  msg::CoilCurrents c;
  c.current = amps;
  c.sensor_seq = sensor_seq;
  return c;
}

// Runs `frames` frames, applying `amps` before each one (a live allocator).
inline std::vector<msg::SensorFrame> run_answered(PlantSimulator& sim, int frames,
                                                  const core::Vec8& amps = core::Vec8::Zero()) {
  std::vector<msg::SensorFrame> out;
  for (int i = 0; i < frames; ++i) {
    sim.apply(currents(amps));
    out.push_back(sim.next_frame());
  }
  return out;
}

inline int frames_for(const PlantSimulator& sim, double seconds) {
  return static_cast<int>(seconds / sim.period_s() + 0.5);
}

inline std::vector<msg::Event> events_with_code(PlantSimulator& sim, std::uint32_t code) {
  std::vector<msg::Event> all;
  sim.take_events(all);
  std::vector<msg::Event> out;
  std::copy_if(all.begin(), all.end(), std::back_inserter(out), [&](const auto& e) { return e.code == code; });
  return out;
}

}  // namespace mvip::plant::test
