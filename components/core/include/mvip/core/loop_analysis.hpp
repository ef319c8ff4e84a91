// Linear analysis of one axis of the Fig. 9 loop, digital (ZOH plant,
// one-sample computation delay, the controller's own discrete coefficients at
// z = e^{jwT}) and continuous (eqs. 27-29 in s). See docs/algorithms/control.md.
#pragma once

#include <complex>

#include "mvip/core/axis_controller.hpp"

namespace mvip::core {

enum class LoopModel { kDigital, kContinuous };

class LoopAnalysis {
 public:
  // inertia: mass (kg) or principal inertia (kg m^2) seen by the axis.
  // cable_stiffness: residual (uncompensated) cable spring, N/m or N*m/rad.
  LoopAnalysis(const AxisGains& gains, double inertia, double loop_rate_hz,
               double cable_stiffness = 0.0);

  using Complex = std::complex<double>;
  Complex controller(double f_hz, LoopModel model) const;  // C of eq. 29 (on -y)
  Complex band_pass(double f_hz, LoopModel model) const;   // W_A of eq. 27
  Complex plant(double f_hz, LoopModel model) const;       // force -> position
  // Position loop broken at the controller output, with the acceleration
  // compensation closed as an inner loop: 1 + L = 0 is the characteristic
  // equation of the whole loop.
  Complex open_loop(double f_hz, LoopModel model) const;
  Complex complementary_sensitivity(double f_hz, LoopModel model) const;  // L/(1+L)
  Complex transmissibility(double f_hz, LoopModel model) const;  // x_f/x_b, eq. 28

  double crossover_hz(LoopModel model) const;  // first |L| = 1 from below 1e-3 Hz
  double phase_margin_deg(LoopModel model) const;
  double closed_loop_cutoff_hz(LoopModel model) const;  // first |T| = -3 dB
  // Least-squares slope of 20 log10 |x_f/x_b| against log10 f on a log grid.
  double transmissibility_slope_db_per_decade(double f1_hz, double f2_hz, LoopModel model) const;
  // Largest |eigenvalue| of the sampled closed loop (plant, delay, controller).
  double spectral_radius() const;

 private:
  Complex z_of(double f_hz) const;
  double find_crossing(LoopModel model, double level, bool use_t) const;

  AxisGains gains_;
  DiscreteAxisLaw law_;
  double inertia_;
  double cable_;
  Eigen::Matrix2d plant_ad_;
  Eigen::Vector2d plant_bd_;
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
