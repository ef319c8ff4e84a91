// Bad inputs are refused with a message naming the parameter; the allocator is
// unchanged afterwards.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

#include "mvip/core/actuation_matrix.hpp"
#include "mvip/core/current_allocator.hpp"

using namespace mvip::core;

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

template <typename F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no std::invalid_argument thrown>";
}
}  // namespace

TEST(CurrentAllocatorInputs, ConstructorRejectsBadLimit) {
  for (double bad : {0.0, -1.0, kNaN, kInf}) {
    EXPECT_NE(message_of([&] { CurrentAllocator(actuation_matrix(0.12, 0.10), bad); }).find("current_limit_a"),
              std::string::npos)
        << bad;
  }
}

TEST(CurrentAllocatorInputs, ConstructorRejectsNonFiniteOrRankDeficientCk) {
  Mat68 nan_ck = actuation_matrix(0.12, 0.10);
  nan_ck(2, 3) = kNaN;
  EXPECT_NE(message_of([&] { CurrentAllocator(nan_ck, 2.0); }).find("c_k"), std::string::npos);
  Mat68 no_x = actuation_matrix(0.12, 0.10);
  no_x.row(0).setZero();
  EXPECT_NE(message_of([&] { CurrentAllocator(no_x, 2.0); }).find("c_k"), std::string::npos);
}

TEST(CurrentAllocatorInputs, AllocateRejectsBadInputsAndKeepsWorking) {
  const CurrentAllocator alloc(actuation_matrix(0.12, 0.10), 2.0);
  const Vec8 q = Vec8::Constant(11.3);
  Vec6 f;
  f << 1, 2, 3, 0.1, 0.2, 0.3;
  const AllocationResult before = alloc.allocate(f, q, all_coils_healthy());

  Vec6 bad_f = f;
  bad_f(4) = kNaN;
  EXPECT_NE(message_of([&] { alloc.allocate(bad_f, q, all_coils_healthy()); }).find("wrench"), std::string::npos);
  Vec8 bad_q = q;
  bad_q(2) = -1.0;
  EXPECT_NE(message_of([&] { alloc.allocate(f, bad_q, all_coils_healthy()); }).find("force_constants_npa[2]"),
            std::string::npos);
  EXPECT_NE(message_of([&] { alloc.allocate(f, q, all_coils_healthy(), 2.5); }).find("limit_a"), std::string::npos);

  // A failed coil's force constant is irrelevant, even if garbage.
  CoilMask healthy = all_coils_healthy();
  healthy.reset(2);
  bad_q(2) = kNaN;
  EXPECT_NO_THROW(alloc.allocate(f, bad_q, healthy));

  const AllocationResult after = alloc.allocate(f, q, all_coils_healthy());
  EXPECT_EQ(before.currents, after.currents);
  EXPECT_DOUBLE_EQ(alloc.current_limit_a(), 2.0);
}
