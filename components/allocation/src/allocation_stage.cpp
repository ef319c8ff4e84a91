#include "mvip/allocation/allocation_stage.hpp"

#include <cmath>

#include "mvip/core/actuation_matrix.hpp"
#include "mvip/core/actuator_model.hpp"

namespace mvip::allocation {
namespace {

bool locked(msg::Mode m) { return m == msg::Mode::kLocked || m == msg::Mode::kEmergencyLocked; }

std::string coil_list(const core::CoilMask& mask) {
  std::string out;
  for (int i = 0; i < core::kCoils; ++i) {
    if (mask.test(static_cast<std::size_t>(i))) out += (out.empty() ? "" : ",") + std::to_string(i + 1);
  }
  return out.empty() ? "none" : out;
}

}  // namespace

AllocationStage::AllocationStage(const core::PlatformConfig& p, const AllocationStageConfig& config)
    : geometry_(p.l1_m, p.l2_m),
      actuators_(p.actuators),
      allocator_(core::actuation_matrix(p.l1_m, p.l2_m), p.limits.current_limit_a),
      config_(config) {}

void AllocationStage::set_mode_state(const msg::ModeState& state) {
  mode_ = state.mode;
  healthy_ = core::CoilMask(state.coil_health_mask);
}

bool AllocationStage::accept_seq(std::uint64_t seq) {
  if (has_seq_ && seq <= last_seq_) {
    if (last_seq_ - seq <= config_.restart_window) {
      ++counters_.ignored;
      return false;
    }
    ++counters_.restarts;
  }
  has_seq_ = true;
  last_seq_ = seq;
  return true;
}

// Null when the command can be allocated, else why not.
const char* AllocationStage::check_inputs(const msg::WrenchCommand& c, const core::Vec8& q) const {
  if (!c.wrench.allFinite()) return "wrench not finite";
  if (!c.pose.allFinite()) return "pose not finite";
  for (int i = 0; i < core::kCoils; ++i) {
    if (healthy_.test(static_cast<std::size_t>(i)) && !(q(i) > 0.0 && std::isfinite(q(i)))) {
      return "pose outside the actuator model (a healthy coil's force constant is not positive)";
    }
  }
  return nullptr;
}

void AllocationStage::fill_trace(const msg::WrenchCommand& c, std::uint64_t now_ns, msg::CoilCurrents& out) {
  out.seq = ++out_seq_;
  out.stamp_ns = now_ns;
  out.healthy_mask = static_cast<std::uint8_t>(healthy_.to_ulong());
  out.wrench_seq = c.seq;
  out.sensor_seq = c.sensor_seq;
  out.sensor_stamp_ns = c.sensor_stamp_ns;
}

CommandOutcome AllocationStage::allocate(const msg::WrenchCommand& c, std::uint64_t now_ns, msg::CoilCurrents& out) {
  if (!accept_seq(c.seq)) return CommandOutcome::kIgnored;
  if (locked(mode_) || locked(c.mode)) {
    fill_trace(c, now_ns, out);
    out.current.setZero();
    out.saturated_mask = 0;
    out.residual.setZero();
    infeasible_run_ = false;
    last_rejected_ = false;
    ++counters_.zero_locked;
    return CommandOutcome::kZeroLocked;
  }
  core::Vec8 q = core::Vec8::Zero();
  if (c.pose.allFinite()) q = core::force_constants(actuators_, geometry_.coil_positions_in_yokes(core::Pose::from_vector(c.pose)));
  if (const char* why = check_inputs(c, q)) {
    last_rejected_ = true;
    last_rejection_ = why;
    ++counters_.rejected;
    return CommandOutcome::kRejected;
  }
  const core::AllocationResult r = allocator_.allocate(c.wrench, q, healthy_);
  fill_trace(c, now_ns, out);
  out.current = r.currents;
  out.saturated_mask = static_cast<std::uint8_t>(r.saturated.to_ulong());
  out.residual = r.residual;
  if (!r.feasible && !infeasible_run_) infeasible_since_ns_ = now_ns;
  infeasible_run_ = !r.feasible;
  if (!r.feasible) ++counters_.infeasible;
  last_rejected_ = false;
  ++counters_.allocated;
  return CommandOutcome::kAllocated;
}

HealthAssessment AllocationStage::assess(std::uint64_t now_ns) const {
  using S = msg::ComponentState;
  if (!allocator_.controllable(healthy_)) {
    return {S::kDegraded, "healthy coils {" + coil_list(healthy_) + "} cannot produce every wrench"};
  }
  if (last_rejected_) return {S::kDegraded, std::string("last wrench command rejected: ") + last_rejection_};
  if (infeasible_run_ && now_ns >= infeasible_since_ns_ && now_ns - infeasible_since_ns_ >= config_.residual_sustain_ns) {
    return {S::kDegraded, "commanded wrench out of reach (residual non-zero) for longer than residual_sustain_ns"};
  }
  if (counters_.allocated + counters_.zero_locked == 0) return {S::kStarting, "waiting for mvip/wrench_command"};
  return {S::kNominal, {}};
}

}  // namespace mvip::allocation
