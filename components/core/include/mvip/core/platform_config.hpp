// Every physical and tuning parameter of the platform, as loaded from
// deployment/platform/*.yaml. The defaults here are the shipped platform
// (deployment/platform/default.yaml must agree with them; a test checks it).
// All values SI unless the name says otherwise.
#pragma once

#include <array>
#include <string>

#include "mvip/core/types.hpp"

namespace mvip::core {

// Q_i(y, z) of eq. 11: force per ampere (N/A) of one coil as a cubic in the
// coil's position (m) in its yoke frame. Coefficient order is eq. 11's:
// [1, y, z, y^2, y z, z^2, y^3, y^2 z, y z^2, z^3].
struct ActuatorModel {
  std::array<double, 10> g{};
};

// One decoupled I-PD loop with band-pass acceleration compensation (Fig. 9,
// eqs. 27-29). P and D act on the measured position, I on the error.
struct AxisGains {
  double kp = 0.0;        // N/m (N*m/rad for rotations)
  double ki = 0.0;        // N/(m*s)
  double kd = 0.0;        // N*s/m
  double d_filter_hz = 0.0;  // N of eq. 29 expressed in Hz (pole of the derivative)
  double ka = 0.0;        // acceleration compensation gain, kg (kg*m^2); must stay < mass
  double wa_center_hz = 0.0;  // omega_n of eq. 27, in Hz
  double wa_xi = 0.0;         // xi of eq. 27 (pass-band span)
  double integrator_limit = 0.0;  // anti-windup clamp on the integral force, N (N*m)
};

struct ControlConfig {
  double loop_rate_hz = 2000.0;
  std::array<AxisGains, kDof> axes{};  // [x y z rx ry rz]
};

struct CableConfig {
  Vec6 stiffness = Vec6::Zero();  // diag K_u: N/m, N*m/rad
  Vec6 damping = Vec6::Zero();    // diag D_u: N*s/m, N*m*s/rad
};

struct LimitsConfig {
  double current_limit_a = 2.0;       // |I_i| <= this, A (Table 1)
  Vec3 stroke_m = Vec3(0.005, 0.005, 0.004);  // +/- half-stroke per axis before contact
  double rotation_limit_rad = 0.1;    // +/- per axis before contact
};

// The sensors as they are on the hardware (used by the plant's sensor model).
struct SensorConfig {
  double psd_resolution_m = 100e-9;
  double psd_angle_resolution_rad = 1e-5;
  double psd_noise_m = 100e-9;             // 1-sigma white noise per channel
  double accel_noise_mps2 = 2e-5 * 9.81;   // 1-sigma per sample
  double accel_bias_drift_mps2_per_sqrt_s = 1e-6;
  double accel_range_mps2 = 2.0 * 9.81;    // full scale of the 18-bit ADC
  double psd_range_m = 0.008;              // full scale of the 18-bit ADC
  int adc_bits = 18;
  int dac_bits = 16;                       // coil current command
};

// How the real hardware differs from the controller's model: the plant uses
// these, the flight code never does.
struct PlantTruthConfig {
  double force_scale = 0.92;           // measured / FEM (section 3.1)
  double field_variation = 0.12;       // peak relative change of Q over the stroke
  Vec3 com_offset_m = Vec3::Zero();    // payload shifts the CoM (section 4.4)
  double integrator_rate_hz = 10000.0; // fixed physics step, a multiple of the loop rate
};

struct PlatformConfig {
  std::string name = "default";
  double l1_m = 0.12;                      // eq. 1b moment arms
  double l2_m = 0.10;
  std::array<double, 3> psd_arms_m{0.10, 0.10, 0.10};  // d1 d2 d3 of eq. 8
  double mass_kg = 8.0;                    // floater + payload
  Mat3 inertia_kgm2 = (Mat3() << 0.060, 0.001, 0.0005,
                                 0.001, 0.062, 0.0008,
                                 0.0005, 0.0008, 0.085).finished();
  double force_constant_npa = 2.0 * 380 * 0.4 * 0.0405;  // 2 N_coil B l_m = 12.31 N/A
  std::array<ActuatorModel, kCoils> actuators{};       // controller's Q_i model
  bool gravity_on = false;                 // true for ground tests, false in orbit
  double gravity_mps2 = 9.81;              // along -z of S_B when gravity_on
  CableConfig cable{};
  LimitsConfig limits{};
  ControlConfig control{};
  SensorConfig sensors{};
  PlantTruthConfig truth{};
};

}  // namespace mvip::core
