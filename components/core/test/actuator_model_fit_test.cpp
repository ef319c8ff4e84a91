#include "mvip/core/actuator_model_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "mvip/core/actuator_model.hpp"

namespace mvip::core {
namespace {

const ActuatorModel kCubic{{11.3, 40.0, -25.0, -27000.0, 1500.0, 27000.0, 2.0e5, -3.0e5, 4.0e5, -1.0e5}};

double cubic(double y, double z) { return force_constant(kCubic, y, z); }

// The plant's true field for coil 3: calibrated FEM field with a y^4 term.
double true_field(double y, double z) {
  const double k = 12.312, s = 0.015 * std::sin(1.7 * 3);
  return force_constant(calibrated_fem_model(k), y, z) * (1 + s) - 0.92 * k * 2e7 * std::pow(y, 4);
}

TEST(ActuatorModelFit, RecoversAKnownCubicExactly) {
  const auto grid = synthetic_calibration_grid(2, cubic, SyntheticGridSpec{});
  ASSERT_EQ(grid.size(), 1000u);
  const PolynomialFit fit = fit_actuator_model(grid, 2, 3);
  const ActuatorModel m = to_actuator_model(fit);
  for (std::size_t k = 0; k < 10; ++k) {
    EXPECT_NEAR(m.g[k], kCubic.g[k], 1e-9 * std::abs(kCubic.g[k])) << "coefficient " << k;
  }
  EXPECT_NEAR(fit.r_squared, 1.0, 1e-12);
  EXPECT_LT(fit.rmse_npa, 1e-12);
}

TEST(ActuatorModelFit, RSquaredGrowsAndRmseFallsWithOrderOnNoisyData) {
  SyntheticGridSpec spec;
  spec.noise_sigma_n = 0.01;
  spec.seed = 7;
  const auto fits = fit_orders(synthetic_calibration_grid(3, true_field, spec), 3, 5);
  ASSERT_EQ(fits.size(), 5u);
  for (std::size_t n = 1; n < fits.size(); ++n) {
    EXPECT_GE(fits[n].r_squared, fits[n - 1].r_squared) << "order " << n + 1;
    EXPECT_LE(fits[n].rmse_npa, fits[n - 1].rmse_npa) << "order " << n + 1;
  }
  // Real structure (not just noise) is gained at order 2 (y^2, z^2) and 4 (y^4).
  EXPECT_GT(fits[1].r_squared - fits[0].r_squared, 0.5);
  EXPECT_GT(fits[3].r_squared - fits[2].r_squared, 1e-3);
  // Order 4 leaves only the noise.
  EXPECT_NEAR(fits[3].rmse_npa, spec.noise_sigma_n, 0.1 * spec.noise_sigma_n);
}

TEST(ActuatorModelFit, TooFewPointsForTheOrderIsRejected) {
  const std::vector<CalibrationPoint> few(5, CalibrationPoint{1, 0.0, 0.0, 1.0, 11.0});
  EXPECT_THROW(fit_actuator_model(few, 1, 2), std::invalid_argument);
  EXPECT_THROW(fit_actuator_model(few, 1, 0), std::invalid_argument);
}

TEST(ActuatorModelFit, HigherOrderFitCannotBecomeAnEq11Model) {
  const auto grid = synthetic_calibration_grid(1, cubic, SyntheticGridSpec{});
  EXPECT_THROW(to_actuator_model(fit_actuator_model(grid, 1, 4)), std::invalid_argument);
}

TEST(CalibrationGridCsv, RoundTripsThroughAFile) {
  SyntheticGridSpec spec;
  spec.noise_sigma_n = 0.02;
  spec.current_a = 0.5;
  const auto grid = synthetic_calibration_grid(6, true_field, spec);
  const std::string path = ::testing::TempDir() + "geom_grid.csv";
  std::ofstream(path) << to_calibration_csv(grid);
  const auto back = read_calibration_grid(path);
  std::remove(path.c_str());
  ASSERT_EQ(back.size(), grid.size());
  for (std::size_t i = 0; i < grid.size(); i += 97) {
    EXPECT_EQ(back[i].coil, 6);
    EXPECT_EQ(back[i].y_m, grid[i].y_m);
    EXPECT_EQ(back[i].current_a, 0.5);
    EXPECT_EQ(back[i].force_n, grid[i].force_n);
  }
}

std::string rejection(const std::string& csv) {
  try {
    parse_calibration_grid(csv, "grid.csv");
  } catch (const CalibrationError& e) {
    return e.what();
  }
  ADD_FAILURE() << "malformed grid accepted";
  return {};
}

const std::string kHeader = "coil,y_m,z_m,current_a,force_n\n";

TEST(CalibrationGridCsv, WrongHeaderIsRejectedAtLine1) {
  EXPECT_NE(rejection("coil,y,z,i,f\n1,0,0,1,11\n").find("grid.csv:1: header"), std::string::npos);
}

TEST(CalibrationGridCsv, MissingColumnNamesTheLine) {
  EXPECT_NE(rejection(kHeader + "1,0,0,1,11\n1,0.001,0,1\n").find("grid.csv:3: expected 5 columns"),
            std::string::npos);
}

TEST(CalibrationGridCsv, NonNumericFieldNamesLineAndColumn) {
  const auto msg = rejection(kHeader + "# comment\n1,0,abc,1,11\n");
  EXPECT_NE(msg.find("grid.csv:3:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("z_m"), std::string::npos) << msg;
}

TEST(CalibrationGridCsv, CoilOutOfRangeIsRejected) {
  EXPECT_NE(rejection(kHeader + "9,0,0,1,11\n").find("grid.csv:2: column coil"), std::string::npos);
}

TEST(CalibrationGridCsv, ZeroCurrentIsRejected) {
  EXPECT_NE(rejection(kHeader + "1,0,0,0,11\n").find("grid.csv:2: column current_a"), std::string::npos);
}

TEST(CalibrationGridCsv, EmptyFileIsRejected) { EXPECT_NE(rejection("").find("missing header"), std::string::npos); }

TEST(CalibrationGridCsv, MissingFileIsRejectedNamingThePath) {
  EXPECT_THROW(read_calibration_grid("/nonexistent/grid.csv"), CalibrationError);
}

}  // namespace
}  // namespace mvip::core
