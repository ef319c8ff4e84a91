#include <memory>

#include "mvip/control/control_node.hpp"
#include "mvip/control/registration.hpp"

namespace mvip::control {

runtime::ComponentRegistration registration() {
  auto opts = std::make_shared<ControlLawConfig>();
  auto supervisor = std::make_shared<SupervisorWatchConfig>();
  return {"control",
          [opts, supervisor](CLI::App& app) {
            app.add_option("--supervisor-silence-ms", supervisor->silence_ms,
                           "no ModeState this long: the mode manager is lost, EMERGENCY_LOCKED")
                ->capture_default_str()->check(CLI::Range(1.0, 600000.0));
            app.add_option("--telemetry-rate-hz", opts->telemetry_rate_hz, "PlatformTelemetry rate")
                ->capture_default_str()->check(CLI::PositiveNumber);
            app.add_option("--max-rectification-condition", opts->max_rectification_condition,
                           "largest cond(R_rt) accepted from a calibration")
                ->capture_default_str()->check(CLI::Range(1.0, 1e6));
            app.add_option("--sweep-amplitude-m", opts->sweep.amplitude_m, "CALIBRATE sweep amplitude, translations")
                ->capture_default_str()->check(CLI::NonNegativeNumber);
            app.add_option("--sweep-amplitude-rad", opts->sweep.amplitude_rad, "CALIBRATE sweep amplitude, rotations")
                ->capture_default_str()->check(CLI::NonNegativeNumber);
            app.add_option("--calibration-accel", opts->excitation.accel_mps2,
                           "CALIBRATE wrench chirp amplitude, translations, as acceleration (m/s^2)")
                ->capture_default_str()->check(CLI::NonNegativeNumber);
            app.add_option("--calibration-angular-accel", opts->excitation.angular_accel_radps2,
                           "CALIBRATE wrench chirp amplitude, rotations, as angular acceleration (rad/s^2)")
                ->capture_default_str()->check(CLI::NonNegativeNumber);
            app.add_option_function<std::string>(
                   "--setpoint", [opts](const std::string& spec) {
                     const SetpointSpec before = opts->setpoint;  // whatever order the options came in
                     opts->setpoint = parse_setpoint_spec(spec);
                     opts->setpoint.start_s = before.start_s;
                     opts->setpoint.start_at_s = before.start_at_s;
                   },
                   "ISOLATE setpoint: centre, offset:<x>,<y>,<z>[,<rx>,<ry>,<rz>], step:<x>,<y>,<z>[,...] or "
                   "circle:<diameter m>:<period s>")
                ->check([](const std::string& spec) {
                  try {
                    parse_setpoint_spec(spec);
                    return std::string();
                  } catch (const std::invalid_argument& e) {
                    return std::string(e.what());
                  }
                });
            app.add_option("--setpoint-start-s", opts->setpoint.start_s, "the program starts this long after ISOLATE begins")
                ->capture_default_str()->check(CLI::NonNegativeNumber);
            app.add_option_function<double>(
                   "--setpoint-start-at-s", [opts](double t) { opts->setpoint.start_at_s = t; },
                   "the program starts at this platform time (frame / loop rate) instead, once in ISOLATE")
                ->check(CLI::NonNegativeNumber);
          },
          [opts, supervisor](const runtime::NodeContext& ctx) {
            return std::make_unique<ControlNode>(ctx, *opts, *supervisor);
          },
          {}};
}

}  // namespace mvip::control
