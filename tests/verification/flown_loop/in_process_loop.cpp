#include "in_process_loop.hpp"

#include <cmath>
#include <stdexcept>

namespace mvip::verification {
namespace {

plant::PlantSimulatorConfig plant_config(const std::string& excitation, std::uint64_t seed) {
  plant::PlantSimulatorConfig c;
  c.excitation = excitation;
  c.seed = seed;
  return c;
}

}  // namespace

InProcessLoop::InProcessLoop(const core::PlatformConfig& platform, const std::string& excitation, std::uint64_t seed)
    : plant_(platform, plant_config(excitation, seed)),
      sensing_(platform),
      control_(platform),
      allocation_(platform),
      frame_ns_(static_cast<std::uint64_t>(std::llround(1e9 / platform.control.loop_rate_hz))) {
  record_.rate_hz = platform.control.loop_rate_hz;
}

void InProcessLoop::set_mode(msg::Mode mode) {
  msg::ModeState s;
  s.seq = ++mode_seq_;
  s.mode = mode;
  s.coil_health_mask = 0xFF;
  plant_.set_mode(mode);
  control_.set_mode_state(s);
  allocation_.set_mode_state(s);
}

void InProcessLoop::step() {
  const msg::SensorFrame frame = plant_.next_frame();
  const std::uint64_t now = frame.seq * frame_ns_;
  msg::StateEstimate estimate;
  msg::WrenchCommand command;
  msg::CoilCurrents currents;
  if (!sensing_.update(frame, estimate)) throw std::runtime_error("InProcessLoop: sensing dropped a frame");
  const auto commanded = control_.step(estimate, now, command);
  if (commanded != control::StepOutcome::kCommanded && commanded != control::StepOutcome::kZeroLocked)
    throw std::runtime_error("InProcessLoop: control answered no WrenchCommand");
  const auto allocated = allocation_.allocate(command, now, currents);
  if (allocated != allocation::CommandOutcome::kAllocated && allocated != allocation::CommandOutcome::kZeroLocked)
    throw std::runtime_error(std::string("InProcessLoop: allocation answered no CoilCurrents: ") +
                             allocation_.last_rejection());
  plant_.apply(currents);
  FrameRecord r;
  r.frame = estimate.sensor_seq;
  for (int i = 0; i < 6; ++i) r.pose[i] = estimate.pose[i], r.wrench[i] = command.wrench[i];
  for (int i = 0; i < 3; ++i) r.floater_accel[i] = estimate.floater_accel[i], r.stator_accel[i] = estimate.stator_accel[i];
  for (int i = 0; i < 8; ++i) r.current[i] = currents.current[i];
  r.mode = static_cast<std::uint8_t>(command.mode);
  record_.frames.push_back(r);
}

void InProcessLoop::run_until(double t_s) {
  if (!std::isfinite(t_s)) throw std::invalid_argument("InProcessLoop::run_until: t_s is not finite");
  while (plant_.time_s() + 0.5 * plant_.period_s() < t_s) step();
}

}  // namespace mvip::verification
