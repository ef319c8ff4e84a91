// WrenchCommand (+ the latest ModeState) -> CoilCurrents, the allocation
// component's logic (DDS-free).
//
// Per command: coil positions in their yokes at the command's pose (eq. 20),
// force constants Q_i there from the platform's actuator model (eq. 11), then
// CurrentAllocator (section 4.2) with the platform's current limit and the
// healthy coils of the latest ModeState. In LOCKED and EMERGENCY_LOCKED (said
// by the ModeState or by the command) every current is zero and no allocation
// is attempted (residual 0). Until the first ModeState the stage assumes
// LOCKED with all coils healthy: no current flows before the mode manager speaks.
//
// Sequence: a command whose seq is not above the last one is a repeat and is
// ignored; a drop by more than restart_window is taken as a restarted
// controller. A command with a non-finite wrench or pose, or a pose at which
// a healthy coil's Q_i is not positive, is rejected: nothing is output.
#pragma once

#include <cstdint>
#include <string>

#include "mvip/bus/messages.hpp"
#include "mvip/core/coil_geometry.hpp"
#include "mvip/core/current_allocator.hpp"
#include "mvip/core/platform_config.hpp"

namespace mvip::allocation {

struct AllocationStageConfig {
  std::uint64_t restart_window = 2000;           // seq drop (commands) taken as a controller restart
  std::uint64_t residual_sustain_ns = 50'000'000;  // infeasible this long -> DEGRADED
};

enum class CommandOutcome { kAllocated, kZeroLocked, kIgnored, kRejected };

struct AllocationCounters {
  std::uint64_t allocated = 0;
  std::uint64_t zero_locked = 0;
  std::uint64_t ignored = 0;   // repeated or older seq
  std::uint64_t rejected = 0;  // non-finite or impossible input
  std::uint64_t infeasible = 0;
  std::uint64_t restarts = 0;
};

struct HealthAssessment {
  msg::ComponentState state = msg::ComponentState::kStarting;
  std::string detail;
};

class AllocationStage {
 public:
  // Throws std::invalid_argument naming the parameter on bad arms or current limit.
  explicit AllocationStage(const core::PlatformConfig& platform, const AllocationStageConfig& config = {});

  // Latest mode and coil health from the mode manager.
  void set_mode_state(const msg::ModeState& state);

  // Hot path, no allocation. now_ns stamps the output and times the residual.
  // `out` is written only for kAllocated and kZeroLocked.
  CommandOutcome allocate(const msg::WrenchCommand& command, std::uint64_t now_ns, msg::CoilCurrents& out);

  // DEGRADED when the healthy coils cannot produce every wrench, or the
  // commanded wrench has not been produced for residual_sustain_ns, or the
  // last command was rejected. STARTING before the first command.
  HealthAssessment assess(std::uint64_t now_ns) const;

  const AllocationCounters& counters() const { return counters_; }
  msg::Mode mode() const { return mode_; }
  core::CoilMask healthy() const { return healthy_; }
  const core::CoilGeometry& geometry() const { return geometry_; }
  const char* last_rejection() const { return last_rejection_; }

 private:
  bool accept_seq(std::uint64_t seq);
  const char* check_inputs(const msg::WrenchCommand& command, const core::Vec8& q) const;
  void fill_trace(const msg::WrenchCommand& command, std::uint64_t now_ns, msg::CoilCurrents& out);

  core::CoilGeometry geometry_;
  std::array<core::ActuatorModel, core::kCoils> actuators_;
  core::CurrentAllocator allocator_;
  AllocationStageConfig config_;
  AllocationCounters counters_;
  msg::Mode mode_ = msg::Mode::kLocked;
  core::CoilMask healthy_ = core::all_coils_healthy();
  bool has_seq_ = false;
  std::uint64_t last_seq_ = 0;
  std::uint64_t out_seq_ = 0;
  bool infeasible_run_ = false;
  std::uint64_t infeasible_since_ns_ = 0;
  bool last_rejected_ = false;
  const char* last_rejection_ = "";  // static text: rejecting must not allocate either
};

}  // namespace mvip::allocation
