// The figures of the verification campaign (issue #7), computed from a
// RunRecord. One function per figure; each is implemented in its own file
// under src/ and defined precisely in the comment above it (the same text is
// in docs/results.md, "How each figure is measured").
//
// Every function throws std::invalid_argument naming the problem on bad input:
// an empty record, an axis out of range, a frequency that is not in
// (0, Nyquist), a non-finite sample.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "mvip/core/platform_config.hpp"
#include "mvip/verification/run_record.hpp"

namespace mvip::verification {

// One point of a transmissibility (floater over stator acceleration).
// coherence_or_snr: for tones, the floater amplitude over its standard error
// (sigma sqrt(2/N), sigma the rms of the floater signal left after removing
// all requested tones and the mean: the noise; > 10 is a trustworthy point);
// for sweeps, the magnitude-squared coherence in [0, 1].
struct TonePoint {
  double frequency_hz = 0.0;
  double magnitude = 0.0;   // |T| (linear)
  double phase_rad = 0.0;   // arg T
  double coherence_or_snr = 0.0;
};

// Transmissibility along axis (0 x, 1 y, 2 z) at each of frequencies_hz by
// lock-in (core::ToneFit) of floater and stator acceleration over rec.
// Several tones at once are fine (the lock-in rejects the others if the
// record spans many periods of each frequency difference).
std::vector<TonePoint> transmissibility_tones(const RunRecord& rec, int axis,
                                              const std::vector<double>& frequencies_hz);
// Multi-tone excitation must put every tone on the window's frequency grid
// (a whole number of cycles in window_s): then the tones are exactly
// orthogonal over the window and the large low-frequency floater response
// cannot leak into the tiny high-frequency one (off-grid, the leakage of a
// 0.3 Hz tone into the 100 Hz fit over 60 s is about as large as the 100 Hz
// response itself). Returns round(f * window_s) / window_s, at least 1 / window_s.
double snap_to_record_grid(double frequency_hz, double window_s);

// From a log sweep record: H1 estimate (Welch-averaged cross / auto spectra,
// Hann window, 50 % overlap) read on a log grid of `points` frequencies in
// [f_lo, f_hi]. The segment length is the power of two that makes the bin
// width at most f_lo / 2 (65536 frames = 32.8 s for 0.1 Hz at 2 kHz); the
// record must hold at least one segment. Each point averages the spectra over
// the bins within +/- 5 % of its frequency. Missing frames are interpolated.
std::vector<TonePoint> transmissibility_sweep(const RunRecord& rec, int axis, double f_lo_hz,
                                              double f_hi_hz, int points);

// cutoff_hz: the first fall of 20 log10 |T| through -3 dB at or after the
//   largest point (the resonance peak, or the plateau), interpolated linearly
//   in log f; NaN if it never falls through. -3 dB as in
//   core::LoopAnalysis::closed_loop_cutoff_hz (see bode_summary.cpp for why).
// unity_crossing_hz: the same for 0 dB (where isolation begins).
// peak_db, peak_hz: the largest |T| point.
// slopes: least squares of 20 log10 |T| against log10 f over the points with
//   f in [1, 10] and [10, 100] Hz (NaN if fewer than 2 points in the band).
struct BodeSummary {
  double cutoff_hz = 0.0;
  double peak_db = 0.0;
  double peak_hz = 0.0;
  double slope_1_10_db_per_dec = 0.0;
  double slope_10_100_db_per_dec = 0.0;
  double unity_crossing_hz = 0.0;
};
BodeSummary summarise_bode(const std::vector<TonePoint>& points);
// The least-squares slope (dB/decade) of the points in [f_lo, f_hi].
double fit_slope_db_per_decade(const std::vector<TonePoint>& points, double f_lo_hz, double f_hi_hz);

// Step of `step_size` along pose axis `axis` (0..5) commanded at step_time_s.
// final_value: mean of the last 10 % of the record after the step, relative to
//   the pre-step mean (the mean over the record before the step).
// overshoot_percent: (max excursion past final) / |final| * 100, >= 0.
// rise_time_s: 10 % to 90 % of final.
// settling_time_s: time after the step of the LAST entry into the band
//   |y - final| <= band_fraction * |step_size| (it stays inside afterwards).
struct StepMetrics {
  double overshoot_percent = 0.0;
  double settling_time_s = 0.0;
  double rise_time_s = 0.0;
  double final_value = 0.0;
};
StepMetrics step_metrics(const RunRecord& rec, int axis, double step_time_s, double step_size,
                         double band_fraction = 0.02);

// Static noise over the whole record. pose_rms and accel_rms about the mean;
// accel_peak_to_peak: max - min of floater acceleration; spectrum: single-
// sided amplitude spectrum of the floater acceleration with a Hann window,
// amplitude-corrected (a sine of amplitude A reads A at its bin), DC bin
// excluded from the peak search. All in SI (m, rad, m/s^2).
struct NoiseMetrics {
  std::array<double, 6> pose_rms{};
  std::array<double, 3> accel_rms{};
  std::array<double, 3> accel_peak_to_peak{};
  std::array<double, 3> largest_spectral_peak{};
  std::array<double, 3> largest_peak_hz{};
};
NoiseMetrics noise_metrics(const RunRecord& rec);
// (Hz, amplitude m/s^2) of the floater acceleration along axis, same spectrum as noise_metrics.
std::vector<std::pair<double, double>> acceleration_spectrum(const RunRecord& rec, int axis);

// Tracking error per axis: measured minus reference(frame). Contour error: the
// distance of the measured (x, y) from the commanded circle, | |p - c| - r |,
// which does not count a lag along the path.
struct ContourMetrics {
  double max_tracking_error_x = 0.0, max_tracking_error_y = 0.0;
  double rms_tracking_error_x = 0.0, rms_tracking_error_y = 0.0;
  double max_contour_error = 0.0, rms_contour_error = 0.0;
};
// reference(frame) gives the commanded x,y at each frame (the runner builds it from the control's SetpointProgram).
ContourMetrics contour_metrics(const RunRecord& rec,
                               const std::function<std::array<double, 2>(std::uint64_t)>& reference,
                               double centre_x, double centre_y, double radius);

// Power is R * sum I_i^2 with one coil resistance for all coils. The paper
// gives no resistance, so the default 1 ohm makes the power read "W per ohm"
// (A^2); the ratio does not depend on it. Energies are sums over frames
// (uniform frame time), so energy_ratio is the ratio of mean powers.
struct EnergyComparison {
  std::vector<double> t_s, power_min_energy_w, power_min_max_w;
  double energy_ratio = 0.0;  // min-energy / min-max
};
// Re-allocates each frame's wrench at its pose with core::CurrentAllocator and
// core::MinMaxCurrentAllocator.
// All coils healthy. energy_ratio is 1 for a record of zero wrenches.
EnergyComparison compare_allocators(const RunRecord& rec, const core::PlatformConfig& platform,
                                    double coil_resistance_ohm = 1.0);

}  // namespace mvip::verification
