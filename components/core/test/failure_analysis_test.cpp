// The truth about coil failures (section 2.1's claim corrected): all single
// failures survive; of the 28 double failures exactly the 16 that take one
// horizontal and one vertical coil survive.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <limits>
#include <stdexcept>

#include "mvip/core/actuation_matrix.hpp"
#include "mvip/core/failure_analysis.hpp"

using namespace mvip::core;

namespace {
Mat68 c_k() { return actuation_matrix(0.12, 0.10); }
bool horizontal(int index) { return index % 2 == 0; }  // coils 1,3,5,7

// Rank by a different decomposition than the analysis uses (SVD there).
int independent_rank(const CoilMask& failed) {
  Eigen::FullPivLU<Mat68> lu(restrict_to_healthy(c_k(), ~failed));
  lu.setThreshold(1e-9);
  return static_cast<int>(lu.rank());
}

CoilMask coils(std::initializer_list<int> numbers) {
  CoilMask m;
  for (int n : numbers) m.set(static_cast<std::size_t>(n - 1));
  return m;
}
}  // namespace

TEST(FailureAnalysis, EnumeratesEverySingleAndDoubleFailureOnce) {
  const auto cases = analyse_single_and_double_failures(c_k());
  ASSERT_EQ(cases.size(), 36u);
  for (std::size_t k = 0; k < 8; ++k) EXPECT_EQ(cases[k].failed.count(), 1u);
  for (std::size_t k = 8; k < 36; ++k) EXPECT_EQ(cases[k].failed.count(), 2u);
  for (std::size_t a = 0; a < cases.size(); ++a) {
    for (std::size_t b = a + 1; b < cases.size(); ++b) EXPECT_NE(cases[a].failed, cases[b].failed);
  }
}

TEST(FailureAnalysis, ControllabilityMatchesAnIndependentRank) {
  for (const FailureCase& fc : analyse_single_and_double_failures(c_k())) {
    const int rank = independent_rank(fc.failed);
    EXPECT_EQ(fc.rank, rank) << fc.failed;
    EXPECT_EQ(fc.controllable, rank == kDof) << fc.failed;
  }
}

TEST(FailureAnalysis, SixteenOfTwentyEightDoubleFailuresSurviveOneHorizontalOneVertical) {
  int singles_ok = 0, doubles_ok = 0;
  for (const FailureCase& fc : analyse_single_and_double_failures(c_k())) {
    if (fc.failed.count() == 1) {
      singles_ok += fc.controllable;
      continue;
    }
    int first = -1, second = -1;
    for (int i = 0; i < kCoils; ++i) {
      if (fc.failed.test(static_cast<std::size_t>(i))) (first < 0 ? first : second) = i;
    }
    EXPECT_EQ(fc.controllable, horizontal(first) != horizontal(second)) << fc.failed;
    doubles_ok += fc.controllable;
  }
  EXPECT_EQ(singles_ok, 8);
  EXPECT_EQ(doubles_ok, 16);
}

TEST(FailureAnalysis, LostDirectionIsAUnitWrenchNoHealthyCoilCanMake) {
  for (const FailureCase& fc : analyse_single_and_double_failures(c_k())) {
    if (fc.controllable) {
      EXPECT_EQ(fc.lost_direction, Vec6::Zero());
      EXPECT_TRUE(fc.lost_label.empty());
      continue;
    }
    EXPECT_EQ(fc.rank, 5) << fc.failed;
    EXPECT_NEAR(fc.lost_direction.norm(), 1.0, 1e-12);
    const Mat68 healthy_ck = restrict_to_healthy(c_k(), ~fc.failed);
    EXPECT_LT((healthy_ck.transpose() * fc.lost_direction).cwiseAbs().maxCoeff(), 1e-12) << fc.failed;
    EXPECT_FALSE(fc.lost_label.empty());
  }
}

TEST(FailureAnalysis, OpposedPairsLoseTheirAxisAndNeighboursLoseAMix) {
  EXPECT_EQ(analyse_failure(c_k(), coils({1, 5})).lost_label, "Fx");
  EXPECT_EQ(analyse_failure(c_k(), coils({3, 7})).lost_label, "Fy");
  // The paper says these survive; they do not.
  const FailureCase vertical = analyse_failure(c_k(), coils({2, 6}));
  EXPECT_FALSE(vertical.controllable);
  EXPECT_EQ(vertical.lost_direction(kZ), 0.0);  // the remaining pair still lifts
  const FailureCase neighbours = analyse_failure(c_k(), coils({1, 3}));
  EXPECT_FALSE(neighbours.controllable);
  EXPECT_NE(neighbours.lost_label.find("Tz"), std::string::npos);
  EXPECT_NE(neighbours.lost_label.find("Fx"), std::string::npos);
  EXPECT_TRUE(analyse_failure(c_k(), coils({1, 2})).controllable);
}

TEST(FailureAnalysis, LabelsAxesAndCombinations) {
  Vec6 u = Vec6::Zero();
  u(kRy) = -2.0;
  EXPECT_EQ(wrench_direction_label(u), "-Ty");
  u << 1, -1, 0, 0, 0, 0;
  EXPECT_EQ(wrench_direction_label(u), "+0.707 Fx -0.707 Fy");
}

TEST(FailureAnalysis, RejectsNonFiniteMatrix) {
  Mat68 bad = c_k();
  bad(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(analyse_failure(bad, CoilMask()), std::invalid_argument);
}
