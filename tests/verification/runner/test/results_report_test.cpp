// The generator's fixed text says what the plant is, from the platform file
// and the code, and names no figure of a past run.
#include <gtest/gtest.h>

#include "mvip/core/platform_config_loader.hpp"
#include "results_report.hpp"

namespace mvip::verification {
namespace {

std::string report_for(const core::PlatformConfig& platform) {
  const ReportContext ctx{describe_run("mvip-verify --subset ci", "0123456789ab"), "ci", "tests/verification/bounds.yaml",
                          platform};
  return results_report(CampaignResult{}, BoundVerdict{}, ctx).markdown();
}

TEST(ResultsReport, DifferencesDescribeThePlantFromThePlatform) {
  const auto platform = core::load_platform_config(MVIP_DEFAULT_PLATFORM_FILE);
  const std::string md = report_for(platform);
  EXPECT_NE(md.find("+1.3 % along x, -1.2 % along y"), std::string::npos) << md;
  EXPECT_NE(md.find("(20 N/m, 0.5 N s/m along x)"), std::string::npos) << md;
  EXPECT_NE(md.find("carries the measured 0.92 force scale"), std::string::npos) << md;
  // What no longer describes the plant, and figures of past runs.
  for (const char* stale : {"8 % force", "no cable stiffness", "air damping", "1.17 Hz", "1.08 Hz", "1.2 mm", "0.27-0.30"})
    EXPECT_EQ(md.find(stale), std::string::npos) << stale;
  core::PlatformConfig stiffer = platform;
  stiffer.cable.stiffness(core::kX) = 35.0;
  EXPECT_NE(report_for(stiffer).find("(35 N/m, 0.5 N s/m along x)"), std::string::npos);
}

TEST(ResultsReport, NamesTheBoundsFileAsGiven) {
  const std::string md = report_for(core::load_platform_config(MVIP_DEFAULT_PLATFORM_FILE));
  EXPECT_NE(md.find("Regression bounds (tests/verification/bounds.yaml)"), std::string::npos) << md;
}

}  // namespace
}  // namespace mvip::verification
