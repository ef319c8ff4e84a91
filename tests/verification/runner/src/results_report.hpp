// docs/results.md from a campaign's result: provenance, the headline bounds,
// every scenario's section (figure beside the paper's value, met or not),
// the runs with their wall times, and how to reproduce it. Built with the
// analysis library's ReportBuilder; every number comes from the result.
#pragma once

#include <string>
#include <vector>

#include "campaign.hpp"
#include "mvip/verification/bounds.hpp"
#include "mvip/verification/report.hpp"

namespace mvip::verification {

struct BoundVerdict {
  std::vector<std::string> lines;  // one PASS/FAIL line per bound
  bool all_pass = true;
};

// Every headline that has a bound is checked; a headline without one is listed as such.
BoundVerdict check_headlines(const Bounds& bounds, const std::vector<Headline>& headlines);

struct ReportContext {
  Provenance provenance;
  std::string subset;           // full | ci
  std::string bounds_file;      // relative to the repo (portable_path)
  core::PlatformConfig platform;  // the nominal platform: the plant's and the flight software's parameters
};

// What the plant's true field makes of a force the flight software commands
// at the centre, per axis x y z, minus 1 (+0.013 = 1.3 % too strong): the
// model error CALIBRATE's rectification corrects.
core::Vec3 force_scale_error(const core::PlatformConfig& platform);

ReportBuilder results_report(const CampaignResult& result, const BoundVerdict& verdict, const ReportContext& ctx);

}  // namespace mvip::verification
