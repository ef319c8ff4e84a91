// Scheduled faults take effect at the first loop period starting at their
// time, show in the coil health mask (how FDIR learns of coil failures) and
// the fault bits, and are announced with event 600.
#include <gtest/gtest.h>

#include <cmath>

#include "plant_fixture.hpp"

namespace mvip::plant {
namespace {

using test::frames_for;
using test::run_answered;

PlantSimulator with_faults(std::initializer_list<const char*> specs) {
  PlantSimulatorConfig c;
  for (const char* s : specs) c.faults.push_back(parse_fault_spec(s));
  return PlantSimulator(core::PlatformConfig{}, c);
}

TEST(PlantFaultInjection, CoilOpensAtItsTimeAndLeavesTheHealthMask) {
  auto sim = with_faults({"coil-open:3@0.01"});
  const core::Vec8 amps = core::Vec8::Constant(0.3);
  run_answered(sim, frames_for(sim, 0.01));  // periods starting before 10 ms
  EXPECT_EQ(sim.status().coil_health_mask, 0xFF);
  EXPECT_EQ(sim.status().fault_bits & kFaultInjected, 0u);
  run_answered(sim, 1, amps);  // the period starting at 10 ms
  const auto st = sim.status();
  EXPECT_EQ(st.coil_health_mask, 0xFF & ~(1u << 2));
  EXPECT_NE(st.fault_bits & kFaultInjected, 0u);
  const core::Vec8 applied = sim.truth().applied_currents_a;
  EXPECT_EQ(applied[2], 0.0);
  EXPECT_NEAR(applied[0], 0.3, 1e-4);  // DAC LSB 61 uA
  const auto events = test::events_with_code(sim, kEventFaultInjected);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].text, "fault injected: coil-open:3@0.01");
}

TEST(PlantFaultInjection, StuckCoilDrivesItsCurrentWhateverIsCommanded) {
  auto sim = with_faults({"coil-stuck:2:0.5@0"});
  run_answered(sim, 3, core::Vec8::Constant(-1.0));
  EXPECT_EQ(sim.truth().applied_currents_a[1], 0.5);
  EXPECT_EQ(sim.status().coil_health_mask, 0xFF & ~(1u << 1));
}

TEST(PlantFaultInjection, FaultsApplyInTimeOrderWhateverTheCommandLineOrder) {
  auto sim = with_faults({"coil-open:8@0.02", "coil-open:1@0.005"});
  run_answered(sim, frames_for(sim, 0.005) + 1);
  EXPECT_EQ(sim.status().coil_health_mask, 0xFE);
  run_answered(sim, frames_for(sim, 0.015));
  EXPECT_EQ(sim.status().coil_health_mask, 0x7E);
}

TEST(PlantFaultInjection, FrozenPsdRepeatsItsLastValueFromItsTime) {
  auto sim = with_faults({"psd-frozen:4@0.005"});
  const auto frames = run_answered(sim, frames_for(sim, 0.02));
  const int k0 = frames_for(sim, 0.005);  // frames[k0] is the first of the period starting at 5 ms
  int changes_before = 0;
  for (int k = 1; k < k0; ++k) changes_before += frames[k].psd[3] != frames[k - 1].psd[3];
  EXPECT_GT(changes_before, 0);  // 100 nm noise on a 100 nm quantiser: it moves
  for (std::size_t k = k0; k < frames.size(); ++k) EXPECT_EQ(frames[k].psd[3], frames[k0 - 1].psd[3]);
  EXPECT_EQ(sim.status().coil_health_mask, 0xFF);  // a sensor fault is not a coil fault
  EXPECT_NE(sim.status().fault_bits & kFaultInjected, 0u);
}

TEST(PlantFaultInjection, NoisyPsdHasTheInjectedSigma) {
  auto sim = with_faults({"psd-noise:2:1e-4@0"});
  const auto frames = run_answered(sim, 2000);
  double sq_noisy = 0.0, sq_clean = 0.0;
  for (const auto& f : frames) {
    sq_noisy += f.psd[1] * f.psd[1];
    sq_clean += f.psd[0] * f.psd[0];
  }
  const double rms_noisy = std::sqrt(sq_noisy / frames.size());
  const double rms_clean = std::sqrt(sq_clean / frames.size());
  EXPECT_NEAR(rms_noisy, 1e-4, 1e-5);  // 2000 samples: ~1.6 % standard error
  EXPECT_LT(rms_clean, 3e-7);
}

}  // namespace
}  // namespace mvip::plant
