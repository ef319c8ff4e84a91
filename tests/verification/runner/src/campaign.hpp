// The campaign: the scenarios of a subset, the runs they need (each once, in
// the order first named, each on its own DDS domain), every run observed by
// the scenarios that listed it and then dropped, and the sections and
// headline figures that result, with the wall time of every run.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "scenario.hpp"

namespace mvip::verification {

struct CampaignOptions {
  Subset subset = Subset::kFull;
  std::string figure_dir;     // PNGs
  std::string work_dir;       // scratch: generated platform files, per-run logs
  std::string dds = "fast";
  std::uint32_t domain_base = 60;
  std::uint32_t domain_count = 20;  // domains domain_base .. +count-1, used in turn
  std::string tap_dds = "cyclone";  // the runner's own participant (RunEnvironment)
};

struct RunTiming {
  std::string run, pacing, status;
  double wall_s = 0.0, platform_s = 0.0;
  std::size_t frames = 0, missing_wrench = 0, missing_currents = 0;
};

struct CampaignResult {
  std::vector<Section> sections;
  std::vector<Headline> headlines;
  std::vector<RunTiming> timings;
  double wall_s = 0.0;
};

// The scenarios of a subset (full: items 1-8; ci: x tones, noise, contour, worst case).
std::vector<std::unique_ptr<Scenario>> scenarios_for(Subset subset);

class Campaign {
 public:
  using Progress = std::function<void(const std::string&)>;
  Campaign(CampaignOptions options, core::PlatformConfig platform);
  CampaignResult run(std::vector<std::unique_ptr<Scenario>> scenarios, const Progress& progress);

  // Writes the platform file of the CoM-shifted payload (truth only) and returns its path.
  static std::string write_com_platform(const core::PlatformConfig& nominal, const core::Vec3& offset,
                                        const std::string& dir);

 private:
  CampaignOptions options_;
  core::PlatformConfig platform_;
};

}  // namespace mvip::verification
