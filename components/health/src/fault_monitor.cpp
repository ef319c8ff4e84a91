#include "mvip/health/fault_monitor.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "mvip/core/actuation_matrix.hpp"

namespace mvip::health {

namespace {


const FaultMonitorConfig& validated(const FaultMonitorConfig& c) {
  auto bad = [](const char* name) { return std::invalid_argument(std::string("FaultMonitorConfig: ") + name); };
  if (c.heartbeat_timeout_ns == 0) throw bad("heartbeat_timeout_ns must be > 0");
  if (c.loop_silence_ns == 0) throw bad("loop_silence_ns must be > 0");
  if (!(c.stroke_fraction > 0.0 && c.stroke_fraction <= 1.0)) throw bad("stroke_fraction must be in (0, 1]");
  if (!(c.residual_force_n > 0.0)) throw bad("residual_force_n must be > 0");
  if (!(c.residual_torque_nm > 0.0)) throw bad("residual_torque_nm must be > 0");
  if (!(c.miss_rate_threshold >= 0.0 && c.miss_rate_threshold < 1.0)) throw bad("miss_rate_threshold must be in [0, 1)");
  if (c.miss_rate_min_cycles == 0) throw bad("miss_rate_min_cycles must be > 0");
  if (c.loop_stats_max_age_ns == 0) throw bad("loop_stats_max_age_ns must be > 0");
  return c;
}

std::string seconds(std::uint64_t ns) {
  std::ostringstream s;
  s.precision(3);
  s << static_cast<double>(ns) * 1e-9 << " s";
  return s.str();
}

bool listed(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

FaultMonitor::FaultMonitor(const core::PlatformConfig& platform, FaultMonitorConfig config, std::uint64_t start_ns)
    : config_(validated(config)), c_k_(core::actuation_matrix(platform.l1_m, platform.l2_m)), start_ns_(start_ns) {
  const auto& lim = platform.limits;
  stroke_bound_ << lim.stroke_m, core::Vec3::Constant(lim.rotation_limit_rad);
  stroke_bound_ *= config_.stroke_fraction;
}

void FaultMonitor::on_health(const msg::HealthStatus& status, std::uint64_t received_ns) {
  components_[status.component_name] = Component{status, received_ns, false};
}

void FaultMonitor::on_liveliness_lost(const std::string& component, std::uint64_t now_ns) {
  auto& c = components_[component];
  if (c.status.component_name.empty()) {  // never heard: keep the arrival time at the notice
    c.status.component_name = component;
    c.received_ns = now_ns;
  }
  c.liveliness_lost = true;
}

void FaultMonitor::on_state_estimate(const msg::StateEstimate& estimate, std::uint64_t received_ns) {
  estimate_ = estimate;
  streams_[0].received_ns = received_ns;
}

void FaultMonitor::on_wrench_command(const msg::WrenchCommand&, std::uint64_t received_ns) {
  streams_[1].received_ns = received_ns;  // the residual in CoilCurrents already says what was not achieved
}

void FaultMonitor::on_coil_currents(const msg::CoilCurrents& currents, std::uint64_t received_ns) {
  streams_[2].received_ns = received_ns;
  track_saturation(currents, received_ns);
}

// A coil pinned at its current limit while the allocator still cannot
// produce the commanded wrench, for longer than any transient, is not giving
// the force its model promises (e.g. shorted turns): it is latched unhealthy
// so that allocation redistributes -- unless removing it would cost a DOF,
// in which case keeping a weak coil beats losing control.
void FaultMonitor::track_saturation(const msg::CoilCurrents& currents, std::uint64_t received_ns) {
  const bool short_of_wrench = currents.residual.head<3>().norm() > config_.residual_force_n ||
                               currents.residual.tail<3>().norm() > config_.residual_torque_nm;
  for (int i = 0; i < core::kCoils; ++i) {
    const std::uint8_t bit = static_cast<std::uint8_t>(1u << i);
    auto& since = saturated_since_[static_cast<std::size_t>(i)];
    if (!(short_of_wrench && (currents.saturated_mask & bit) && (currents.healthy_mask & bit))) {
      since.reset();
      continue;
    }
    if (!since) since = received_ns;
    if ((latched_bad_coils_ & bit) || received_ns - *since < config_.saturation_persist_ns) continue;
    const std::uint8_t remaining = reported_coil_mask() & ~latched_bad_coils_ & ~bit;
    std::ostringstream note;
    note << "coil " << i + 1 << " saturated for " << seconds(received_ns - *since)
         << " with residual |F| " << currents.residual.head<3>().norm() << " N, |T| "
         << currents.residual.tail<3>().norm() << " N*m";
    if (core::spans_all_wrenches(c_k_, core::CoilMask(remaining))) {
      latched_bad_coils_ |= bit;
      pending_coil_notes_.push_back(note.str());
    }
    since.reset();  // either latched or kept; re-arm the evidence window
  }
}

std::uint8_t FaultMonitor::reported_coil_mask() const {
  std::uint8_t mask = 0xFF;
  for (const auto& [name, c] : components_) {
    if (listed(config_.coil_reporters, name) && c.status.state != msg::ComponentState::kStarting) {
      mask &= c.status.coil_health_mask;
    }
  }
  return mask;
}

void FaultMonitor::clear_coil_evidence() {
  latched_bad_coils_ = 0;
  saturated_since_.fill(std::nullopt);
}

}  // namespace mvip::health
