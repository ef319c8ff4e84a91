#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

#include "mvip/verification/plots.hpp"

namespace mvip::verification {
namespace {

namespace fs = std::filesystem;

class Plots : public ::testing::Test {
 protected:
  void SetUp() override {
    if (find_gnuplot().empty()) GTEST_SKIP() << "gnuplot is not on PATH (Debian package gnuplot-nox)";
    dir_ = fs::temp_directory_path() / ("mvip-plots-test-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  static bool is_png(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    char magic[8] = {};
    in.read(magic, 8);
    return in && std::string(magic, 8) == std::string("\x89PNG\r\n\x1a\n", 8);
  }
  fs::path dir_;
};

TEST_F(Plots, BodeWritesAPngWithItsDataAndScript) {
  const std::vector<TonePoint> tones{{0.5, 1.2, 0, 1}, {1.0, 0.7, 0, 1}, {10.0, 0.007, 0, 1}};
  const fs::path png = dir_ / "sub" / "bode_x.png";
  plot_bode(png, "x: it's a test", {{"tones x", tones}, {"sweep x", tones}});
  EXPECT_TRUE(is_png(png));
  EXPECT_TRUE(fs::exists(dir_ / "sub" / "bode_x.dat"));
  EXPECT_TRUE(fs::exists(dir_ / "sub" / "bode_x.gp"));
  EXPECT_FALSE(fs::exists(dir_ / "sub" / "bode_x.log"));
}

TEST_F(Plots, TimeSeriesAndXyWritePngs) {
  const Series s{"x_um", {0.0, 0.1, 0.2, 0.3}, {1.0, 2.0, NAN, 1.0}};
  plot_time_series(dir_ / "t.png", "time", "um", {s});
  plot_xy(dir_ / "xy.png", "circle", "x (mm)", "y (mm)", {s});
  EXPECT_TRUE(is_png(dir_ / "t.png"));
  EXPECT_TRUE(is_png(dir_ / "xy.png"));
}

TEST_F(Plots, RefusesBadSeriesNamingIt) {
  EXPECT_THROW(plot_time_series(dir_ / "a.png", "t", "y", {}), std::invalid_argument);
  try {
    plot_time_series(dir_ / "a.png", "t", "y", {{"short", {1.0, 2.0}, {1.0}}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("short"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "a.png"));
}

TEST(PlotsWithoutGnuplot, MissingGnuplotIsAClearError) {
  const char* old = std::getenv("PATH");
  const std::string saved = old != nullptr ? old : "";
  ::setenv("PATH", "/nonexistent", 1);
  try {
    plot_time_series(fs::temp_directory_path() / "never.png", "t", "y", {{"a", {1.0}, {1.0}}});
    ::setenv("PATH", saved.c_str(), 1);
    FAIL();
  } catch (const std::runtime_error& e) {
    ::setenv("PATH", saved.c_str(), 1);
    EXPECT_NE(std::string(e.what()).find("gnuplot not found on PATH"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mvip::verification
