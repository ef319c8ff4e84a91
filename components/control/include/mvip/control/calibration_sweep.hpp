// The CALIBRATE setpoint: a small sine sweep on all six axes around the
// centre, so that the RLS coupling estimator sees a commanded wrench that
// varies in every direction. Each axis sweeps its own frequency band (the
// base band scaled by 1 + 0.1 i for axis i) so the six regressors never stay
// collinear. The frequency goes f0 -> f1 -> f0 linearly (period 2 T) with a
// continuous phase, and starts at phase 0: no setpoint step. Pure function of
// the time since the run started.
#pragma once

#include "mvip/core/types.hpp"

namespace mvip::control {

struct SweepConfig {
  double amplitude_m = 0.5e-3;     // translations: 10 % of the 5 mm stroke
  double amplitude_rad = 5e-3;     // rotations: 5 % of the 0.1 rad limit
  double f0_hz = 0.1;              // below the 0.6 Hz crossover: the floater follows
  double f1_hz = 2.0;              // above it: the wrench varies quickly
  double half_period_s = 30.0;     // T: f0 -> f1 takes this long
};

class CalibrationSweep {
 public:
  // Throws std::invalid_argument naming the SweepConfig field.
  explicit CalibrationSweep(const SweepConfig& config = {});
  // Setpoint [x y z rx ry rz] at t_s >= 0 seconds after the run started.
  core::Vec6 at(double t_s) const;
  // Phase (rad) of the base sweep at t_s: 2 pi * integral of f.
  double phase(double t_s) const;

 private:
  SweepConfig config_;
};

}  // namespace mvip::control
