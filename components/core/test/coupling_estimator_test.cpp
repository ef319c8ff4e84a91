#include "mvip/core/coupling_estimator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <cstdint>
#include <random>

#include "mvip/core/platform_config.hpp"

using namespace mvip::core;

namespace {

Mat6 known_coupling() {
  Mat6 r = Mat6::Identity();
  r(0, 1) = 0.12; r(1, 0) = -0.08; r(2, 4) = 0.2; r(3, 1) = 0.05;
  r(4, 0) = 0.15; r(5, 3) = -0.1; r(1, 5) = 0.07; r(3, 3) = 0.95;
  return r;
}

Mat6 generalised_inertia(const PlatformConfig& p) {
  Mat6 m = Mat6::Zero();
  m.topLeftCorner<3, 3>() = p.mass_kg * Mat3::Identity();
  m.bottomRightCorner<3, 3>() = p.inertia_kgm2;
  return m;
}

// Cheap reproducible noise for the long run (std::normal_distribution would
// dominate the run time).
struct Lcg {
  std::uint64_t s = 12345;
  double next() {  // uniform in [-1, 1)
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) * 0x1.0p-52 - 1.0;
  }
};

}  // namespace

TEST(CouplingEstimator, RecoversAKnownCouplingFromNoisyData) {
  const PlatformConfig p;
  CouplingEstimator est(p.mass_kg, p.inertia_kgm2);
  const Mat6 r_cp = known_coupling(), m_inv = generalised_inertia(p).inverse();
  std::mt19937 rng(7);
  std::normal_distribution<double> force(0.0, 3.0), torque(0.0, 0.2), noise(0.0, 2e-4);
  for (int k = 0; k < 20000; ++k) {
    Vec6 f;
    f << force(rng), force(rng), force(rng), torque(rng), torque(rng), torque(rng);
    Vec6 a = m_inv * r_cp * f;
    for (int i = 0; i < 6; ++i) a(i) += noise(rng) * (i < 3 ? 1.0 : 20.0);  // 20 ug, ~4e-3 rad/s^2
    est.update(f, a);
  }
  EXPECT_LT((est.coupling() - r_cp).cwiseAbs().maxCoeff(), 0.01);
  EXPECT_TRUE(est.converged(1e-2, 1e-3));
  const Mat6 r_rt = est.rectification();
  EXPECT_LT((r_rt * r_cp - Mat6::Identity()).cwiseAbs().maxCoeff(), 0.02);
}

TEST(CouplingEstimator, IsNotConvergedBeforeItHasSeenData) {
  const PlatformConfig p;
  CouplingEstimator est(p.mass_kg, p.inertia_kgm2);
  EXPECT_FALSE(est.converged(1.0, 1.0));
  EXPECT_EQ(est.coupling(), Mat6::Identity());
}

TEST(CouplingEstimator, CovarianceStaysSymmetricPositiveDefiniteOverTenMillionUpdates) {
  const PlatformConfig p;
  CouplingEstimatorConfig cfg;
  cfg.forgetting = 0.999;
  CouplingEstimator est(p.mass_kg, p.inertia_kgm2, cfg);
  const Mat6 map = generalised_inertia(p).inverse() * known_coupling();
  Lcg rng;
  double max_trace = 0.0;
  for (int k = 0; k < 10'000'000; ++k) {
    // Blocks of 200k samples: excited, then a single-axis command (rank one:
    // the other directions wind up), then silence (everything winds up).
    const int phase = (k / 200000) % 3;
    Vec6 f = Vec6::Zero();
    if (phase == 0) for (int i = 0; i < 6; ++i) f(i) = rng.next() * (i < 3 ? 5.0 : 0.3);
    else if (phase == 1) f(kX) = 4.0 * std::sin(1e-3 * k);
    Vec6 a = map * f;
    a(kX) += 1e-4 * rng.next();
    est.update(f, a);
    if ((k & 0xFFFF) == 0) max_trace = std::max(max_trace, est.covariance().trace());
  }
  const Mat6& cov = est.covariance();
  EXPECT_TRUE(cov.allFinite());
  EXPECT_TRUE(est.coupling().allFinite());
  EXPECT_EQ((cov - cov.transpose()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(Eigen::LLT<Mat6>(cov).info(), Eigen::Success);
  EXPECT_LE(max_trace, cfg.max_covariance_trace * (1 + 1e-12));
  EXPECT_LT((est.coupling() - known_coupling()).cwiseAbs().maxCoeff(), 0.02);
}

TEST(CouplingEstimator, NonFiniteInputThrowsAndLeavesStateIntact) {
  const PlatformConfig p;
  CouplingEstimator est(p.mass_kg, p.inertia_kgm2);
  Vec6 f = Vec6::LinSpaced(1.0, 6.0), a = Vec6::Constant(0.1);
  est.update(f, a);
  const Mat6 r = est.coupling(), cov = est.covariance();
  const auto n = est.updates();
  Vec6 bad = f;
  bad(2) = NAN;
  try {
    est.update(bad, a);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("commanded_wrench"), std::string::npos);
  }
  EXPECT_THROW(est.update(f, Vec6::Constant(INFINITY)), std::invalid_argument);
  EXPECT_THROW(est.update(Vec6::Constant(1e200), a), std::invalid_argument);  // overflows
  EXPECT_EQ(est.coupling(), r);
  EXPECT_EQ(est.covariance(), cov);
  EXPECT_EQ(est.updates(), n);
}

TEST(CouplingEstimator, RefusesToInvertAnIllConditionedCoupling) {
  const PlatformConfig p;
  CouplingEstimator est(p.mass_kg, p.inertia_kgm2);
  Mat6 r_cp = known_coupling();
  r_cp.row(5).setZero();  // yaw torque has no effect at all
  const Mat6 m_inv = generalised_inertia(p).inverse();
  std::mt19937 rng(3);
  std::normal_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 5000; ++k) {
    Vec6 f;
    for (int i = 0; i < 6; ++i) f(i) = u(rng);
    est.update(f, m_inv * r_cp * f);
  }
  EXPECT_GT(est.condition_number(), 1e3);
  EXPECT_THROW(est.rectification(100.0), std::runtime_error);
}

TEST(CouplingEstimator, RejectsBadConfiguration) {
  const PlatformConfig p;
  CouplingEstimatorConfig cfg;
  cfg.forgetting = 0.0;
  EXPECT_THROW(CouplingEstimator(p.mass_kg, p.inertia_kgm2, cfg), std::invalid_argument);
  cfg.forgetting = 1.01;
  EXPECT_THROW(CouplingEstimator(p.mass_kg, p.inertia_kgm2, cfg), std::invalid_argument);
  EXPECT_THROW(CouplingEstimator(-1.0, p.inertia_kgm2), std::invalid_argument);
  EXPECT_THROW(CouplingEstimator(p.mass_kg, -p.inertia_kgm2), std::invalid_argument);
}
