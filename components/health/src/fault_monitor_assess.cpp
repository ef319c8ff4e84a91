// FaultMonitor::assess: the per-step decisions and their edge events.
#include <algorithm>
#include <sstream>

#include "mvip/core/actuation_matrix.hpp"
#include "mvip/health/fault_monitor.hpp"
#include "mvip/health/mode_rules.hpp"

namespace mvip::health {

namespace {

constexpr std::uint16_t kPsdValidBits = 0x3F;  // bits 0-5 of valid_mask: the six PSD channels

std::string millis(std::uint64_t ns) {
  std::ostringstream s;
  s.precision(4);
  s << static_cast<double>(ns) * 1e-6 << " ms";
  return s.str();
}

}  // namespace

FdirAssessment FaultMonitor::assess(msg::Mode mode, std::uint64_t now_ns) {
  FdirAssessment out;
  const std::uint8_t reported = reported_coil_mask();
  out.coil_health_mask = reported & static_cast<std::uint8_t>(~latched_bad_coils_);
  out.controllable = core::spans_all_wrenches(c_k_, core::CoilMask(out.coil_health_mask));
  out.lost = find_lost(mode, now_ns);
  out.loop_idle_reason = idle_streams(now_ns);
  out.late_loops = find_late_loops();
  out.near_stroke_limit = near_stroke();

  std::vector<std::string> reasons;
  if (!out.controllable) reasons.push_back("healthy coils cannot produce all six wrench directions");
  for (const auto& l : out.lost) reasons.push_back("lost " + l);
  if (out.near_stroke_limit) reasons.push_back("floater near the stroke limit");
  if (!reasons.empty()) {
    std::string r = reasons.front();
    for (std::size_t i = 1; i < reasons.size(); ++i) r += "; " + reasons[i];
    out.emergency_lock_reason = r;
  }

  for (int i = 0; i < core::kCoils; ++i) {
    const std::uint8_t bit = static_cast<std::uint8_t>(1u << i);
    if ((prev_mask_ & bit) && !(out.coil_health_mask & bit) && !(reported & bit)) {
      emit(out, msg::Severity::kWarning, 200, "coil " + std::to_string(i + 1) + " reported failed", now_ns);
    }
  }
  for (const auto& note : pending_coil_notes_) emit(out, msg::Severity::kWarning, 200, note + ": unhealthy", now_ns);
  pending_coil_notes_.clear();
  std::set<std::string> lost_now;
  for (const auto& l : out.lost) {
    const std::string name = l.substr(0, l.find(':'));
    lost_now.insert(name);
    if (!prev_lost_.count(name)) emit(out, msg::Severity::kError, 300, "component lost: " + l, now_ns);
  }
  std::set<std::string> late_now;
  for (const auto& l : out.late_loops) {
    const std::string name = l.substr(0, l.find(':'));
    late_now.insert(name);
    if (!prev_late_.count(name)) emit(out, msg::Severity::kWarning, 310, "loop missing deadlines: " + l, now_ns);
  }
  prev_late_ = std::move(late_now);
  if (out.near_stroke_limit && !prev_near_stroke_) {
    emit(out, msg::Severity::kWarning, 500, "floater near the stroke limit", now_ns);
  }
  prev_mask_ = out.coil_health_mask;
  prev_lost_ = std::move(lost_now);
  prev_near_stroke_ = out.near_stroke_limit;
  return out;
}

std::vector<std::string> FaultMonitor::find_lost(msg::Mode mode, std::uint64_t now_ns) {
  std::vector<std::string> lost;
  for (const auto& name : config_.flight_components) {
    auto it = components_.find(name);
    const std::uint64_t last = it == components_.end() ? start_ns_ : it->second.received_ns;
    const std::uint64_t age = now_ns > last ? now_ns - last : 0;
    if (it == components_.end()) {
      if (age > config_.heartbeat_timeout_ns) lost.push_back(name + ": never reported");
    } else if (it->second.liveliness_lost) {
      lost.push_back(name + ": liveliness lost");
    } else if (age > config_.heartbeat_timeout_ns) {
      lost.push_back(name + ": no heartbeat for " + millis(age));
    } else if (it->second.status.state == msg::ComponentState::kFault) {
      lost.push_back(name + ": reports FAULT (" + it->second.status.detail + ")");
    }
  }
  // The loop streams matter only while the coils carry the floater.
  if (!is_floating(mode)) {
    floating_since_.reset();
    return lost;
  }
  if (!floating_since_) floating_since_ = now_ns;
  for (const auto& s : streams_) {
    const std::uint64_t last = s.received_ns ? std::max(*s.received_ns, *floating_since_) : *floating_since_;
    const std::uint64_t age = now_ns > last ? now_ns - last : 0;
    if (age > config_.loop_silence_ns) {
      lost.push_back(std::string(s.writer) + ": " + s.name + " silent for " + millis(age));
    }
  }
  return lost;
}

std::string FaultMonitor::idle_streams(std::uint64_t now_ns) const {
  std::string out;
  for (const auto& s : streams_) {
    if (s.received_ns && now_ns - std::min(now_ns, *s.received_ns) <= config_.loop_silence_ns) continue;
    out += (out.empty() ? "" : ", ") + std::string(s.name) + (s.received_ns ? " silent" : " never heard");
  }
  return out;
}

// A loop that misses its deadline delivers late, not never: control still
// acts, on a staler state (one period more delay). That is a degraded loop,
// not a lost one, so the consequence is a warning and DEGRADED; if lateness
// grows into silence or the floater drifts, the lock rules above act
// (docs/operations.md, "FDIR rules").
std::vector<std::string> FaultMonitor::find_late_loops() const {
  std::vector<std::string> late;
  for (const auto& name : config_.loop_components) {
    const auto it = components_.find(name);
    if (it == components_.end() || it->second.liveliness_lost) continue;
    const msg::HealthStatus& s = it->second.status;
    const msg::LoopStatistics& l = s.loop;
    if (l.last_second_end_ns == 0 || l.last_second_cycles < config_.miss_rate_min_cycles) continue;
    if (s.stamp_ns > l.last_second_end_ns && s.stamp_ns - l.last_second_end_ns > config_.loop_stats_max_age_ns) continue;
    const double rate = static_cast<double>(l.last_second_misses) / static_cast<double>(l.last_second_cycles);
    if (rate <= config_.miss_rate_threshold) continue;
    std::ostringstream text;
    text.precision(3);
    text << name << ": " << 100.0 * rate << " % deadline misses (" << l.last_second_misses << " of "
         << l.last_second_cycles << ") in the last second";
    late.push_back(text.str());
  }
  return late;
}

bool FaultMonitor::near_stroke() const {
  if (!estimate_ || (estimate_->valid_mask & kPsdValidBits) != kPsdValidBits) return false;
  return (estimate_->pose.cwiseAbs().array() > stroke_bound_.array()).any();
}

void FaultMonitor::emit(FdirAssessment& out, msg::Severity severity, std::uint32_t code, const std::string& text,
                        std::uint64_t now_ns) {
  msg::Event e;
  e.seq = ++event_seq_;
  e.stamp_ns = now_ns;
  e.severity = severity;
  e.source = "health";
  e.code = code;
  e.text = text.substr(0, msg::kEventTextMax);
  out.events.push_back(std::move(e));
}

}  // namespace mvip::health
