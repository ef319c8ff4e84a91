// The paper's min-max contrast (section 4.2): it produces the same wrench with a
// lower or equal peak current, and the QP never spends more energy (Figure 8).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <Eigen/Dense>
#include <stdexcept>

#include "mvip/core/actuation_matrix.hpp"
#include "mvip/core/min_max_allocator.hpp"

using namespace mvip::core;

namespace {
constexpr double kLimit = 2.0;
Mat68 c_k() { return actuation_matrix(0.12, 0.10); }

Vec8 gen_force_constants() {
  Vec8 q;
  for (int i = 0; i < kCoils; ++i) q(i) = 0.92 * 12.31 * (1.0 + *rc::gen::inRange(-100, 101) / 1000.0);
  return q;
}
}  // namespace

RC_GTEST_PROP(CurrentAllocatorMinMax, SameWrenchLowerPeakMoreEnergy, ()) {
  const Vec8 q = gen_force_constants();
  Vec8 witness;
  for (int i = 0; i < kCoils; ++i) witness(i) = kLimit * *rc::gen::inRange(-1000, 1001) / 1000.0;
  const Mat68 a = c_k() * q.asDiagonal();
  const Vec6 f = a * witness;
  const AllocationResult qp = CurrentAllocator(c_k(), kLimit).allocate(f, q, all_coils_healthy());
  const AllocationResult mm = MinMaxCurrentAllocator(c_k(), kLimit).allocate(f, q, all_coils_healthy());
  RC_ASSERT(mm.feasible);
  RC_ASSERT((a * mm.currents - f).cwiseAbs().maxCoeff() < 1e-8);
  const double peak = mm.currents.cwiseAbs().maxCoeff();
  RC_ASSERT(peak <= qp.currents.cwiseAbs().maxCoeff() + 1e-9);
  RC_ASSERT(peak <= witness.cwiseAbs().maxCoeff() + 1e-8);
  RC_ASSERT(qp.currents.squaredNorm() <= mm.currents.squaredNorm() + 1e-9);
  RC_ASSERT(mm.iterations <= MinMaxCurrentAllocator::kMaxBisections);

  // Optimal peak: no move in the null space of A lowers it.
  const Eigen::MatrixXd kernel = Eigen::FullPivLU<Mat68>(a).kernel();
  const Vec8 d = kernel * Eigen::Vector2d(*rc::gen::inRange(-100, 101), *rc::gen::inRange(-100, 101));
  RC_PRE(d.norm() > 1e-6);
  for (double s : {1e-4, 1e-2, 0.3}) {
    RC_ASSERT((mm.currents + s * d.normalized()).cwiseAbs().maxCoeff() >= peak - 1e-7);
    RC_ASSERT((mm.currents - s * d.normalized()).cwiseAbs().maxCoeff() >= peak - 1e-7);
  }
}

TEST(CurrentAllocatorMinMax, RejectsBadTolerance) {
  EXPECT_THROW(MinMaxCurrentAllocator(c_k(), kLimit, 0.0), std::invalid_argument);
  EXPECT_THROW(MinMaxCurrentAllocator(c_k(), -1.0), std::invalid_argument);
}
