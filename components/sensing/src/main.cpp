// mvip-sensing: SensorFrame -> StateEstimate (see docs/components/sensing.md).
#include <memory>

#include "mvip/runtime/component_main.hpp"
#include "mvip/sensing/sensing_node.hpp"

int main(int argc, char** argv) {
  mvip::sensing::SensingOptions opts;
  return mvip::runtime::component_main(
      argc, argv, "sensing",
      [&](CLI::App& app) {
        app.add_option("--velocity-cutoff-hz", opts.estimator.velocity_cutoff_hz, "velocity low-pass pole")
            ->capture_default_str()->check(CLI::PositiveNumber);
        app.add_option("--psd-margin-m", opts.estimator.psd_margin_m, "PSD range allowed beyond the stroke")
            ->capture_default_str()->check(CLI::NonNegativeNumber);
      },
      [&](const mvip::runtime::NodeContext& ctx) { return std::make_unique<mvip::sensing::SensingNode>(ctx, opts); });
}
