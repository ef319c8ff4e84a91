# MVIP platform configuration for ground tests: default.yaml with gravity on.
# Every key is required; keys mirror mvip::core::PlatformConfig. Schema, units
# and accepted ranges: docs/algorithms/geometry-and-actuators.md.
# Values equal the PlatformConfig defaults except: actuators (calibrated fit),
# cable (measured spring-damper) and control (placeholder gains, see below).
name: ground-test

# Geometry (eq. 1b, eq. 8), m
l1_m: 0.12
l2_m: 0.10
psd_arms_m: [0.10, 0.10, 0.10]        # d1 d2 d3

# Floater + payload
mass_kg: 8.0
inertia_kgm2: [[0.060, 0.001, 0.0005],
               [0.001, 0.062, 0.0008],
               [0.0005, 0.0008, 0.085]]

# Actuators. K = 2 N_coil B l_m = 2 * 380 * 0.4 * 0.0405 N/A.
force_constant_npa: 12.312
# Q_i(y, z) of eq. 11 in N/A with y, z in m (yoke frame of coil i), coefficient
# order [1, y, z, y^2, yz, z^2, y^3, y^2 z, y z^2, z^3].
# Calibrated fit = 0.92 * Q_fem, Q_fem = K (1 - 2400 y^2 + 2400 z^2).
actuators:
  coil1: [11.32704, 0, 0, -27184.896, 0, 27184.896, 0, 0, 0, 0]
  coil2: [11.32704, 0, 0, -27184.896, 0, 27184.896, 0, 0, 0, 0]
  coil3: [11.32704, 0, 0, -27184.896, 0, 27184.896, 0, 0, 0, 0]
  coil4: [11.32704, 0, 0, -27184.896, 0, 27184.896, 0, 0, 0, 0]
  coil5: [11.32704, 0, 0, -27184.896, 0, 27184.896, 0, 0, 0, 0]
  coil6: [11.32704, 0, 0, -27184.896, 0, 27184.896, 0, 0, 0, 0]
  coil7: [11.32704, 0, 0, -27184.896, 0, 27184.896, 0, 0, 0, 0]
  coil8: [11.32704, 0, 0, -27184.896, 0, 27184.896, 0, 0, 0, 0]

gravity_on: true         # ground test: the floater is levitated against 1 g
gravity_mps2: 9.81       # along -z of S_B when gravity_on

# Umbilical cable as a diagonal spring-damper (eq. 13, restoring sign).
cable:
  stiffness: {x: 20.0, y: 20.0, z: 20.0, rx: 0.2, ry: 0.2, rz: 0.2}      # N/m, N*m/rad
  damping: {x: 0.5, y: 0.5, z: 0.5, rx: 0.005, ry: 0.005, rz: 0.005}    # N*s/m, N*m*s/rad

limits:
  current_limit_a: 2.0                       # |I_i|, Table 1
  stroke_m: {x: 0.005, y: 0.005, z: 0.004}   # +/- before contact
  rotation_limit_rad: 0.1

control:
  loop_rate_hz: 2000.0
  # Tuned for the default platform (8 kg, 2 kHz): crossover 0.6 Hz, phase margin
  # 35 deg, closed-loop cut-off 1.08 Hz, -43 dB/decade from 1 to 10 Hz in ISOLATE.
  # How: docs/algorithms/control.md; check: ./mvip analyze loop --axis x
  axes:
    x:  {kp: 53.42, ki: 40.28, kd: 26, d_filter_hz: 1.365, ka: 4, wa_center_hz: 20, wa_xi: 2, integrator_limit: 5}
    y:  {kp: 53.42, ki: 40.28, kd: 26, d_filter_hz: 1.365, ka: 4, wa_center_hz: 20, wa_xi: 2, integrator_limit: 5}
    z:  {kp: 53.42, ki: 40.28, kd: 26, d_filter_hz: 1.365, ka: 4, wa_center_hz: 20, wa_xi: 2, integrator_limit: 5}
    rx: {kp: 0.40065, ki: 0.3021, kd: 0.195, d_filter_hz: 1.365, ka: 0.03, wa_center_hz: 20, wa_xi: 2, integrator_limit: 0.5}
    ry: {kp: 0.414005, ki: 0.31217, kd: 0.2015, d_filter_hz: 1.365, ka: 0.031, wa_center_hz: 20, wa_xi: 2, integrator_limit: 0.5}
    rz: {kp: 0.5675875, ki: 0.427975, kd: 0.27625, d_filter_hz: 1.365, ka: 0.0425, wa_center_hz: 20, wa_xi: 2, integrator_limit: 0.5}

# The sensors as they are on the hardware (plant's sensor model).
sensors:
  psd_resolution_m: 100.0e-9
  psd_angle_resolution_rad: 1.0e-5
  psd_noise_m: 100.0e-9
  accel_noise_mps2: 0.0001962              # 2e-5 g
  accel_bias_drift_mps2_per_sqrt_s: 1.0e-6
  accel_range_mps2: 19.62                  # 2 g
  psd_range_m: 0.008
  adc_bits: 18
  dac_bits: 16

# How the hardware differs from the controller's model (plant only).
truth:
  force_scale: 0.92
  field_variation: 0.12
  com_offset_m: {x: 0.0, y: 0.0, z: 0.0}
  integrator_rate_hz: 10000.0              # integer multiple of control.loop_rate_hz
