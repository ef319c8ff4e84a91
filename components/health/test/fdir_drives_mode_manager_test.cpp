// FaultMonitor and ModeManager wired as health's main loop wires them: the
// assessment feeds the observation and orders the emergency lock. Proves the
// FDIR scenarios end to end: loss of controllability, component lost, near
// stroke, and recovery only after the fault clears.
#include <gtest/gtest.h>

#include "mode_test_support.hpp"
#include "mvip/health/fault_monitor.hpp"
#include "mvip/health/mode_manager.hpp"

using namespace mvip;
using namespace mvip::health;
using msg::AckStage;
using msg::Mode;

namespace {

constexpr std::uint64_t kMs = 1'000'000;

class HealthLoop {
 public:
  HealthLoop() : fdir_(core::PlatformConfig{}) {}

  // One health step at time t: every component reports, the loop streams flow.
  std::vector<msg::CommandAck> step(std::uint64_t t, std::uint8_t plant_mask = 0xFF,
                                    const core::Vec6& pose = core::Vec6::Zero(), bool control_alive = true) {
    for (const char* n : {"sensing", "allocation"}) fdir_.on_health(status(n, 0xFF), t);
    if (control_alive) fdir_.on_health(status("control", 0xFF), t);
    fdir_.on_health(status("plant", plant_mask), t);
    msg::StateEstimate e;
    e.pose = pose;
    e.valid_mask = 0xFFF;
    fdir_.on_state_estimate(e, t);
    fdir_.on_wrench_command(msg::WrenchCommand{}, t);
    fdir_.on_coil_currents(msg::CoilCurrents{}, t);

    const FdirAssessment a = fdir_.assess(modes_.mode(), t);
    PlatformObservation o = platform_;
    o.estimate_valid = true;
    o.pose = pose;
    o.controllable = a.controllable;
    o.fault_active = a.emergency_lock_reason.has_value();
    o.fault_reason = a.emergency_lock_reason.value_or("");
    modes_.set_coil_health(a.coil_health_mask, t);
    std::vector<msg::CommandAck> acks;
    if (a.emergency_lock_reason) acks = modes_.order_emergency_lock(*a.emergency_lock_reason, t);
    auto more = modes_.update(o, t);
    acks.insert(acks.end(), more.begin(), more.end());
    return acks;
  }

  std::vector<msg::CommandAck> command(std::uint64_t id, Mode m, std::uint64_t t) {
    return modes_.handle(msg::ModeCommand{id, m, "ground", t, 0.0}, t);
  }

  void float_free() {
    platform_.clamped = false;
    platform_.lifted_off = true;
    platform_.coils_off = false;
  }

  ModeManager& modes() { return modes_; }

 private:
  static msg::HealthStatus status(const char* name, std::uint8_t mask) {
    msg::HealthStatus s;
    s.component_name = name;
    s.state = msg::ComponentState::kNominal;
    s.coil_health_mask = mask;
    return s;
  }

  FaultMonitor fdir_;
  ModeManager modes_{test::settle_only()};
  PlatformObservation platform_;
};

// Levitating and settled by t = 700 ms.
void levitate(HealthLoop& h, std::uint64_t& t) {
  h.command(1, Mode::kLevitate, t);
  h.float_free();
  for (int i = 0; i < 7; ++i, t += 100 * kMs) h.step(t);
  ASSERT_EQ(h.modes().state().active_command_id, 0u);
}

}  // namespace

TEST(FdirDrivesModeManager, LosingControllabilityDuringIsolationClampsAndFailsTheCommand) {
  HealthLoop h;
  std::uint64_t t = 0;
  levitate(h, t);
  ASSERT_EQ(h.command(2, Mode::kIsolate, t).back().stage, AckStage::kExecuting);
  const auto acks = h.step(t, 0xEE);  // coils 1 and 5: no Fx any more
  ASSERT_FALSE(acks.empty());
  EXPECT_EQ(acks[0].command_id, 2u);
  EXPECT_EQ(acks[0].stage, AckStage::kFailed);
  EXPECT_EQ(acks[0].reason, "emergency lock: healthy coils cannot produce all six wrench directions");
  EXPECT_EQ(h.modes().mode(), Mode::kEmergencyLocked);
  EXPECT_EQ(h.modes().state().coil_health_mask, 0xEE);
}

TEST(FdirDrivesModeManager, ComponentLostWhileLevitatingClamps) {
  HealthLoop h;
  std::uint64_t t = 0;
  levitate(h, t);
  for (; t <= 4000 * kMs; t += 100 * kMs) h.step(t, 0xFF, core::Vec6::Zero(), /*control_alive=*/false);
  EXPECT_EQ(h.modes().mode(), Mode::kEmergencyLocked);
  bool saw_reason = false;
  for (const auto& e : h.modes().take_events()) {
    saw_reason |= e.code == 400 && e.text.find("lost control: no heartbeat") != std::string::npos;
  }
  EXPECT_TRUE(saw_reason);
}

TEST(FdirDrivesModeManager, NearStrokeDuringCalibrationClamps) {
  HealthLoop h;
  std::uint64_t t = 0;
  levitate(h, t);
  h.command(2, Mode::kCalibrate, t);
  core::Vec6 pose = core::Vec6::Zero();
  pose(0) = 4.2e-3;
  const auto acks = h.step(t, 0xFF, pose);
  ASSERT_FALSE(acks.empty());
  EXPECT_EQ(acks[0].stage, AckStage::kFailed);
  EXPECT_EQ(acks[0].reason, "emergency lock: floater near the stroke limit");
  EXPECT_EQ(h.modes().mode(), Mode::kEmergencyLocked);
}

TEST(FdirDrivesModeManager, RecoveryFromEmergencyLockedOnlyAfterTheFaultClearsAndTheOperatorAcknowledges) {
  HealthLoop h;
  std::uint64_t t = 0;
  levitate(h, t);
  h.step(t += 100 * kMs, 0xEE);
  ASSERT_EQ(h.modes().mode(), Mode::kEmergencyLocked);
  h.step(t += 100 * kMs, 0xEE);
  EXPECT_EQ(h.command(10, Mode::kLevitate, t).at(0).stage, AckStage::kRejected) << "coils still failed";
  EXPECT_EQ(h.modes().handle(test::ack_fault(12), t).at(0).stage, AckStage::kRejected) << "coils still failed";
  h.step(t += 100 * kMs, 0xFF);  // the plant reports the coils back
  EXPECT_EQ(h.command(13, Mode::kLevitate, t).at(0).stage, AckStage::kRejected) << "not acknowledged yet";
  ASSERT_EQ(h.modes().handle(test::ack_fault(14), t).back().stage, AckStage::kCompleted);
  const auto acks = h.command(11, Mode::kLevitate, t);
  ASSERT_EQ(acks.size(), 2u);
  EXPECT_EQ(acks[1].stage, AckStage::kExecuting);
  EXPECT_EQ(h.modes().mode(), Mode::kLevitate);
}
