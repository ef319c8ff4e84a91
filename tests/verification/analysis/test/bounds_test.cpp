#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "mvip/verification/bounds.hpp"

namespace mvip::verification {
namespace {

const char* kGood = R"(# headline figures
bounds:
  x_slope_1_10_db_per_dec: {max: -35, note: "paper -40"}
  x_cutoff_hz:
    min: 0.3
    max: 1.5
)";

std::string error_of(const std::string& text) {
  try {
    Bounds::parse(text, "b.yaml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(Bounds, ParsesOneAndTwoSidedBounds) {
  const auto b = Bounds::parse(kGood, "b.yaml");
  ASSERT_EQ(b.all().size(), 3U);
  EXPECT_EQ(b.all()[0].note, "paper -40");
  EXPECT_TRUE(b.check("x_slope_1_10_db_per_dec", -41.0).pass);
  const auto fail = b.check("x_slope_1_10_db_per_dec", -30.0);
  EXPECT_FALSE(fail.pass);
  EXPECT_EQ(fail.text, "FAIL x_slope_1_10_db_per_dec = -30 (<= -35)");
  EXPECT_TRUE(b.check("x_cutoff_hz", 0.8).pass);
  EXPECT_FALSE(b.check("x_cutoff_hz", 0.2).pass);
  EXPECT_FALSE(b.check("x_cutoff_hz", 1.6).pass);
  EXPECT_EQ(b.check("x_cutoff_hz", 0.8).text, "PASS x_cutoff_hz = 0.8 (>= 0.3, <= 1.5)");
}

TEST(Bounds, NonFiniteValueFailsAndUnknownNameThrows) {
  const auto b = Bounds::parse(kGood, "b.yaml");
  EXPECT_FALSE(b.check("x_cutoff_hz", std::nan("")).pass);
  EXPECT_THROW(b.check("x_cutof_hz", 0.8), std::invalid_argument);
}

TEST(Bounds, BadKeyIsNamedWithItsLine) {
  const auto e = error_of("bounds:\n  a: {min: 1}\n  b: {maxx: 2}\n");
  EXPECT_NE(e.find("b.yaml line 3"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'maxx'"), std::string::npos) << e;
}

TEST(Bounds, OtherBadInputIsNamed) {
  EXPECT_NE(error_of("bounds:\n  a: {min: fast}\n").find("'a' min must be a finite number"), std::string::npos);
  EXPECT_NE(error_of("bounds:\n  a: {note: x}\n").find("neither min nor max"), std::string::npos);
  EXPECT_NE(error_of("bounds:\n  a: 3\n").find("must be a map"), std::string::npos);
  EXPECT_NE(error_of("limits:\n  a: {min: 1}\n").find("top-level map 'bounds:'"), std::string::npos);
  EXPECT_NE(error_of("bounds:\n  a: {min: 1}\nextra: 1\n").find("unknown top-level key 'extra'"), std::string::npos);
  EXPECT_NE(error_of("bounds: [\n").find("not YAML"), std::string::npos);
  EXPECT_THROW(Bounds::load("/nonexistent/bounds.yaml"), std::invalid_argument);
}

TEST(Bounds, LoadsAFile) {
  const auto path = std::filesystem::temp_directory_path() / "mvip-bounds-test.yaml";
  std::ofstream(path) << kGood;
  EXPECT_TRUE(Bounds::load(path).has("x_cutoff_hz"));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace mvip::verification
