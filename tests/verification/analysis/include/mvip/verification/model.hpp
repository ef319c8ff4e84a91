// The linear model's transmissibility (eq. 28 through core::LoopAnalysis), to
// draw beside the measured curve and to state what the tuning predicts.
#pragma once

#include <vector>

#include "mvip/core/loop_analysis.hpp"
#include "mvip/core/platform_config.hpp"
#include "mvip/verification/metrics.hpp"

namespace mvip::verification {

// |x_f / x_b| and its phase for pose axis 0..5 at each frequency, of the loop
// as flown on the platform (core::flown_axis_plant: its gains, inertia, cable
// and the linearisation's compensation of it), as `mvip-analyze loop`
// computes it. coherence_or_snr = 1.
// Throws std::invalid_argument for a bad axis or a frequency not in (0, Nyquist).
std::vector<TonePoint> model_transmissibility(const core::PlatformConfig& platform, int axis,
                                              const std::vector<double>& frequencies_hz,
                                              core::LoopModel model = core::LoopModel::kDigital);

// `points` frequencies log-spaced over [f_lo, f_hi] (both included).
std::vector<double> log_grid(double f_lo_hz, double f_hi_hz, int points);

}  // namespace mvip::verification
