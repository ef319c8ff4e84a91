// The allocator solves the constrained problem of section 4.2 exactly: eq. 25 when
// nothing saturates, the constrained optimum (not clipped currents) when coils do.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <Eigen/Dense>

#include "mvip/core/actuation_matrix.hpp"
#include "mvip/core/current_allocator.hpp"

using namespace mvip::core;

namespace {

constexpr double kLimit = 2.0;
const double kQ = 0.92 * 12.31;  // calibrated force constant at the centre, N/A

Mat68 c_k() { return actuation_matrix(0.12, 0.10); }

// Q_i around 11.3 N/A with up to +/-10 % spread (pose-dependent field, eq. 11).
Vec8 gen_force_constants() {
  Vec8 q;
  for (int i = 0; i < kCoils; ++i) q(i) = kQ * (1.0 + *rc::gen::inRange(-100, 101) / 1000.0);
  return q;
}

Vec8 gen_box_currents(double limit) {
  Vec8 x;
  for (int i = 0; i < kCoils; ++i) x(i) = limit * *rc::gen::inRange(-1000, 1001) / 1000.0;
  return x;
}

Mat68 effective(const Vec8& q) { return c_k() * q.asDiagonal(); }

// Eq. 25 in currents: [I -A^T; A 0] [I; lambda] = [0; F_T], solved densely.
Vec8 kkt_eq25(const Mat68& a, const Vec6& f) {
  Eigen::Matrix<double, 14, 14> k = Eigen::Matrix<double, 14, 14>::Zero();
  k.topLeftCorner<8, 8>().setIdentity();
  k.topRightCorner<8, 6>() = -a.transpose();
  k.bottomLeftCorner<6, 8>() = a;
  Eigen::Matrix<double, 14, 1> rhs = Eigen::Matrix<double, 14, 1>::Zero();
  rhs.tail<6>() = f;
  return k.fullPivLu().solve(rhs).head<8>();
}

}  // namespace

TEST(CurrentAllocatorOptimality, EqualsClosedFormKktOfEq25WhenNothingSaturates) {
  const CurrentAllocator alloc(c_k(), kLimit);
  Vec8 q;
  q << 11.1, 11.5, 11.3, 10.9, 11.6, 11.2, 11.0, 11.4;
  Vec6 f;
  f << 3.0, -2.0, 5.0, 0.2, -0.1, 0.3;
  const AllocationResult r = alloc.allocate(f, q, all_coils_healthy());
  EXPECT_TRUE(r.feasible);
  EXPECT_TRUE(r.controllable);
  EXPECT_TRUE(r.saturated.none());
  EXPECT_LT((r.currents - kkt_eq25(effective(q), f)).cwiseAbs().maxCoeff(), 1e-12);
}

RC_GTEST_PROP(CurrentAllocatorOptimality, EqualsEq25WheneverItFitsTheBox, ()) {
  const Vec8 q = gen_force_constants();
  Vec6 f;
  for (int k = 0; k < 3; ++k) f(k) = *rc::gen::inRange(-20000, 20001) / 1000.0;
  for (int k = 3; k < 6; ++k) f(k) = *rc::gen::inRange(-2000, 2001) / 1000.0;
  const Vec8 expected = kkt_eq25(effective(q), f);
  RC_PRE(expected.cwiseAbs().maxCoeff() < kLimit * 0.999);
  const AllocationResult r = CurrentAllocator(c_k(), kLimit).allocate(f, q, all_coils_healthy());
  RC_ASSERT(r.feasible);
  RC_ASSERT((r.currents - expected).cwiseAbs().maxCoeff() < 1e-11);
}

// F_T = A*I for some I in the box is reachable by construction: the allocator must
// produce it exactly, within the limit, with no more energy than that I.
RC_GTEST_PROP(CurrentAllocatorOptimality, ProducesEveryReachableWrenchExactly, ()) {
  const Vec8 q = gen_force_constants();
  const Vec8 witness = gen_box_currents(kLimit);
  const Vec6 f = effective(q) * witness;
  const AllocationResult r = CurrentAllocator(c_k(), kLimit).allocate(f, q, all_coils_healthy());
  RC_ASSERT(r.feasible);
  RC_ASSERT((effective(q) * r.currents - f).cwiseAbs().maxCoeff() < 1e-9);
  RC_ASSERT(r.residual.cwiseAbs().maxCoeff() < 1e-9);
  RC_ASSERT(r.currents.cwiseAbs().maxCoeff() <= kLimit);
  RC_ASSERT(r.currents.squaredNorm() <= witness.squaredNorm() + 1e-9);
  RC_ASSERT(r.iterations <= CurrentAllocator::kMaxIterations);
}

// Optimality of the constrained answer: moving along the null space of A keeps
// the wrench; no such move that stays inside the box may lower 1/2 I^T I.
RC_GTEST_PROP(CurrentAllocatorOptimality, NullSpaceMovesInsideTheBoxNeverLowerEnergy, ()) {
  const Vec8 q = gen_force_constants();
  const Vec6 f = effective(q) * gen_box_currents(kLimit);
  const AllocationResult r = CurrentAllocator(c_k(), kLimit).allocate(f, q, all_coils_healthy());
  const Eigen::MatrixXd kernel = Eigen::FullPivLU<Mat68>(effective(q)).kernel();
  RC_ASSERT(kernel.cols() == 2);
  Vec8 d = kernel * Eigen::Vector2d(*rc::gen::inRange(-100, 101), *rc::gen::inRange(-100, 101));
  RC_PRE(d.norm() > 1e-6);
  d.normalize();
  for (double sign : {1.0, -1.0}) {
    double reach = 1e9;  // longest step along sign*d that stays in the box
    for (int i = 0; i < kCoils; ++i) {
      const double di = sign * d(i);
      if (std::abs(di) > 1e-12) reach = std::min(reach, ((di > 0 ? kLimit : -kLimit) - r.currents(i)) / di);
    }
    for (double frac : {1e-3, 0.1, 0.5, 1.0}) {
      const Vec8 moved = r.currents + frac * reach * sign * d;
      RC_ASSERT(moved.squaredNorm() >= r.currents.squaredNorm() - 1e-9);
    }
  }
}

// I_target has both circulating null-space modes, so the unconstrained optimum
// drives coils 7 and 8 past 2 A. Clipping it loses ~10 N of the wrench; the
// constrained optimum produces the whole wrench inside the limit.
TEST(CurrentAllocatorOptimality, BeatsClippingTheUnconstrainedOptimum) {
  Vec8 q;
  for (int i = 0; i < kCoils; ++i) q(i) = kQ * (1.0 + 0.05 * std::sin(3.1 * i));
  Vec8 witness;
  witness << 2, 2, 2, -2, 2, 2, -2, 2;
  witness *= 0.85;
  const Vec6 f = effective(q) * witness;
  const Vec8 unconstrained = kkt_eq25(effective(q), f);
  ASSERT_GT(unconstrained.cwiseAbs().maxCoeff(), 2.4);  // premise: eq. 25 violates the limit
  const Vec8 clipped = unconstrained.cwiseMax(-kLimit).cwiseMin(kLimit);
  const double clipped_error = (f - effective(q) * clipped).norm();

  const AllocationResult r = CurrentAllocator(c_k(), kLimit).allocate(f, q, all_coils_healthy());
  EXPECT_TRUE(r.feasible);
  EXPECT_GE(r.saturated.count(), 2u);
  EXPECT_LE(r.currents.cwiseAbs().maxCoeff(), kLimit);
  EXPECT_LT((f - effective(q) * r.currents).norm(), 1e-9);
  EXPECT_GT(clipped_error, 5.0);
  // And it is the cheapest way to do so: no more energy than the witness.
  EXPECT_LE(r.currents.squaredNorm(), witness.squaredNorm() + 1e-12);
}
