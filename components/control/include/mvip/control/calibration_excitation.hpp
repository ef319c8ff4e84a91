// The CALIBRATE wrench excitation: a chirp added to the commanded wrench on
// all six axes, on top of the setpoint sweep (CalibrationSweep).
//
// Why: the setpoint sweep moves the floater over the workspace, but the loop
// follows it only below its ~0.3 Hz bandwidth, where accelerations are
// 1e-4 m/s^2 and 2e-3 rad/s^2. The rotational rows of the RLS regress a
// twice-differentiated PSD angle whose noise is about 0.015 rad/s^2 after
// the calibration low-pass (measured in LEVITATE on the distributed loop), so
// with the sweep alone the standard error of R_cp stays near 0.2 after 80 s.
// A wrench chirp at 2-5 Hz, above the loop bandwidth, produces accelerations
// of amplitude a = w / M with displacements of only a / omega^2 (0.3 mm,
// 2 mrad at 2 Hz): the signal-to-noise of every row rises by 1-2 orders of
// magnitude (docs/components/calibration.md, "Excitation").
//
// Each axis runs the base chirp's phase scaled by 1 + 0.1 i, as the sweep
// does, so the six regressors never stay collinear; phase 0 at the run start
// (no wrench step). A pure function of the time since the run started.
#pragma once

#include "mvip/control/calibration_sweep.hpp"
#include "mvip/core/types.hpp"

namespace mvip::control {

struct ExcitationConfig {
  double accel_mps2 = 0.05;           // translational amplitude, as acceleration (0.4 N on 8 kg)
  double angular_accel_radps2 = 0.3;  // rotational amplitude, as angular acceleration
  double f0_hz = 2.0;                 // above the loop bandwidth: the loop hardly fights it
  double f1_hz = 5.0;                 // (x 1.5 on rz) inside the calibration's 10 Hz low-pass
  double half_period_s = 10.0;
};

class CalibrationExcitation {
 public:
  // Throws std::invalid_argument naming the ExcitationConfig field, or a
  // mass or inertia that is not positive.
  CalibrationExcitation(const ExcitationConfig& config, double mass_kg, const core::Mat3& inertia_kgm2);
  // Wrench [F; tau] (N, N m) at t_s >= 0 seconds after the run started.
  core::Vec6 at(double t_s) const;

 private:
  CalibrationSweep chirp_;     // unit amplitudes: the shape only
  core::Vec6 scale_;           // M a or J_ii alpha per axis
};

}  // namespace mvip::control
