// Whatever is asked, the coils never see more than the limit, failed coils carry
// nothing, and the result is never NaN.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "mvip/core/actuation_matrix.hpp"
#include "mvip/core/current_allocator.hpp"

using namespace mvip::core;

namespace {
const double kQ = 0.92 * 12.31;
}

RC_GTEST_PROP(CurrentAllocatorLimits, NeverExceedsTheLimitAndFailedCoilsCarryZero, ()) {
  const double limit = *rc::gen::inRange(1, 41) / 10.0;
  const CurrentAllocator alloc(actuation_matrix(0.12, 0.10), 4.0);
  Vec8 q;
  for (int i = 0; i < kCoils; ++i) q(i) = kQ * (1.0 + *rc::gen::inRange(-100, 101) / 1000.0);
  const double scale = std::pow(10.0, *rc::gen::inRange(-3, 7));  // mN to MN
  Vec6 f;
  for (int k = 0; k < kDof; ++k) f(k) = scale * *rc::gen::inRange(-1000, 1001) / 1000.0;
  const CoilMask healthy(*rc::gen::inRange(0, 256));
  const AllocationResult r = alloc.allocate(f, q, healthy, limit);
  RC_ASSERT(r.currents.allFinite());
  RC_ASSERT(r.residual.allFinite());
  RC_ASSERT(r.currents.cwiseAbs().maxCoeff() <= limit);
  for (int i = 0; i < kCoils; ++i) {
    if (!healthy.test(static_cast<std::size_t>(i))) RC_ASSERT(r.currents(i) == 0.0);
  }
  // The reported residual is the truth about the currents returned.
  const Vec6 produced = actuation_matrix(0.12, 0.10) * q.cwiseProduct(r.currents);
  RC_ASSERT((f - produced - r.residual).cwiseAbs().maxCoeff() <= 1e-9 * (1.0 + f.cwiseAbs().maxCoeff()));
  RC_ASSERT(r.iterations <= CurrentAllocator::kMaxIterations);
}

TEST(CurrentAllocatorLimits, SaturatedMaskNamesTheCoilsAtTheLimit) {
  const CurrentAllocator alloc(actuation_matrix(0.12, 0.10), 2.0);
  Vec6 f;
  f << 1000.0, 0, 0, 0, 0, 0;
  const AllocationResult r = alloc.allocate(f, Vec8::Constant(kQ), all_coils_healthy());
  EXPECT_EQ(r.saturated, CoilMask("00010001"));  // coils 1 and 5
}
