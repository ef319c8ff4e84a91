#include <memory>

#include "mvip/calibration/calibration_node.hpp"
#include "mvip/calibration/registration.hpp"

namespace mvip::calibration {

runtime::ComponentRegistration registration() {
  auto config = std::make_shared<CalibrationConfig>();
  return {"calibration",
          [config](CLI::App& app) {
            app.add_option("--timeout-s", config->timeout_s, "abort a run not converged after this much estimate time")
                ->capture_default_str()->check(CLI::PositiveNumber);
            app.add_option("--min-updates", config->min_updates, "estimator updates before convergence is judged")
                ->capture_default_str()->check(CLI::PositiveNumber);
            app.add_option("--max-relative-change", config->max_relative_change, "convergence: R_cp change per window")
                ->capture_default_str()->check(CLI::PositiveNumber);
            app.add_option("--max-residual", config->max_normalised_residual, "convergence: normalised residual")
                ->capture_default_str()->check(CLI::PositiveNumber);
            app.add_option("--max-condition", config->max_condition, "largest cond(R_cp) accepted at the end")
                ->capture_default_str()->check(CLI::Range(1.0, 1e12));
            app.add_option("--max-translation-m", config->max_translation_m, "safe envelope: |[x y z]|")
                ->capture_default_str()->check(CLI::PositiveNumber);
            app.add_option("--max-angle-rad", config->max_angle_rad, "safe envelope: |[rx ry rz]|")
                ->capture_default_str()->check(CLI::PositiveNumber);
            app.add_option("--filter-cutoff-hz", config->filter_cutoff_hz, "low-pass of regressor and measurements")
                ->capture_default_str()->check(CLI::PositiveNumber);
          },
          [config](const runtime::NodeContext& ctx) { return std::make_unique<CalibrationNode>(ctx, *config); },
          {}};
}

}  // namespace mvip::calibration
