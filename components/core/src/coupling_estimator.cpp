#include "mvip/core/coupling_estimator.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mvip::core {

CouplingEstimator::CouplingEstimator(double mass_kg, const Mat3& inertia_kgm2,
                                     const CouplingEstimatorConfig& config)
    : cfg_(config) {
  if (!(std::isfinite(mass_kg) && mass_kg > 0.0))
    throw std::invalid_argument("CouplingEstimator: mass_kg must be finite and > 0");
  if (!inertia_kgm2.allFinite() || Eigen::LLT<Mat3>(inertia_kgm2).info() != Eigen::Success)
    throw std::invalid_argument("CouplingEstimator: inertia_kgm2 must be finite and positive-definite");
  if (!(config.forgetting > 0.0 && config.forgetting <= 1.0))
    throw std::invalid_argument("CouplingEstimator: forgetting must lie in (0, 1]");
  if (!(std::isfinite(config.initial_covariance) && config.initial_covariance > 0.0))
    throw std::invalid_argument("CouplingEstimator: initial_covariance must be finite and > 0");
  if (!(std::isfinite(config.max_covariance_trace) &&
        config.max_covariance_trace >= 6.0 * config.initial_covariance))
    throw std::invalid_argument("CouplingEstimator: max_covariance_trace must be >= 6 * initial_covariance");
  if (config.window < 1) throw std::invalid_argument("CouplingEstimator: window must be >= 1");
  inertia_.setZero();
  inertia_.topLeftCorner<3, 3>() = mass_kg * Mat3::Identity();
  inertia_.bottomRightCorner<3, 3>() = inertia_kgm2;
  reset();
}

void CouplingEstimator::reset() {
  r_cp_.setIdentity();  // the decoupled scheme's assumption
  p_ = cfg_.initial_covariance * Mat6::Identity();
  window_start_ = r_cp_;
  relative_change_ = std::numeric_limits<double>::infinity();
  residual_energy_ = output_energy_ = 0.0;
  residual_power_.setZero();
  updates_ = 0;
}

void CouplingEstimator::update(const Vec6& commanded_wrench, const Vec6& measured_accel) {
  if (!commanded_wrench.allFinite())
    throw std::invalid_argument("CouplingEstimator::update: commanded_wrench is not finite");
  if (!measured_accel.allFinite())
    throw std::invalid_argument("CouplingEstimator::update: measured_accel is not finite");
  const Vec6& phi = commanded_wrench;
  const Vec6 y = inertia_ * measured_accel;
  const Vec6 p_phi = p_ * phi;
  const double lambda = cfg_.forgetting;
  const Vec6 gain = p_phi / (lambda + phi.dot(p_phi));  // denominator >= lambda > 0
  const Vec6 error = y - r_cp_ * phi;                    // a-priori residual
  Mat6 r_next = r_cp_ + error * gain.transpose();
  Mat6 p_next = (p_ - gain * p_phi.transpose()) / lambda;
  p_next = 0.5 * (p_next + p_next.transpose());  // round-off would make P drift asymmetric
  if (!r_next.allFinite() || !p_next.allFinite())
    throw std::invalid_argument("CouplingEstimator::update: input too large, the update overflows");

  r_cp_ = r_next;
  p_ = p_next;
  bound_covariance();
  const double alpha = 1.0 / cfg_.window;
  residual_energy_ += alpha * (error.squaredNorm() - residual_energy_);
  output_energy_ += alpha * (y.squaredNorm() - output_energy_);
  residual_power_ += alpha * (error.cwiseAbs2() - residual_power_);
  if (++updates_ % static_cast<std::uint64_t>(cfg_.window) == 0) {
    relative_change_ = (r_cp_ - window_start_).norm() / std::max(r_cp_.norm(), 1e-12);
    window_start_ = r_cp_;
  }
}

void CouplingEstimator::bound_covariance() {
  // Forgetting without excitation inflates P by 1/lambda per sample (wind-up).
  // Scaling keeps its shape and the SPD property; a non-positive diagonal, or
  // a failed Cholesky once per window, means round-off won and P restarts.
  const double trace = p_.trace();
  if (trace > cfg_.max_covariance_trace) p_ *= cfg_.max_covariance_trace / trace;
  const bool check = (updates_ + 1) % static_cast<std::uint64_t>(cfg_.window) == 0;
  if ((p_.diagonal().array() <= 0.0).any() || (check && Eigen::LLT<Mat6>(p_).info() != Eigen::Success)) {
    p_ = cfg_.initial_covariance * Mat6::Identity();
    ++resets_;
  }
}

double CouplingEstimator::normalised_residual() const {
  return output_energy_ > 0.0 ? residual_energy_ / output_energy_ : std::numeric_limits<double>::infinity();
}

bool CouplingEstimator::converged(double max_relative_change, double max_normalised_residual) const {
  return relative_change_ <= max_relative_change && normalised_residual() <= max_normalised_residual;
}

Mat6 CouplingEstimator::standard_errors(double correlation) const {
  if (!(std::isfinite(correlation) && correlation >= 1.0))
    throw std::invalid_argument("CouplingEstimator::standard_errors: correlation must be finite and >= 1");
  if (updates_ == 0) return Mat6::Constant(std::numeric_limits<double>::infinity());
  return (correlation * residual_power_ * p_.diagonal().transpose()).cwiseSqrt();
}

double CouplingEstimator::condition_number() const {
  const Vec6 s = Eigen::JacobiSVD<Mat6>(r_cp_).singularValues();
  return s(5) > 0.0 ? s(0) / s(5) : std::numeric_limits<double>::infinity();
}

Mat6 CouplingEstimator::rectification(double max_condition) const {
  const double cond = condition_number();
  if (!(cond <= max_condition))
    throw std::runtime_error("CouplingEstimator::rectification: R_cp is ill-conditioned (cond = " +
                             std::to_string(cond) + " > max_condition = " + std::to_string(max_condition) + ")");
  return r_cp_.inverse();
}

}  // namespace mvip::core
