#include "mvip/core/sensor_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

using namespace mvip::core;

namespace {

PlatformConfig quiet_config() {
  PlatformConfig c;
  c.sensors.psd_noise_m = 0.0;
  c.sensors.accel_noise_mps2 = 0.0;
  c.sensors.accel_bias_drift_mps2_per_sqrt_s = 0.0;
  return c;
}

PlantState at_pose(const Pose& p, double t = 0.0) {
  PlantState s;
  s.relative = p;
  s.time_s = t;
  return s;
}

// Eq. 8 maps [dx dy dphi dz dpsi dtheta] to [p1y p2y p3y p1z p2z p3z].
Vec6 eq8(const PlatformConfig& c, const Pose& p) {
  const double d1 = c.psd_arms_m[0], d2 = c.psd_arms_m[1], d3 = c.psd_arms_m[2];
  Mat6 m;
  m << 1, 0, -d1, 0, 0, 0,  //
      0, 1, -d2, 0, 0, 0,   //
      -1, 0, -d3, 0, 0, 0,  //
      0, 0, 0, 1, d1, 0,    //
      0, 0, 0, 1, 0, d2,    //
      0, 0, 0, 1, -d3, 0;
  Vec6 q;
  q << p.position.x(), p.position.y(), p.angles.z(), p.position.z(), p.angles.x(), p.angles.y();
  return m * q;
}

double stddev_of_channel(SensorModel& m, const PlantState& s, int ch, int n) {
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const SensorSample x = m.sample(s);
    const double v = ch < 6 ? x.psd[ch] : (ch < 9 ? x.floater_accel[ch - 6] : x.stator_accel[ch - 9]);
    sum += v;
    sum_sq += v * v;
  }
  const double mean = sum / n;
  return std::sqrt(sum_sq / n - mean * mean);
}

}  // namespace

TEST(SensorModel, PsdGeometryLinearisesToEq8) {
  PlatformConfig c;
  c.psd_arms_m = {0.10, 0.12, 0.09};
  const SensorModel m(c, 1);
  const Pose p{Vec3(1e-4, -2e-4, 0.5e-4), Vec3(1e-4, -0.7e-4, 1.3e-4)};
  EXPECT_LT((m.ideal_psd(p) - eq8(c, p)).cwiseAbs().maxCoeff(), 5e-9);
}

TEST(SensorModel, PsdGeometryIsExactAtLargeAngles) {
  const PlatformConfig c;
  const SensorModel m(c, 1);
  const Pose yaw{Vec3::Zero(), Vec3(0, 0, 0.1)};
  EXPECT_NEAR(m.ideal_psd(yaw)[0], -0.1 * std::sin(0.1), 1e-15);  // eq. 8 says -0.1 * 0.1
  EXPECT_GT(std::abs(m.ideal_psd(yaw)[0] - eq8(c, yaw)[0]), 1e-5);
}

TEST(SensorModel, PsdQuantisationStepIsExactlyTheResolution) {
  SensorModel m(quiet_config(), 1);
  EXPECT_EQ(m.psd_step_m(), 100e-9);
  std::set<long long> codes;
  double previous = 0.0;
  for (int k = 0; k <= 2000; ++k) {  // 0 .. 2 um in 1 nm steps
    const double v = m.sample(at_pose(Pose{Vec3(k * 1e-9, 0, 0), Vec3::Zero()})).psd[0];
    const double code = v / 100e-9;
    EXPECT_NEAR(code, std::round(code), 1e-9);
    EXPECT_NEAR(v, k * 1e-9, 50e-9 + 1e-15);
    const double jump = v - previous;
    EXPECT_TRUE(std::abs(jump) < 1e-15 || std::abs(jump - 100e-9) < 1e-15) << jump;
    previous = v;
    codes.insert(std::llround(code));
  }
  EXPECT_EQ(codes.size(), 21u);
}

TEST(SensorModel, AccelerometerStepIsTheEighteenBitLsbAndSaturates) {
  PlatformConfig c = quiet_config();
  SensorModel m(c, 1);
  const double lsb = 2.0 * c.sensors.accel_range_mps2 / 262144.0;
  EXPECT_EQ(m.accel_step_mps2(), lsb);
  PlantState s;
  s.com_acceleration_mps2 = Vec3(3.3 * lsb, 100.0, -100.0);
  const SensorSample x = m.sample(s);
  EXPECT_NEAR(x.floater_accel.x(), 3.0 * lsb, 1e-15);
  EXPECT_LE(x.floater_accel.y(), c.sensors.accel_range_mps2);
  EXPECT_GE(x.floater_accel.z(), -c.sensors.accel_range_mps2);
  EXPECT_GT(x.floater_accel.y(), c.sensors.accel_range_mps2 - 2 * lsb);
}

TEST(SensorModel, NoiseStandardDeviationMatchesTheConfig) {
  PlatformConfig c = quiet_config();
  c.sensors.psd_noise_m = 1e-6;
  c.sensors.accel_noise_mps2 = 2e-3;
  SensorModel m(c, 7);
  const PlantState s = at_pose(Pose{});
  const double q_psd = m.psd_step_m(), q_acc = m.accel_step_mps2();
  // Quantisation adds q^2/12 of variance to the white noise.
  EXPECT_NEAR(stddev_of_channel(m, s, 1, 20000), std::sqrt(1e-12 + q_psd * q_psd / 12), 0.03e-6);
  EXPECT_NEAR(stddev_of_channel(m, s, 7, 20000), std::sqrt(4e-6 + q_acc * q_acc / 12), 0.06e-3);
}

TEST(SensorModel, BiasRandomWalkGrowsWithTheSquareRootOfTime) {
  PlatformConfig c = quiet_config();
  c.sensors.accel_bias_drift_mps2_per_sqrt_s = 1e-3;
  double sum_sq = 0.0;
  const int seeds = 200;
  for (int seed = 0; seed < seeds; ++seed) {
    SensorModel m(c, seed);
    for (int k = 0; k <= 400; ++k) m.sample(at_pose(Pose{}, k * 0.0025));  // 1 s
    sum_sq += m.floater_bias().squaredNorm() + m.stator_bias().squaredNorm();
  }
  EXPECT_NEAR(sum_sq / (6.0 * seeds), 1e-6, 0.15e-6);  // variance = drift^2 * t
}

TEST(SensorModel, AccelerometersReadProperAcceleration) {
  PlatformConfig c = quiet_config();
  c.gravity_on = true;
  SensorModel m(c, 1);
  PlantState resting;  // held by the stator: zero coordinate acceleration
  SensorSample x = m.sample(resting);
  EXPECT_NEAR(x.floater_accel.z(), 9.81, m.accel_step_mps2());
  EXPECT_NEAR(x.stator_accel.z(), 9.81, m.accel_step_mps2());
  PlantState falling;
  falling.com_acceleration_mps2 = Vec3(0, 0, -9.81);
  x = m.sample(falling);
  EXPECT_NEAR(x.floater_accel.z(), 0.0, m.accel_step_mps2());
}

TEST(SensorModel, FrozenChannelHoldsItsLastValue) {
  SensorModel m(quiet_config(), 1);
  const double first = m.sample(at_pose(Pose{Vec3(1e-3, 0, 0), Vec3::Zero()})).psd[0];
  m.set_channel_fault(0, SensorChannelFault::frozen());
  const SensorSample x = m.sample(at_pose(Pose{Vec3(2e-3, 1e-3, 0), Vec3::Zero()}));
  EXPECT_EQ(x.psd[0], first);
  EXPECT_NEAR(x.psd[1], 1e-3, 1e-9);  // the others still follow the pose
  m.set_channel_fault(0, SensorChannelFault::none());
  EXPECT_NEAR(m.sample(at_pose(Pose{Vec3(2e-3, 0, 0), Vec3::Zero()})).psd[0], 2e-3, 1e-9);
}

TEST(SensorModel, ExtraNoiseHitsOnlyTheFaultyChannelAndIsDeterministic) {
  const PlatformConfig c;  // default noise
  SensorModel healthy(c, 11), faulty(c, 11), again(c, 11);
  faulty.set_channel_fault(3, SensorChannelFault::extra_noise(5e-6));
  again.set_channel_fault(3, SensorChannelFault::extra_noise(5e-6));
  const PlantState s = at_pose(Pose{});
  for (int i = 0; i < 50; ++i) {
    const SensorSample h = healthy.sample(s), f = faulty.sample(s), a = again.sample(s);
    EXPECT_EQ(f.psd, a.psd);
    EXPECT_EQ(f.floater_accel, a.floater_accel);
    for (int ch = 0; ch < 6; ++ch) {
      if (ch != 3) {
        EXPECT_EQ(h.psd[ch], f.psd[ch]);
      }
    }
    EXPECT_EQ(h.stator_accel, f.stator_accel);
  }
  EXPECT_GT(stddev_of_channel(faulty, s, 3, 2000), 4e-6);
}

TEST(SensorModel, BadFaultOrConfigIsRejected) {
  SensorModel m{PlatformConfig{}, 1};
  EXPECT_THROW(m.set_channel_fault(12, SensorChannelFault::frozen()), std::invalid_argument);
  EXPECT_THROW(m.set_channel_fault(0, SensorChannelFault::extra_noise(-1.0)), std::invalid_argument);
  PlatformConfig bad;
  bad.sensors.psd_resolution_m = 0.0;
  try {
    SensorModel b(bad, 1);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("psd_resolution_m"), std::string::npos);
  }
}
