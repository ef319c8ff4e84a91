#include <memory>

#include "mvip/sensing/registration.hpp"
#include "mvip/sensing/sensing_node.hpp"

namespace mvip::sensing {

runtime::ComponentRegistration registration() {
  auto opts = std::make_shared<SensingOptions>();
  return {"sensing",
          [opts](CLI::App& app) {
            app.add_option("--velocity-cutoff-hz", opts->estimator.velocity_cutoff_hz, "velocity low-pass pole")
                ->capture_default_str()->check(CLI::PositiveNumber);
            app.add_option("--psd-margin-m", opts->estimator.psd_margin_m, "PSD range allowed beyond the stroke")
                ->capture_default_str()->check(CLI::NonNegativeNumber);
          },
          [opts](const runtime::NodeContext& ctx) { return std::make_unique<SensingNode>(ctx, *opts); },
          {}};
}

}  // namespace mvip::sensing
