#include "health_node.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "mvip/bus/topics.hpp"
#include "mvip/health/mode_rules.hpp"
#include "mvip/runtime/clock.hpp"

namespace mvip::health {

using msg::Mode;

// ---------------------------------------------------------------- DDS-free parts

PlantReport parse_plant_report(const std::string& detail) {
  PlantReport r;
  std::string text = detail;
  for (char& c : text) {
    if (c == ',' || c == ';') c = ' ';
  }
  std::istringstream words(text);
  std::string w;
  while (words >> w) {
    if (w == "clamps=engaged" || w == "locked") r.clamps_engaged = true;
    if (w == "clamps=open" || w == "free") r.clamps_engaged = false;
    if (w == "lift=1") r.lifted_off = true;
    if (w == "lift=0") r.lifted_off = false;
    if (w == "coils=off") r.coils_off = true;
    if (w == "coils=on") r.coils_off = false;
  }
  return r;
}

PlantReport select_plant_report(const std::vector<std::string>& reporters,
                                const std::map<std::string, msg::HealthStatus>& latest) {
  for (const auto& name : reporters) {
    const auto it = latest.find(name);
    if (it == latest.end() || it->second.state == msg::ComponentState::kStarting) continue;
    const auto r = parse_plant_report(it->second.detail);
    if (r.clamps_engaged || r.coils_off || r.lifted_off) return r;
  }
  return {};
}

void CalibrationRunTracker::on_mode(Mode mode, std::uint64_t now_ns) {
  if (mode == Mode::kCalibrate && mode_ != Mode::kCalibrate) {
    progress_ = CalibrationProgress::kRunning;
    run_start_ns_ = now_ns;
    detail_.clear();
  } else if (mode != Mode::kCalibrate) {
    progress_ = CalibrationProgress::kIdle;
  }
  mode_ = mode;
}

void CalibrationRunTracker::on_result(const msg::CalibrationResult& result) {
  if (progress_ != CalibrationProgress::kRunning || result.stamp_ns < run_start_ns_) return;
  if (result.converged) {
    progress_ = CalibrationProgress::kConverged;
    return;
  }
  progress_ = CalibrationProgress::kAborted;
  std::ostringstream why;
  why << "run " << result.run_id << " ended without converging (convergence " << result.convergence << ")";
  detail_ = why.str();
}

namespace {

bool valid_estimate(const msg::StateEstimate& e) {
  return (e.valid_mask & msg::kPsdBits) == msg::kPsdBits && e.pose.allFinite() && e.velocity.allFinite();
}

bool is_clamped_mode(Mode m) { return m == Mode::kLocked || m == Mode::kEmergencyLocked; }

}  // namespace

PlatformObservation build_observation(const ObservationInputs& in, const FdirAssessment& fdir) {
  PlatformObservation o;
  if (in.estimate && valid_estimate(*in.estimate)) {
    o.estimate_valid = true;
    o.pose = in.estimate->pose;
    o.velocity = in.estimate->velocity;
    const std::uint16_t accel = in.estimate->valid_mask & msg::kStatorAccelBits;
    if (accel == msg::kStatorAccelBits && in.estimate->stator_accel.allFinite()) {
      o.stator_accel = in.estimate->stator_accel;
    }
  }
  if (in.estimate) o.platform_s = static_cast<double>(in.estimate->sensor_seq) / in.loop_rate_hz;
  o.clamped = in.plant.clamps_engaged.value_or(is_clamped_mode(in.mode));
  o.coils_off = in.plant.coils_off.value_or(!in.currents || in.currents->current.isZero(0.0));
  o.lifted_off = !o.clamped && is_floating(in.mode) && o.estimate_valid && in.plant.lifted_off.value_or(true);
  o.compensation_active = in.wrench && in.wrench->mode == Mode::kIsolate;
  o.calibration = in.calibration;
  o.calibration_detail = in.calibration_detail;
  o.loop_running = fdir.loop_idle_reason.empty();
  o.loop_idle_reason = fdir.loop_idle_reason;
  o.controllable = fdir.controllable;
  o.fault_active = fdir.emergency_lock_reason.has_value();
  o.fault_reason = fdir.emergency_lock_reason.value_or("");
  return o;
}

// ---------------------------------------------------------------- the node

namespace {

std::uint64_t seconds_ns(double s) { return static_cast<std::uint64_t>(std::llround(s * 1e9)); }

// The epoch: wall-clock ns at start, never 0 (0 is no manager's).
std::uint64_t new_epoch() {
  const auto wall = std::chrono::system_clock::now().time_since_epoch();
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(wall).count()));
}

bool listed(const std::vector<std::string>& names, const std::string& name) {
  for (const auto& n : names) {
    if (n == name) return true;
  }
  return false;
}

}  // namespace

HealthNode::HealthNode(const runtime::NodeContext& ctx, const HealthOptions& options)
    : name_(ctx.instance_name),
      options_(options),
      manager_(options.mode_manager, runtime::monotonic_ns()),
      monitor_(ctx.platform, options.fault_monitor, runtime::monotonic_ns() + seconds_ns(options.startup_grace_s)),
      intake_(options.intake),
      ack_writer_(ctx.participant.create_writer(bus::topics::kCommandAck)),
      mode_writer_(ctx.participant.create_writer(bus::topics::kModeState)),
      event_writer_(ctx.participant.create_writer(bus::topics::kEvent)),
      health_(ctx.participant, ctx.instance_name),
      command_reader_(ctx.participant.create_reader(bus::topics::kModeCommand)),
      health_reader_(ctx.participant.create_reader(bus::topics::kHealthStatus)),
      // FDIR reads the 100 Hz monitor streams: health never pays for 2 kHz.
      estimate_reader_(ctx.participant.create_reader(bus::topics::kStateEstimateMonitor)),
      wrench_reader_(ctx.participant.create_reader(bus::topics::kWrenchCommandMonitor)),
      currents_reader_(ctx.participant.create_reader(bus::topics::kCoilCurrentsMonitor)),
      calibration_reader_(ctx.participant.create_reader(bus::topics::kCalibrationResult)) {
  epoch_ = new_epoch();
  inputs_.loop_rate_hz = ctx.platform.control.loop_rate_hz;
  if (!(options.startup_grace_s >= 0.0) || !(options.mode_state_period_s > 0.0)) {
    throw std::invalid_argument("HealthOptions: startup_grace_s must be >= 0 and mode_state_period_s > 0");
  }
}

void HealthNode::take_health(std::uint64_t now_ns) {
  std::vector<bus::Sample<msg::HealthStatus>> samples;
  health_reader_->take(samples);
  for (const auto& s : samples) {
    if (s.info.valid_data) {
      monitor_.on_health(s.data, now_ns);
      if (listed(options_.fault_monitor.coil_reporters, s.data.component_name)) {
        reporters_[s.data.component_name] = s.data;
      }
    } else if (s.info.no_writers || s.info.disposed) {
      spdlog::warn("{}: {} lost its writer", name_, s.data.component_name);
      monitor_.on_liveliness_lost(s.data.component_name, now_ns);
    }
  }
  const int alive = health_reader_->status().alive_writers;
  // Informational only: FDIR acts on the per-instance no_writers samples above.
  if (alive != alive_health_writers_) spdlog::debug("{}: health writers alive {} -> {}", name_, alive_health_writers_, alive);
  alive_health_writers_ = alive;
}

void HealthNode::take_loop_streams(std::uint64_t now_ns) {
  std::vector<msg::StateEstimate> estimates;
  estimate_reader_->take_data(estimates);
  for (const auto& e : estimates) monitor_.on_state_estimate(e, now_ns);
  if (!estimates.empty()) inputs_.estimate = estimates.back();

  std::vector<msg::WrenchCommand> wrenches;
  wrench_reader_->take_data(wrenches);
  for (const auto& w : wrenches) monitor_.on_wrench_command(w, now_ns);
  if (!wrenches.empty()) inputs_.wrench = wrenches.back();

  std::vector<msg::CoilCurrents> currents;
  currents_reader_->take_data(currents);
  for (const auto& c : currents) monitor_.on_coil_currents(c, now_ns);
  if (!currents.empty()) inputs_.currents = currents.back();

  std::vector<msg::CalibrationResult> results;
  calibration_reader_->take_data(results);
  for (const auto& r : results) calibration_.on_result(r);
}

void HealthNode::take_commands(std::uint64_t now_ns) {
  std::vector<msg::ModeCommand> commands;
  command_reader_->take_data(commands);
  for (const auto& cmd : commands) {
    auto outcome = intake_.handle(manager_, cmd, now_ns);
    const bool rejected = outcome.acks.size() == 1 && outcome.acks[0].stage == msg::AckStage::kRejected;
    publish(outcome.acks, !rejected);  // a rejection's line is the intake's, within its log budget
    if (outcome.log) spdlog::warn("{}: {}", name_, *outcome.log);
    if (outcome.event) publish(*outcome.event);
  }
}

void HealthNode::housekeeping(std::uint64_t now_ns) {
  take_health(now_ns);
  take_loop_streams(now_ns);
  auto fdir = monitor_.assess(manager_.mode(), now_ns);
  manager_.set_coil_health(fdir.coil_health_mask, now_ns);
  if (fdir.emergency_lock_reason) publish(manager_.order_emergency_lock(*fdir.emergency_lock_reason, now_ns));

  inputs_.mode = manager_.mode();
  inputs_.plant = select_plant_report(options_.fault_monitor.coil_reporters, reporters_);
  inputs_.calibration = calibration_.progress();
  inputs_.calibration_detail = calibration_.detail();
  publish(manager_.update(build_observation(inputs_, fdir), now_ns));
  // After the observation, so a command is judged on the freshest state.
  take_commands(now_ns);
  calibration_.on_mode(manager_.mode(), now_ns);

  for (auto& e : fdir.events) publish(std::move(e));
  for (auto& e : manager_.take_events()) publish(std::move(e));
  publish_mode_state(now_ns);

  // Names only: the rates change every second, the event 310 carries them.
  std::string detail = std::string("mode ") + msg::to_string(manager_.mode());
  for (std::size_t i = 0; i < fdir.late_loops.size(); ++i) {
    const auto& late = fdir.late_loops[i];
    detail += (i == 0 ? "; loops missing deadlines: " : ", ") + late.substr(0, late.find(':'));
  }
  health_.set_state(fdir.late_loops.empty() ? msg::ComponentState::kNominal : msg::ComponentState::kDegraded,
                    detail.substr(0, msg::kDetailMax));
  health_.set_mode(manager_.mode());
  health_.set_coil_health(fdir.coil_health_mask);
  health_.set_faults(fdir.loop_idle_reason.empty() ? 0u : kFaultLoopNotHeard);
  log_loop_heard(fdir.loop_idle_reason, now_ns);
  health_.tick(now_ns);
}

// Whether health hears the loop decides whether LEVITATE is accepted; an
// operator whose command is refused for it finds the cause in the log. On a
// loaded machine the answer can flip every few tens of ms: one line per
// second at most, with the flips in between counted.
void HealthNode::log_loop_heard(const std::string& idle_reason, std::uint64_t now_ns) {
  const bool heard = idle_reason.empty();
  if (last_heard_ != heard) ++unlogged_flips_;
  last_heard_ = heard;
  if (logged_heard_ == heard) return;  // already said
  if (last_heard_log_ns_ && now_ns - *last_heard_log_ns_ < 1'000'000'000) return;  // said later
  const std::string flips =
      unlogged_flips_ > 1 ? " (" + std::to_string(unlogged_flips_) + " changes since the last line)" : "";
  if (heard) {
    spdlog::info("{}: hears the flight loop{}", name_, flips);
  } else {
    spdlog::info("{}: does not hear the flight loop: {}{}", name_, idle_reason, flips);
  }
  logged_heard_ = heard;
  last_heard_log_ns_ = now_ns;
  unlogged_flips_ = 0;
}

void HealthNode::publish(const std::vector<msg::CommandAck>& acks, bool log) {
  for (const auto& a : acks) {
    if (log) spdlog::info("{}: command {} {} {}", name_, a.command_id, msg::to_string(a.stage), a.reason);
    ack_writer_->write(a);
  }
}

// One Event stream per process: the logic classes number their events
// independently, so health renumbers them all and names itself the source.
void HealthNode::publish(msg::Event event) {
  if (event.severity == msg::Severity::kCritical) spdlog::error("{}: event {}: {}", name_, event.code, event.text);
  event.seq = ++event_seq_;
  event.source = name_.substr(0, msg::kEventSourceMax);
  event_writer_->write(event);
}

void HealthNode::publish_mode_state(std::uint64_t now_ns) {
  const auto state = manager_.state();
  const bool changed = !last_published_ || state.seq != last_published_->seq || state.mode != last_published_->mode ||
                       state.coil_health_mask != last_published_->coil_health_mask ||
                       state.active_command_id != last_published_->active_command_id;
  if (!changed && now_ns - last_mode_state_ns_ < seconds_ns(options_.mode_state_period_s)) return;
  msg::ModeState sample = state;
  sample.seq = ++published_seq_;
  sample.epoch = epoch_;
  sample.clock_ns = now_ns;
  intake_.fill(sample);  // the counters ride along: a flood changes them, never the publishing rate
  mode_writer_->write(sample);
  last_published_ = state;
  last_mode_state_ns_ = now_ns;
}

void HealthNode::stop(std::uint64_t now_ns) {
  health_.report_stopping(now_ns);
}

}  // namespace mvip::health
