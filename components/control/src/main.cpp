// mvip-control: StateEstimate -> WrenchCommand (see docs/components/control.md).
#include <memory>

#include "mvip/control/control_node.hpp"
#include "mvip/runtime/component_main.hpp"

int main(int argc, char** argv) {
  mvip::control::ControlLawConfig opts;
  return mvip::runtime::component_main(
      argc, argv, "control",
      [&](CLI::App& app) {
        app.add_option("--telemetry-rate-hz", opts.telemetry_rate_hz, "PlatformTelemetry rate")
            ->capture_default_str()->check(CLI::PositiveNumber);
        app.add_option("--max-rectification-condition", opts.max_rectification_condition,
                       "largest cond(R_rt) accepted from a calibration")
            ->capture_default_str()->check(CLI::Range(1.0, 1e6));
        app.add_option("--sweep-amplitude-m", opts.sweep.amplitude_m, "CALIBRATE sweep amplitude, translations")
            ->capture_default_str()->check(CLI::NonNegativeNumber);
        app.add_option("--sweep-amplitude-rad", opts.sweep.amplitude_rad, "CALIBRATE sweep amplitude, rotations")
            ->capture_default_str()->check(CLI::NonNegativeNumber);
      },
      [&](const mvip::runtime::NodeContext& ctx) { return std::make_unique<mvip::control::ControlNode>(ctx, opts); });
}
