#include "mvip/control/setpoint_program.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace mvip::control {
namespace {

double number(const std::string& text, const std::string& field, const std::string& spec) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc{} || end != text.data() + text.size() || !std::isfinite(v)) {
    throw std::invalid_argument("setpoint '" + spec + "': " + field + " '" + text + "' is not a finite number");
  }
  return v;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, sep);) out.push_back(part);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

}  // namespace

SetpointSpec parse_setpoint_spec(const std::string& spec) {
  SetpointSpec out;
  const auto fields = split(spec, ':');
  const std::string kind = fields.empty() ? "" : fields[0];
  if (kind == "centre" && fields.size() == 1) return out;
  if ((kind == "offset" || kind == "step") && fields.size() == 2) {
    const auto values = split(fields[1], ',');
    if (values.size() != 3 && values.size() != 6) {
      throw std::invalid_argument("setpoint '" + spec + "': " + kind + " needs 3 (x,y,z) or 6 values");
    }
    out.kind = kind == "step" ? SetpointSpec::Kind::kStep : SetpointSpec::Kind::kOffset;
    for (std::size_t i = 0; i < values.size(); ++i) out.offset(static_cast<int>(i)) = number(values[i], kind, spec);
    return out;
  }
  if (kind == "circle" && fields.size() == 3) {
    out.kind = SetpointSpec::Kind::kCircle;
    out.diameter_m = number(fields[1], "diameter", spec);
    out.period_s = number(fields[2], "period", spec);
    if (!(out.diameter_m > 0.0)) throw std::invalid_argument("setpoint '" + spec + "': diameter must be > 0");
    if (!(out.period_s > 0.0)) throw std::invalid_argument("setpoint '" + spec + "': period must be > 0");
    return out;
  }
  throw std::invalid_argument("setpoint '" + spec +
                              "': expected centre, offset:<x>,<y>,<z>[,<rx>,<ry>,<rz>], step:<x>,<y>,<z>[,<rx>,<ry>,<rz>] "
                              "or circle:<diameter m>:<period s>");
}

SetpointProgram::SetpointProgram(const SetpointSpec& spec) : spec_(spec) {
  if (!(spec.start_s >= 0.0) || !std::isfinite(spec.start_s)) throw std::invalid_argument("SetpointSpec: start_s must be >= 0");
  if (!(spec.ramp_s >= 0.0) || !std::isfinite(spec.ramp_s)) throw std::invalid_argument("SetpointSpec: ramp_s must be >= 0");
  if (!spec.offset.allFinite()) throw std::invalid_argument("SetpointSpec: offset is not finite");
  if (spec.start_at_s && !(std::isfinite(*spec.start_at_s) && *spec.start_at_s >= 0.0)) {
    throw std::invalid_argument("SetpointSpec: start_at_s must be >= 0");
  }
}

core::Pose SetpointProgram::at(msg::Mode mode, double t_s) {
  const bool isolating = mode == msg::Mode::kIsolate;
  if (isolating && !in_isolate_) enter_isolate(t_s);
  if (!isolating && in_isolate_) leave_isolate(t_s);
  const double start_s = spec_.start_at_s ? *spec_.start_at_s : enter_s_ + spec_.start_s;
  if (in_isolate_ && !started_ && t_s >= start_s) start(t_s);
  if (pending_circle_s_ && t_s >= *pending_circle_s_) {
    trajectory_.circle(spec_.diameter_m / 2.0, spec_.period_s, *pending_circle_s_);
    pending_circle_s_.reset();
  }
  return trajectory_.at(t_s);
}

void SetpointProgram::enter_isolate(double t_s) {
  in_isolate_ = true;
  started_ = false;
  enter_s_ = t_s;
}

// A circle starts on its own rim at +x: the setpoint first ramps there from
// the centre, then goes round the stroke's centre, never leaving the stroke.
void SetpointProgram::start(double t_s) {
  started_ = true;
  if (spec_.kind == SetpointSpec::Kind::kOffset) trajectory_.ramp(spec_.offset, t_s, spec_.ramp_s);
  if (spec_.kind == SetpointSpec::Kind::kStep) trajectory_.ramp(spec_.offset, t_s, 0.0);
  if (spec_.kind != SetpointSpec::Kind::kCircle) return;
  core::Vec6 rim = core::Vec6::Zero();
  rim(core::kX) = spec_.diameter_m / 2.0;
  trajectory_.ramp(rim, t_s, spec_.ramp_s);
  pending_circle_s_ = t_s + spec_.ramp_s;
}

void SetpointProgram::leave_isolate(double t_s) {
  in_isolate_ = false;
  pending_circle_s_.reset();
  if (!started_) return;
  started_ = false;
  const core::Vec6 now = trajectory_.at(t_s).as_vector();
  trajectory_.hold(core::Pose::from_vector(now));
  trajectory_.ramp(-now, t_s, spec_.ramp_s);
}

}  // namespace mvip::control
