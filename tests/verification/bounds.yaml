# Regression bounds of the verification campaign (issue #7), enforced by
# `mvip-verify` (exit 1 when one fails) and so by the CI test
# mvip_verification_ci. Each is the paper's figure with a margin or, where the
# simulation differs from the paper, the measured value with a margin; the
# note says which. docs/results.md lists each beside the value measured.
bounds:
  x_slope_1_10_db_per_dec: {max: -35, note: "paper -40 dB/dec between 1 and 10 Hz; 5 dB/dec margin"}
  x_cutoff_hz: {min: 0.3, max: 1.5, note: "paper 0.8 Hz"}
  contour_tracking_error_um: {max: 3500, note: "paper < 2 um; measured 2.75 mm at the CI circle (period 8 s): the I-PD law lags a moving setpoint (docs/results.md, Contouring); a broken loop exceeds it or fails the run"}
  position_noise_um: {max: 1.0, note: "paper 1 um (Table 3)"}
  rotation_noise_urad: {max: 30, note: "paper 0.03 mrad (Table 3)"}
  worst_case_attenuation_db: {max: -20, note: "0.1 g at 3 Hz attenuated by at least 20 dB (as the Isolation test)"}
  worst_case_peak_displacement_mm: {max: 4.5, note: "inside the 5 mm stroke with 0.5 mm margin"}
