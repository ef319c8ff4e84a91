// FDIR: turns what health hears on the bus into the decisions the mode
// manager acts on (docs/operations.md, "FDIR rules"). Fed by on_*() calls
// with arrival times, evaluated by assess(); no clock, no thread, no DDS.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "mvip/bus/messages.hpp"
#include "mvip/core/platform_config.hpp"

namespace mvip::health {

struct FaultMonitorConfig {
  // Components whose loss orders an emergency lock (instance names of HealthStatus).
  std::vector<std::string> flight_components{"sensing", "control", "allocation"};
  // Components whose HealthStatus.coil_health_mask reports coil failures
  // (the plant in simulation, the coil drivers on hardware).
  std::vector<std::string> coil_reporters{"plant", "coil_drivers"};
  std::uint64_t heartbeat_timeout_ns = 3'000'000'000ULL;  // 3 periods of the 1 Hz report
  // Silence of a 100 Hz monitor stream (mvip/monitor/*): the 2 kHz rule's
  // 50 ms plus one monitor period, because the last monitor sample can be up
  // to 10 ms older than the loop's last output. So no loop stall trips it that
  // the 2 kHz rule passed, and 5 lost best-effort samples in a row pass.
  std::uint64_t loop_silence_ns = 60'000'000ULL;
  // Loop components whose HealthStatus.loop is judged for deadline misses.
  std::vector<std::string> loop_components{"sensing", "control", "allocation"};
  // A loop is late when more than this fraction of its last complete second's
  // cycles missed their deadline (1 % = 20 of 2000 at 2 kHz) ...
  double miss_rate_threshold = 0.01;
  // ... judged only on seconds with at least this many cycles (a loop that
  // barely ran says little) and no older than loop_stats_max_age_ns at the
  // component's report (a stopped loop's last second is not news).
  std::uint32_t miss_rate_min_cycles = 100;
  std::uint64_t loop_stats_max_age_ns = 2'500'000'000ULL;
  double stroke_fraction = 0.8;                           // of LimitsConfig stroke / rotation limit
  double residual_force_n = 0.5;                          // allocator residual that counts as "not achieved"
  double residual_torque_nm = 0.05;
  std::uint64_t saturation_persist_ns = 500'000'000ULL;   // far longer than any commanded transient
};

struct FdirAssessment {
  std::uint8_t coil_health_mask = 0xFF;  // bit i-1: coil i usable
  bool controllable = true;              // healthy coils span all six wrenches
  std::vector<std::string> lost;         // "control: no heartbeat for 3.2 s"
  bool near_stroke_limit = false;
  std::optional<std::string> emergency_lock_reason;  // set while any lock-worthy condition holds
  // Empty while every monitor stream was heard within loop_silence_ns, in any
  // mode; else which is silent. LEVITATE needs a running loop to lift off.
  std::string loop_idle_reason;
  // Loops over miss_rate_threshold: "control: 3.1 % deadline misses (62 of
  // 2000) in the last second". Health reports DEGRADED while any is.
  std::vector<std::string> late_loops;
  std::vector<msg::Event> events;        // rising edges: 200 coil, 300 lost, 310 late loop, 500 near stroke
};

class FaultMonitor {
 public:
  // Components never heard count as lost once heartbeat_timeout has passed since start_ns.
  // Throws std::invalid_argument naming a bad config field.
  FaultMonitor(const core::PlatformConfig& platform, FaultMonitorConfig config = {}, std::uint64_t start_ns = 0);

  void on_health(const msg::HealthStatus& status, std::uint64_t received_ns);
  // A HealthStatus instance lost its writer (liveliness lease expired); cleared by its next report.
  void on_liveliness_lost(const std::string& component, std::uint64_t now_ns);
  // The 100 Hz monitor streams (bus::topics::k*Monitor), not the 2 kHz loop topics.
  void on_state_estimate(const msg::StateEstimate& estimate, std::uint64_t received_ns);
  void on_wrench_command(const msg::WrenchCommand& wrench, std::uint64_t received_ns);
  void on_coil_currents(const msg::CoilCurrents& currents, std::uint64_t received_ns);

  // `mode` is the mode manager's current mode: loop silence counts only while floating.
  FdirAssessment assess(msg::Mode mode, std::uint64_t now_ns);

  // Operator action: forget the latched saturation evidence against coils.
  void clear_coil_evidence();

 private:
  struct Component {
    msg::HealthStatus status;
    std::uint64_t received_ns = 0;
    bool liveliness_lost = false;
  };
  struct Stream {
    const char* name;
    const char* writer;
    std::optional<std::uint64_t> received_ns;
  };

  std::uint8_t reported_coil_mask() const;
  void track_saturation(const msg::CoilCurrents& currents, std::uint64_t received_ns);
  std::vector<std::string> find_lost(msg::Mode mode, std::uint64_t now_ns);
  std::string idle_streams(std::uint64_t now_ns) const;
  std::vector<std::string> find_late_loops() const;
  bool near_stroke() const;
  void emit(FdirAssessment& out, msg::Severity severity, std::uint32_t code, const std::string& text,
            std::uint64_t now_ns);

  FaultMonitorConfig config_;
  core::Mat68 c_k_;
  core::Vec6 stroke_bound_;  // |pose_i| above this is "near the stroke limit"
  std::uint64_t start_ns_;
  std::map<std::string, Component> components_;
  std::array<Stream, 3> streams_{{{"state_estimate", "sensing", {}},
                                  {"wrench_command", "control", {}},
                                  {"coil_currents", "allocation", {}}}};
  std::optional<msg::StateEstimate> estimate_;
  std::array<std::optional<std::uint64_t>, core::kCoils> saturated_since_{};
  std::uint8_t latched_bad_coils_ = 0;
  std::vector<std::string> pending_coil_notes_;  // evidence text for the next assess()
  std::optional<std::uint64_t> floating_since_;
  // Previous assessment, for edge-triggered events.
  std::uint8_t prev_mask_ = 0xFF;
  std::set<std::string> prev_lost_;
  std::set<std::string> prev_late_;
  bool prev_near_stroke_ = false;
  std::uint64_t event_seq_ = 0;
};

}  // namespace mvip::health
