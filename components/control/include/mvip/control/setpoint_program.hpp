// The position setpoint of the floating modes. Position control holds the
// centre in LEVITATE and CALIBRATE (the sweep is added on top); in ISOLATE
// the program runs: hold the centre, go to an offset, or follow the paper's
// x-y circle (section 5, Fig. 13: 6 mm diameter). It starts start_s after
// the mode enters ISOLATE — after health has judged the floater settled at
// the centre, which is ISOLATE's goal — and on leaving ISOLATE the setpoint
// ramps back to the centre, so no mode change ever steps it. A step
// (step:<x>,<y>,<z>) is the one exception: it jumps to the offset when the
// program starts, for measuring the step response (Fig. 11a). With
// start_at_s the program starts at that platform time instead (frame =
// start_at_s * loop rate), if ISOLATE has begun by then, so a test knows the
// reference of every frame in advance.
#pragma once

#include <optional>
#include <string>

#include "mvip/bus/messages.hpp"
#include "mvip/core/platform_controller.hpp"

namespace mvip::control {

struct SetpointSpec {
  enum class Kind { kCentre, kOffset, kCircle, kStep };
  Kind kind = Kind::kCentre;
  core::Vec6 offset = core::Vec6::Zero();  // kOffset, kStep: [x y z rx ry rz], m and rad
  double diameter_m = 0.0;                 // kCircle, centred on the stroke's centre
  double period_s = 0.0;                   // kCircle
  double start_s = 2.0;                    // after entering ISOLATE
  std::optional<double> start_at_s;        // else: at this platform time (s), once in ISOLATE
  double ramp_s = 1.0;                     // to the offset, to the circle's start, back to the centre
};

// "centre" | "offset:<x>,<y>,<z>[,<rx>,<ry>,<rz>]" | "step:<x>,<y>,<z>[,<rx>,<ry>,<rz>]"
// | "circle:<diameter m>:<period s>".
// Throws std::invalid_argument naming the bad field.
SetpointSpec parse_setpoint_spec(const std::string& spec);

class SetpointProgram {
 public:
  // Throws std::invalid_argument on non-finite values, a negative start or ramp.
  explicit SetpointProgram(const SetpointSpec& spec = {});
  // The setpoint at t_s (estimate time) while the platform is in `mode`.
  core::Pose at(msg::Mode mode, double t_s);
  bool running() const { return started_; }

 private:
  void enter_isolate(double t_s);
  void start(double t_s);
  void leave_isolate(double t_s);

  SetpointSpec spec_;
  core::TrajectoryGenerator trajectory_;
  bool in_isolate_ = false;
  bool started_ = false;
  double enter_s_ = 0.0;
  std::optional<double> pending_circle_s_;  // the circle begins once the ramp to its rim ends
};

}  // namespace mvip::control
