// Out of reach or not controllable: the allocator returns box-feasible currents
// that minimise the weighted wrench error first and the current norm second.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <Eigen/Dense>

#include "mvip/core/actuation_matrix.hpp"
#include "mvip/core/current_allocator.hpp"

using namespace mvip::core;

namespace {
constexpr double kLimit = 2.0;
const double kQ = 0.92 * 12.31;
Mat68 c_k() { return actuation_matrix(0.12, 0.10); }
}  // namespace

// Only coils 1 and 5 push along x, so 1000 N is out of reach: both go to the limit
// (+2 A, -2 A, no net tau_z) and every other coil stays at zero (norm second).
TEST(CurrentAllocatorDegraded, OutOfReachForceSaturatesOnlyTheCoilsThatHelp) {
  const CurrentAllocator alloc(c_k(), kLimit);
  Vec6 f;
  f << 1000.0, 0, 0, 0, 0, 0;
  const AllocationResult r = alloc.allocate(f, Vec8::Constant(kQ), all_coils_healthy());
  Vec8 expected = Vec8::Zero();
  expected(0) = kLimit;
  expected(4) = -kLimit;
  EXPECT_TRUE(r.controllable);
  EXPECT_FALSE(r.feasible);
  EXPECT_LT((r.currents - expected).cwiseAbs().maxCoeff(), 1e-12);
  Vec6 lost = Vec6::Zero();
  lost(0) = 1000.0 - 2.0 * kQ * kLimit;
  EXPECT_LT((r.residual - lost).cwiseAbs().maxCoeff(), 1e-9);
}

// With coils 1 and 5 failed Fx is lost (eq. 1b); the other five axes are still
// produced exactly, with the minimum-norm currents of the reduced problem.
TEST(CurrentAllocatorDegraded, LostFxStillProducesTheOtherFiveAxes) {
  const CurrentAllocator alloc(c_k(), kLimit);
  CoilMask healthy = all_coils_healthy();
  healthy.reset(0);
  healthy.reset(4);
  Vec6 f;
  f << 5.0, 3.0, 10.0, 0.2, -0.3, 0.1;
  const Vec8 q = Vec8::Constant(kQ);
  const AllocationResult r = alloc.allocate(f, q, healthy);
  EXPECT_FALSE(r.controllable);
  EXPECT_FALSE(r.feasible);
  Vec6 lost = Vec6::Zero();
  lost(0) = 5.0;
  EXPECT_LT((r.residual - lost).cwiseAbs().maxCoeff(), 1e-9);
  // Independent reference: pseudo-inverse of the five reachable rows.
  Eigen::Matrix<double, 5, 8> reduced = (c_k() * q.asDiagonal()).bottomRows<5>();
  reduced.col(0).setZero();
  reduced.col(4).setZero();
  const Vec8 reference = reduced.completeOrthogonalDecomposition().solve(f.tail<5>());
  EXPECT_LT((r.currents - reference).cwiseAbs().maxCoeff(), 1e-10);
}

// The lexicographic optimum: no box-feasible move lowers the weighted wrench error,
// and no move that keeps the produced wrench lowers the energy.
RC_GTEST_PROP(CurrentAllocatorDegraded, NoBoxMoveLowersTheWrenchErrorThenTheEnergy, ()) {
  const CurrentAllocator alloc(c_k(), kLimit);
  Vec8 q;
  for (int i = 0; i < kCoils; ++i) q(i) = kQ * (1.0 + *rc::gen::inRange(-100, 101) / 1000.0);
  Vec6 f;
  for (int k = 0; k < 3; ++k) f(k) = *rc::gen::inRange(-200, 201) * 1.0;
  for (int k = 3; k < 6; ++k) f(k) = *rc::gen::inRange(-200, 201) / 10.0;
  const CoilMask healthy(*rc::gen::inRange(0, 256));
  const AllocationResult r = alloc.allocate(f, q, healthy);
  const Vec6 w = alloc.residual_weights();
  const Mat68 a = c_k() * q.asDiagonal();
  const double error = w.cwiseProduct(r.residual).squaredNorm();
  const double scale = 1.0 + w.cwiseProduct(f).squaredNorm();
  for (int trial = 0; trial < 20; ++trial) {
    Vec8 move = Vec8::Zero();
    for (int i = 0; i < kCoils; ++i) {
      if (healthy.test(static_cast<std::size_t>(i))) move(i) = *rc::gen::inRange(-1000, 1001) / 1000.0;
    }
    const double t = std::pow(10.0, -*rc::gen::inRange(0, 5));
    const Vec8 moved = (r.currents + t * move).cwiseMax(-kLimit).cwiseMin(kLimit);
    RC_ASSERT(w.cwiseProduct(f - a * moved).squaredNorm() >= error - 1e-9 * scale);
  }
  // Moves that keep the produced wrench (null space of the healthy columns) and
  // stay in the box never lower the energy.
  Mat68 a_healthy = restrict_to_healthy(a, healthy);
  Eigen::MatrixXd kernel = Eigen::FullPivLU<Mat68>(a_healthy).kernel();
  for (int i = 0; i < kCoils; ++i) {
    if (!healthy.test(static_cast<std::size_t>(i))) kernel.row(i).setZero();
  }
  Eigen::VectorXd mix(kernel.cols());
  for (Eigen::Index c = 0; c < mix.size(); ++c) mix(c) = *rc::gen::inRange(-100, 101);
  const Vec8 d = kernel * mix;
  if (d.norm() <= 1e-6) return;  // so few coils left that the wrench fixes the currents
  double reach = 1e9;
  for (int i = 0; i < kCoils; ++i) {
    const double di = d(i) / d.norm();
    if (std::abs(di) > 1e-12) reach = std::min(reach, ((di > 0 ? kLimit : -kLimit) - r.currents(i)) / di);
  }
  for (double frac : {1e-3, 0.1, 0.5, 1.0}) {
    const Vec8 moved = r.currents + frac * reach * d.normalized();
    RC_ASSERT(moved.squaredNorm() >= r.currents.squaredNorm() - 1e-9);
  }
}
