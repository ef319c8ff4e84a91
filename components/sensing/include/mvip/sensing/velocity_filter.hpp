// Velocity of the six pose axes: a backward difference, low-passed by a
// first-order filter (backward-Euler discretisation of s / (tau s + 1)):
//
//   v_k = v_{k-1} + alpha_k ((p_k - p_{k-1}) / dt_k - v_{k-1}),  alpha_k = dt_k / (tau + dt_k)
//
// dt_k comes from the samples' times (the estimator passes frame seq x
// period: the sensors' own clock, not the bus stamps), so a lost frame
// changes the step, not the result: a ramp p = v0 t gives v -> v0 as
// (1 - alpha)^k for any spacing. State per axis, fixed size, no allocation.
#pragma once

#include <cstdint>

#include "mvip/core/types.hpp"

namespace mvip::sensing {

class VelocityFilter {
 public:
  // Throws std::invalid_argument unless cutoff_hz is > 0 and finite.
  explicit VelocityFilter(double cutoff_hz);

  // Feeds the pose sampled at sample_time_s. The first sample only primes the
  // filter (velocity stays 0); a time not after the previous one is ignored.
  const core::Vec6& update(const core::Vec6& pose, double sample_time_s);

  const core::Vec6& velocity() const { return velocity_; }
  double time_constant_s() const { return tau_s_; }
  void reset();

 private:
  double tau_s_;
  core::Vec6 last_pose_ = core::Vec6::Zero();
  core::Vec6 velocity_ = core::Vec6::Zero();
  double last_time_s_ = 0.0;
  bool primed_ = false;
};

}  // namespace mvip::sensing
