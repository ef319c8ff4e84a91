// `mvip-analyze grid`: what the paper's static calibration bench would
// measure on this platform, simulated from the plant's true force field, so
// that `mvip-analyze fit` can be tried without hardware.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "mvip/core/platform_config.hpp"

namespace mvip::analyze {

struct GridArgs {
  std::string out_file;
  double noise_n = 0.02;
};
nlohmann::json write_true_field_grid(const GridArgs& args, const core::PlatformConfig& config);
std::string render_grid(const nlohmann::json& result);

}  // namespace mvip::analyze
