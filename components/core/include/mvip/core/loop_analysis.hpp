// Linear analysis of one axis of the Fig. 9 loop, digital (ZOH plant, the
// controller's own discrete coefficients at z = e^{jwT}, and what the flight
// software does around the controller: the feedback linearisation's cable
// compensation from the measured pose and the estimated velocity, the sampled
// accelerometer, any whole-sample output delay) and continuous (eqs. 27-29 in
// s). See docs/algorithms/control.md, "Loop analysis".
#pragma once

#include <complex>
#include <functional>

#include "mvip/core/axis_controller.hpp"
#include "mvip/core/platform_config.hpp"

namespace mvip::core {

enum class LoopModel { kDigital, kContinuous };

// What one axis' loop acts on, besides the controller. Translations in N, m,
// kg; rotations in N*m, rad, kg*m^2.
struct AxisPlant {
  double inertia = 0.0;                // mass or principal inertia the axis moves
  double cable_stiffness = 0.0;        // the spring the plant applies (true cable)
  double cable_damping = 0.0;          // the damper the plant applies
  double compensated_stiffness = 0.0;  // cancelled by the linearisation on the measured pose
  double compensated_damping = 0.0;    // cancelled on the estimated velocity
  // The velocity estimate: backward difference low-passed at this corner
  // (sensing's VelocityFilter). Must be > 0 when compensated_damping > 0.
  double velocity_cutoff_hz = 0.0;
  // Whole periods between computing u[k] from the samples at k and holding it
  // on the plant: 0 when it is held over [t_k, t_k+1] (the runner, lock-step
  // or in time), 1 for a computation that takes a full period.
  int output_delay_samples = 0;
  bool accel_measured = true;          // false: the compensation's input is 0 (rotations)
};

// The corner of sensing's velocity estimate as shipped
// (StateEstimatorConfig::velocity_cutoff_hz; tests/verification/flown_loop
// checks the two agree).
inline constexpr double kFlownVelocityCutoffHz = 100.0;

// The loop of `axis` (0..5) as the flight system flies it on `platform`: the
// plant's cable, the linearisation's compensation of it (read from
// FeedbackLinearisation, so the residual is whatever the code leaves), the
// velocity estimate's corner, no output delay, no accelerometer on rotations.
// Throws std::invalid_argument for a bad axis or corner.
AxisPlant flown_axis_plant(const PlatformConfig& platform, int axis,
                           double velocity_cutoff_hz = kFlownVelocityCutoffHz);

class LoopAnalysis {
 public:
  // The loop on `plant`. Throws std::invalid_argument naming the bad field.
  LoopAnalysis(const AxisGains& gains, const AxisPlant& plant, double loop_rate_hz);
  // The design model tune_axis() shapes: an uncompensated spring
  // `cable_stiffness` on `inertia` and one sample of output delay (a margin
  // the runner does not take).
  LoopAnalysis(const AxisGains& gains, double inertia, double loop_rate_hz,
               double cable_stiffness = 0.0);

  using Complex = std::complex<double>;
  Complex controller(double f_hz, LoopModel model) const;  // C of eq. 29 (on -y)
  Complex band_pass(double f_hz, LoopModel model) const;   // W_A of eq. 27
  // Held force -> position with the plant's whole cable (digital: the ZOH
  // equivalent, without the output delay).
  Complex plant(double f_hz, LoopModel model) const;
  Complex velocity_estimate(double f_hz) const;  // estimated / true velocity at the samples
  // Position loop broken at the controller output, with the acceleration
  // compensation and the cable compensation closed as inner loops: 1 + L = 0
  // is the characteristic equation of the whole loop.
  Complex open_loop(double f_hz, LoopModel model) const;
  Complex complementary_sensitivity(double f_hz, LoopModel model) const;  // L/(1+L)
  // x_f/x_b, eq. 28: digital with the base entering the cable exactly (a
  // sinusoid through the continuous plant over each hold) and the samples.
  Complex transmissibility(double f_hz, LoopModel model) const;

  double crossover_hz(LoopModel model) const;  // first |L| = 1 from below 1e-3 Hz
  double phase_margin_deg(LoopModel model) const;
  double closed_loop_cutoff_hz(LoopModel model) const;  // first |L/(1+L)| = -3 dB (Fig. 10b)
  // The first fall of |x_f/x_b| through -3 dB above its largest value (the
  // resonance peak): the campaign's cut-off (summarise_bode), Fig. 15.
  double transmissibility_cutoff_hz(LoopModel model) const;
  double transmissibility_peak_hz(LoopModel model) const;  // where |x_f/x_b| is largest
  // Least-squares slope of 20 log10 |x_f/x_b| against log10 f on a log grid.
  double transmissibility_slope_db_per_decade(double f1_hz, double f2_hz, LoopModel model) const;
  // Largest |eigenvalue| of the sampled closed loop (plant, delay line,
  // controller, velocity estimate).
  double spectral_radius() const;

  const AxisPlant& axis_plant() const { return plant_; }

 private:
  Complex z_of(double f_hz) const;
  Complex held_delay(double f_hz) const;  // z^-output_delay_samples
  Complex accel_band_pass(double f_hz, LoopModel model) const;  // K_A W_A, 0 if unmeasured
  Complex compensation(double f_hz) const;  // force added per unit measured position
  double find_crossing(const std::function<double(double)>& gain, double level, const char* what) const;

  AxisGains gains_;
  DiscreteAxisLaw law_;
  AxisPlant plant_;
  Eigen::Matrix2d plant_a_;   // continuous [x v]' with the whole cable
  Eigen::Matrix2d plant_ad_;
  Eigen::Vector2d plant_bd_;
  double velocity_alpha_ = 0.0;  // VelocityFilter's dt/(tau + dt)
};

// How tune_axis() shapes the loop: a lead (filtered D) centred on the
// crossover, an integrator well below it, the acceleration band-pass above it.
struct TuningTarget {
  double crossover_hz = 0.6;
  double min_phase_margin_deg = 35.0;  // margin over the paper's 30 deg
  double integrator_ratio = 0.2;       // integrator corner / crossover
  double ka_fraction = 0.5;            // K_A / inertia
  double wa_center_hz = 20.0;
  double wa_xi = 2.0;
  double integrator_limit = 5.0;       // N (N*m)
};

// Smallest lead ratio meeting min_phase_margin_deg (the smaller the ratio, the
// earlier the D term rolls off and the steeper the isolation), gains scaled so
// the digital crossover is exactly crossover_hz. Throws std::runtime_error if
// no lead ratio up to 30 meets the margin.
AxisGains tune_axis(const TuningTarget& target, double inertia, double loop_rate_hz);

}  // namespace mvip::core
