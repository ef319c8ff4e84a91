#include "calibration_grid_tool.hpp"

#include <fmt/format.h>

#include <fstream>

#include "mvip/core/actuator_model_fit.hpp"
#include "mvip/core/true_force_field.hpp"
#include "value_list.hpp"

namespace mvip::analyze {

nlohmann::json write_true_field_grid(const GridArgs& args, const core::PlatformConfig& config) {
  if (!(args.noise_n >= 0.0)) throw UsageError("--noise: must be >= 0 N");
  const core::TrueForceField field(config);
  std::vector<core::CalibrationPoint> grid;
  for (int coil = 1; coil <= core::kCoils; ++coil) {
    core::SyntheticGridSpec spec;
    spec.noise_sigma_n = args.noise_n;
    spec.seed = static_cast<std::uint64_t>(coil);
    const auto points = core::synthetic_calibration_grid(
        coil, [&](double y, double z) { return field.force_per_ampere(coil - 1, y, z); }, spec);
    grid.insert(grid.end(), points.begin(), points.end());
  }
  std::ofstream f(args.out_file);
  if (!f) throw UsageError("--out: cannot write '" + args.out_file + "'");
  f << core::to_calibration_csv(grid);
  if (!f) throw UsageError("--out: writing '" + args.out_file + "' failed");
  return {{"file", args.out_file}, {"points", grid.size()}, {"noise_n", args.noise_n}};
}

std::string render_grid(const nlohmann::json& r) {
  return fmt::format("wrote {} calibration points (noise {} N) to {}\n", r["points"].get<std::size_t>(),
                     r["noise_n"].get<double>(), r["file"].get<std::string>());
}

}  // namespace mvip::analyze
