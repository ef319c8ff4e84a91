// The paper's contrast allocator (section 4.2, "fmincon"): minimise max|I_i|
// subject to A I = F_T. Used to compare energy against the QP allocator; not a
// flight path (it costs ~40 QP solves), but still bounded and allocation-free.
#pragma once

#include "mvip/core/current_allocator.hpp"

namespace mvip::core {

class MinMaxCurrentAllocator {
 public:
  static constexpr int kMaxBisections = 60;

  // Same inputs and validation as CurrentAllocator; tolerance_a (> 0) is the
  // accuracy of the returned peak current.
  MinMaxCurrentAllocator(const Mat68& c_k, double current_limit_a, double tolerance_a = 1e-9);

  // Bisection on the peak t: the smallest t for which the QP with limit t produces
  // F_T exactly; of all such currents it returns the minimum-norm one. If F_T is out
  // of reach even at the hardware limit, returns CurrentAllocator's best effort.
  // `iterations` counts bisection steps; `saturated` is relative to the hardware limit.
  AllocationResult allocate(const Vec6& wrench, const Vec8& force_constants_npa,
                            const CoilMask& healthy) const;

 private:
  CurrentAllocator qp_;
  double tolerance_a_;
};

}  // namespace mvip::core
