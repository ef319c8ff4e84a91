#include "mvip/core/min_max_allocator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mvip::core {

MinMaxCurrentAllocator::MinMaxCurrentAllocator(const Mat68& c_k, double current_limit_a, double tolerance_a)
    : qp_(c_k, current_limit_a), tolerance_a_(tolerance_a) {
  if (!std::isfinite(tolerance_a) || !(tolerance_a > 0.0)) {
    throw std::invalid_argument("MinMaxCurrentAllocator: tolerance_a must be finite and > 0, got " +
                                std::to_string(tolerance_a));
  }
}

AllocationResult MinMaxCurrentAllocator::allocate(const Vec6& wrench, const Vec8& q,
                                                  const CoilMask& healthy) const {
  AllocationResult best = qp_.allocate(wrench, q, healthy);
  if (!best.feasible) return best;
  // The QP answer is feasible with peak hi; the optimal peak t* lies in [0, hi].
  // Feasibility is monotone in t (a larger box contains the smaller), so bisect.
  double hi = best.currents.cwiseAbs().maxCoeff();
  double lo = 0.0;
  int steps = 0;
  while (hi - lo > tolerance_a_ && steps < kMaxBisections && hi > 0.0) {
    const double mid = 0.5 * (lo + hi);
    ++steps;
    const AllocationResult r = qp_.allocate(wrench, q, healthy, mid);
    if (r.feasible) {
      best = r;
      hi = mid;
    } else {
      lo = mid;
    }
  }
  best.iterations = steps;
  const double limit = qp_.current_limit_a();
  for (int i = 0; i < kCoils; ++i) {
    best.saturated.set(static_cast<std::size_t>(i), std::abs(best.currents(i)) >= limit * (1.0 - 1e-9));
  }
  return best;
}

}  // namespace mvip::core
