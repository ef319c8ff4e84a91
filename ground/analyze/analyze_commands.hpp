// The computations behind each mvip-analyze subcommand. Each returns its
// result as JSON (the --json output); the human tables are rendered from the
// same JSON, so the two outputs can never disagree.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "mvip/core/loop_analysis.hpp"
#include "mvip/core/platform_config.hpp"

namespace mvip::analyze {

struct AllocateArgs {
  std::vector<double> wrench;                      // 6
  std::optional<std::vector<double>> force_constants;  // 8, N/A
  std::vector<int> failed;                         // coil numbers 1..8
  std::optional<double> current_limit_a;
};
nlohmann::json allocate(const AllocateArgs& args, const core::PlatformConfig& config);
std::string render_allocate(const nlohmann::json& result);

struct PoseArgs {
  std::vector<double> psd;                         // 6, eq. 8 order
  std::optional<std::vector<double>> psd_arms;     // 3
};
nlohmann::json pose(const PoseArgs& args, const core::PlatformConfig& config);
std::string render_pose(const nlohmann::json& result);

nlohmann::json failures(const core::PlatformConfig& config);
std::string render_failures(const nlohmann::json& result);

// The loop as flown (core::flown_axis_plant): the plant's cable compensated
// by the linearisation from the measured pose and the estimated velocity,
// no output delay beyond the hold, the accelerometer on translations only.
struct LoopArgs {
  std::string axis = "x";
  std::vector<double> frequencies_hz{0.1, 0.3, 0.6, 1, 2, 3, 5, 10, 20, 50, 100};
  double velocity_cutoff_hz = core::kFlownVelocityCutoffHz;  // sensing's, as shipped
};
nlohmann::json loop(const LoopArgs& args, const core::PlatformConfig& config);
std::string render_loop(const nlohmann::json& result);

struct FitArgs {
  std::string grid_file;
  int coil = 1;
  int max_order = 5;
};
nlohmann::json fit(const FitArgs& args);
std::string render_fit(const nlohmann::json& result);

}  // namespace mvip::analyze
