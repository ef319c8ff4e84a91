// Optimum current allocation of section 4.2 (eqs. 21-26), made fit for flight:
// the paper's KKT solution is only the unsaturated special case of
//
//   minimise 1/2 I^T I   subject to   A I = F_T,  |I_i| <= I_max,  I_i = 0 for failed coils,
//
// with A = C_K * diag(Q) (Q_i: force per ampere of coil i at the current pose).
// Saturated and out-of-reach cases are solved exactly by a bounded primal
// active-set method; see docs/algorithms/allocation.md.
#pragma once

#include "mvip/core/types.hpp"

namespace mvip::core {

struct AllocationResult {
  Vec8 currents = Vec8::Zero();  // A, coil 1..8
  CoilMask saturated;            // coils at +/- the current limit
  Vec6 residual = Vec6::Zero();  // F_T - A*I: wrench that could not be produced (N, N*m)
  bool controllable = false;     // healthy C_K columns span all 6 wrench directions
  bool feasible = false;         // residual is zero (within tolerance)
  int iterations = 0;            // subproblem solves used (<= CurrentAllocator::kMaxIterations)
};

class CurrentAllocator {
 public:
  // Hard bound on subproblem solves per call: start + 3*8 per phase, two phases.
  static constexpr int kMaxPhaseIterations = 3 * kCoils;
  static constexpr int kMaxIterations = 2 + 2 * kMaxPhaseIterations;

  // c_k: eq. 1b (must be finite and span all wrenches with every coil healthy);
  // current_limit_a: |I_i| bound, > 0. Throws std::invalid_argument naming the parameter.
  CurrentAllocator(const Mat68& c_k, double current_limit_a);

  // Every control cycle. No heap allocation, bounded work, never NaN, never above the limit.
  // wrench: F_T [Fx Fy Fz tau_x tau_y tau_z]; force_constants_npa: Q_i > 0 for healthy coils
  // (ignored for failed ones). Throws std::invalid_argument on non-finite inputs.
  AllocationResult allocate(const Vec6& wrench, const Vec8& force_constants_npa,
                            const CoilMask& healthy) const;

  // Same with a tighter bound 0 < limit_a <= current_limit_a() (thermal derating, and the
  // bisection of MinMaxCurrentAllocator). Throws std::invalid_argument otherwise.
  AllocationResult allocate(const Vec6& wrench, const Vec8& force_constants_npa,
                            const CoilMask& healthy, double limit_a) const;

  double current_limit_a() const { return limit_a_; }
  // Row weights of the wrench-error norm: 1 for forces, 1/arm for torques (1/m).
  const Vec6& residual_weights() const { return weights_; }
  bool controllable(const CoilMask& healthy) const { return controllable_[healthy.to_ulong()]; }

 private:
  Mat68 c_k_;
  double limit_a_;
  Vec6 weights_;
  std::bitset<256> controllable_;  // precomputed rank test for every healthy mask
};

}  // namespace mvip::core
