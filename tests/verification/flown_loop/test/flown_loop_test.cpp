// mvip-analyze loop describes the loop as flown: the x transmissibility of
// the flight stages chained in-process (InProcessLoop, lock-step, the plant's
// modelled noise), measured by the campaign's own lock-in and summary, has the
// cut-off and slopes the analysis computes, within 0.05 Hz and 1 dB/decade.
// And the model the analysis used before (the cable as an uncompensated
// spring, one sample of output delay) is told apart by the same bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "analyze_commands.hpp"
#include "in_process_loop.hpp"
#include "mvip/core/loop_analysis.hpp"
#include "mvip/core/platform_config_loader.hpp"
#include "mvip/verification/metrics.hpp"

namespace mvip::verification {
namespace {

constexpr double kCutoffToleranceHz = 0.05;
constexpr double kSlopeToleranceDbPerDec = 1.0;

// Tones dense around the cut-off, on the grid of a 10 s window; the stator
// moves 2 mm in all, at most 1 m/s^2 per tone (the campaign's tones).
constexpr double kWindowS = 10.0;
const std::vector<double> kTonesHz = {0.2, 0.5, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.5, 2.0,
                                      3.0, 5.0, 7.0, 10.0, 20.0, 30.0, 50.0, 70.0, 100.0};

struct Schedule {
  double isolate_s = 1.0;  // LEVITATE from 0, ISOLATE from here
  double onset_s = 2.0;    // the tones start
  double from_s = 7.0;     // 5 s of settling (the integrator's ~1.3 s time constant, 4 times)
  double to_s() const { return from_s + kWindowS; }
};

std::string tones_spec(double onset_s) {
  std::string f;
  for (const double v : kTonesHz) f += (f.empty() ? "" : ",") + std::to_string(v);
  return "tones:x:0.002:1:" + f + "@" + std::to_string(onset_s);
}

// The simulated run: one deterministic record of the x tones.
const std::vector<TonePoint>& simulated() {
  static const std::vector<TonePoint> points = [] {
    const Schedule s;
    InProcessLoop loop(core::load_platform_config(MVIP_DEFAULT_PLATFORM_FILE), tones_spec(s.onset_s));
    loop.set_mode(msg::Mode::kLevitate);
    loop.run_until(s.isolate_s);
    loop.set_mode(msg::Mode::kIsolate);
    loop.run_until(s.to_s());
    return transmissibility_tones(loop.record().window(s.from_s, s.to_s()), 0, kTonesHz);
  }();
  return points;
}

void print(const std::vector<TonePoint>& sim, const std::vector<TonePoint>& model) {
  std::printf("   f (Hz)  simulated dB  (snr)   analysis dB\n");
  for (std::size_t i = 0; i < sim.size(); ++i) {
    std::printf("%9.2f %13.2f %7.0f %13.2f\n", sim[i].frequency_hz, 20 * std::log10(sim[i].magnitude),
                sim[i].coherence_or_snr, 20 * std::log10(model[i].magnitude));
  }
}

TEST(FlownLoop, AnalysisDefaultsAreTheFlightSoftwares) {
  EXPECT_EQ(core::kFlownVelocityCutoffHz, sensing::StateEstimatorConfig{}.velocity_cutoff_hz);
  EXPECT_EQ(analyze::LoopArgs{}.velocity_cutoff_hz, core::kFlownVelocityCutoffHz);
  const auto platform = core::load_platform_config(MVIP_DEFAULT_PLATFORM_FILE);
  const core::AxisPlant x = core::flown_axis_plant(platform, 0);
  EXPECT_EQ(x.output_delay_samples, 0);
  EXPECT_DOUBLE_EQ(x.cable_stiffness, platform.cable.stiffness(0));
  EXPECT_DOUBLE_EQ(x.compensated_stiffness, platform.cable.stiffness(0));  // the shipped model is the plant's
  EXPECT_DOUBLE_EQ(x.compensated_damping, platform.cable.damping(0));
  EXPECT_TRUE(x.accel_measured);
  EXPECT_FALSE(core::flown_axis_plant(platform, 3).accel_measured);
}

TEST(FlownLoop, AnalysisCutoffAndSlopesAreTheSimulatedLoops) {
  const auto platform = core::load_platform_config(MVIP_DEFAULT_PLATFORM_FILE);
  analyze::LoopArgs args;
  args.frequencies_hz = kTonesHz;
  const auto analysis = analyze::loop(args, platform);
  const auto& sim = simulated();
  ASSERT_EQ(sim.size(), kTonesHz.size());
  for (const auto& p : sim) EXPECT_GT(p.coherence_or_snr, 10.0) << p.frequency_hz << " Hz is in the noise";

  std::vector<TonePoint> model;
  for (const auto& t : analysis["transmissibility"]) model.push_back({t["f_hz"].get<double>(), t["magnitude"].get<double>(), 0.0, 1.0});
  print(sim, model);
  const BodeSummary s = summarise_bode(sim), m = summarise_bode(model);
  const double cutoff = analysis["transmissibility_cutoff_hz"].get<double>();
  std::printf("cut-off: simulated %.3f Hz, analysis %.3f Hz (%.3f Hz read on the tones)\n", s.cutoff_hz, cutoff, m.cutoff_hz);
  std::printf("slopes: simulated %.2f / %.2f, analysis on the tones %.2f / %.2f, on its own grid %.2f / %.2f dB/dec\n",
              s.slope_1_10_db_per_dec, s.slope_10_100_db_per_dec, m.slope_1_10_db_per_dec, m.slope_10_100_db_per_dec,
              analysis["slope_db_per_decade_1_10hz"].get<double>(), analysis["slope_db_per_decade_10_100hz"].get<double>());

  EXPECT_NEAR(s.cutoff_hz, cutoff, kCutoffToleranceHz);
  EXPECT_NEAR(s.cutoff_hz, m.cutoff_hz, kCutoffToleranceHz);
  // Slopes as the campaign fits them, on the same points, and as the
  // analysis prints them (its own 50-point log grid).
  EXPECT_NEAR(s.slope_1_10_db_per_dec, m.slope_1_10_db_per_dec, kSlopeToleranceDbPerDec);
  EXPECT_NEAR(s.slope_10_100_db_per_dec, m.slope_10_100_db_per_dec, kSlopeToleranceDbPerDec);
  EXPECT_NEAR(s.slope_1_10_db_per_dec, analysis["slope_db_per_decade_1_10hz"].get<double>(), kSlopeToleranceDbPerDec);
  EXPECT_NEAR(s.slope_10_100_db_per_dec, analysis["slope_db_per_decade_10_100hz"].get<double>(), kSlopeToleranceDbPerDec);
}

TEST(FlownLoop, TheUncompensatedDelayedModelIsToldApart) {
  const auto platform = core::load_platform_config(MVIP_DEFAULT_PLATFORM_FILE);
  const core::LoopAnalysis old(platform.control.axes[0], platform.mass_kg, platform.control.loop_rate_hz,
                               platform.cable.stiffness(0));
  const double old_cutoff = old.transmissibility_cutoff_hz(core::LoopModel::kDigital);
  const BodeSummary s = summarise_bode(simulated());
  std::printf("cut-off: simulated %.3f Hz, the uncompensated delayed model %.3f Hz\n", s.cutoff_hz, old_cutoff);
  EXPECT_GT(std::abs(s.cutoff_hz - old_cutoff), kCutoffToleranceHz);
}

}  // namespace
}  // namespace mvip::verification
