// Online recursive-least-squares estimate of the cross-coupling matrix R_cp of
// eq. 30, R_cp * F_cmd = blockdiag(M, J) * measured acceleration, and its
// rectification R_rt = R_cp^{-1} (eq. 31). Every row of R_cp shares the same
// regressor F_cmd, so one 6x6 covariance serves all six outputs.
// Fixed-size; no allocation after construction. See docs/algorithms/rectification.md.
#pragma once

#include <cstdint>

#include "mvip/core/types.hpp"

namespace mvip::core {

struct CouplingEstimatorConfig {
  double forgetting = 0.999;          // lambda in (0, 1]; memory ~ 1/(1 - lambda) samples
  double initial_covariance = 10.0;   // P0 = this * I, 1/N^2
  double max_covariance_trace = 1e4;  // wind-up bound while the excitation is poor
  int window = 2000;                  // samples per convergence-measure window
};

class CouplingEstimator {
 public:
  // Throws std::invalid_argument naming the bad parameter.
  CouplingEstimator(double mass_kg, const Mat3& inertia_kgm2, const CouplingEstimatorConfig& config = {});

  // One pair (commanded wrench [F; tau], measured generalised acceleration
  // [P_ddot; omega_dot]). Non-finite input (or an update that would become
  // non-finite) throws std::invalid_argument and leaves the state intact.
  void update(const Vec6& commanded_wrench, const Vec6& measured_accel);

  const Mat6& coupling() const { return r_cp_; }
  const Mat6& covariance() const { return p_; }
  double condition_number() const;  // 2-norm condition of R_cp
  // R_cp^{-1}; throws std::runtime_error if cond(R_cp) > max_condition.
  Mat6 rectification(double max_condition = 100.0) const;

  // ||R_k - R_{k-window}||_F / ||R_k||_F over the last complete window
  // (infinity until one window has passed).
  double relative_change() const { return relative_change_; }
  // Running mean of |a-priori residual|^2 / |M a|^2 over about one window.
  double normalised_residual() const;
  bool converged(double max_relative_change, double max_normalised_residual) const;
  // Standard error of every R_cp entry from the estimator's own covariance:
  // SE(j, k) = sqrt(noise_j * P_kk * correlation), with noise_j the running
  // mean of row j's squared a-priori residual (about one window) and
  // `correlation` the variance inflation of coloured noise (1 for white; for
  // noise through a one-pole low-pass with pole a, (1 + a) / (1 - a)).
  // For lambda = 1, P ~ (sum phi phi')^-1, so this is the least-squares error.
  // Throws std::invalid_argument unless correlation is finite and >= 1.
  Mat6 standard_errors(double correlation = 1.0) const;

  std::uint64_t updates() const { return updates_; }
  int covariance_resets() const { return resets_; }
  void reset();  // back to R_cp = I, P = P0

 private:
  void bound_covariance();

  CouplingEstimatorConfig cfg_;
  Mat6 inertia_ = Mat6::Identity();  // blockdiag(M, J)
  Mat6 r_cp_ = Mat6::Identity();
  Mat6 p_ = Mat6::Identity();
  Mat6 window_start_ = Mat6::Identity();
  double relative_change_ = 0.0;
  double residual_energy_ = 0.0;
  double output_energy_ = 0.0;
  Vec6 residual_power_ = Vec6::Zero();  // per row, running mean of e_j^2
  std::uint64_t updates_ = 0;
  int resets_ = 0;
};

}  // namespace mvip::core
