#include "mvip/core/actuator_model.hpp"

#include <gtest/gtest.h>

namespace mvip::core {
namespace {

TEST(ActuatorModel, EvaluatesEveryMonomialOfEq11) {
  const double y = 2e-3, z = -3e-3;
  const double basis[10] = {1, y, z, y * y, y * z, z * z, y * y * y, y * y * z, y * z * z, z * z * z};
  for (std::size_t k = 0; k < 10; ++k) {
    ActuatorModel m;
    m.g[k] = 1.0;
    EXPECT_DOUBLE_EQ(force_constant(m, y, z), basis[k]) << "coefficient " << k;
  }
}

TEST(ActuatorModel, ForceConstantsEvaluateEachCoilAtItsOwnPosition) {
  std::array<ActuatorModel, kCoils> models{};
  CoilYz yz;
  for (int m = 0; m < kCoils; ++m) {
    models[m].g[0] = 10.0 + m;  // distinct per coil
    models[m].g[1] = 100.0;
    yz[m] = Yz(1e-3 * m, 0.0);
  }
  const Vec8 q = force_constants(models, yz);
  for (int m = 0; m < kCoils; ++m) EXPECT_DOUBLE_EQ(q(m), 10.0 + m + 0.1 * m);
}

TEST(ActuatorModel, CalibratedFemModelIsMaximalAlongYAndMinimalAlongZAtTheCentre) {
  const double k = 12.312;
  const ActuatorModel m = calibrated_fem_model(k);
  const double centre = force_constant(m, 0, 0);
  EXPECT_DOUBLE_EQ(centre, 0.92 * k);
  EXPECT_LT(force_constant(m, 5e-3, 0), centre);
  EXPECT_GT(force_constant(m, 0, 5e-3), centre);
  // 12 % variation over +/-5 mm along each axis (section 3.1).
  EXPECT_NEAR(force_constant(m, 0, 5e-3) / centre - 1.0, 0.06, 1e-12);
  EXPECT_NEAR(1.0 - force_constant(m, 5e-3, 0) / centre, 0.06, 1e-12);
}

}  // namespace
}  // namespace mvip::core
