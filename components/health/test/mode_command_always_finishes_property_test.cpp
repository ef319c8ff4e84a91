// Property: over any sequence of commands, observations and emergency
// orders, every accepted command goes ACCEPTED -> EXECUTING -> COMPLETED|FAILED
// and is final once an update sees its deadline pass; REJECTED comes alone
// and changes nothing; at most one command executes and ModeState names it.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <map>
#include <set>

#include "mvip/health/mode_manager.hpp"

using namespace mvip;
using namespace mvip::health;
using msg::AckStage;
using msg::Mode;

namespace {

bool is_final(AckStage s) { return s == AckStage::kCompleted || s == AckStage::kFailed || s == AckStage::kRejected; }

double default_timeout(Mode m) {
  const ModeTimeouts d;
  switch (m) {
    case Mode::kLevitate: return d.levitate_s;
    case Mode::kIsolate: return d.isolate_s;
    case Mode::kCalibrate: return d.calibrate_s;
    default: return d.lock_s;
  }
}

// Biased towards the observations that let goals be reached (clamped, or
// floating at the centre), so that every goal and every timeout is exercised;
// one in four is arbitrary.
PlatformObservation random_observation() {
  PlatformObservation o;
  o.controllable = *rc::gen::weightedElement<bool>({{9, true}, {1, false}});
  o.fault_active = *rc::gen::weightedElement<bool>({{9, false}, {1, true}});
  o.calibration = *rc::gen::element(CalibrationProgress::kIdle, CalibrationProgress::kRunning,
                                    CalibrationProgress::kConverged, CalibrationProgress::kAborted);
  o.compensation_active = *rc::gen::arbitrary<bool>();
  o.estimate_valid = true;
  switch (*rc::gen::inRange(0, 4)) {
    case 0: return o;  // clamped, coils off
    case 1:
    case 2:  // floating at the centre
      o.clamped = false;
      o.lifted_off = true;
      o.coils_off = false;
      return o;
    default: break;
  }
  o.estimate_valid = *rc::gen::arbitrary<bool>();
  o.clamped = *rc::gen::arbitrary<bool>();
  o.lifted_off = *rc::gen::arbitrary<bool>();
  o.coils_off = *rc::gen::arbitrary<bool>();
  if (*rc::gen::arbitrary<bool>()) o.pose(0) = 1e-3;
  return o;
}

// The acks every command id received, and what the test knows of its deadline.
struct Ledger {
  std::map<std::uint64_t, std::vector<AckStage>> stages;
  std::map<std::uint64_t, std::uint64_t> deadline_ns;  // accepted commands

  void record(const std::vector<msg::CommandAck>& acks) {
    for (const auto& a : acks) {
      auto& s = stages[a.command_id];
      // (bools computed first: RC_ASSERT's expression capture does not short-circuit ||)
      const bool open_before = s.empty() || !is_final(s.back());
      RC_ASSERT(open_before);  // nothing after a final stage
      const bool ok = (s.empty() && (a.stage == AckStage::kAccepted || a.stage == AckStage::kRejected)) ||
                      (s.size() == 1 && s[0] == AckStage::kAccepted && a.stage == AckStage::kExecuting) ||
                      (s.size() == 2 && (a.stage == AckStage::kCompleted || a.stage == AckStage::kFailed));
      RC_ASSERT(ok);
      s.push_back(a.stage);
    }
  }
  std::vector<std::uint64_t> open() const {
    std::vector<std::uint64_t> ids;
    for (const auto& [id, s] : stages) {
      if (!is_final(s.back())) ids.push_back(id);
    }
    return ids;
  }
};

}  // namespace

RC_GTEST_PROP(ModeCommandLifecycle, EveryAcceptedCommandFinishesAndStagesAreMonotonic, ()) {
  ModeManager m;
  Ledger ledger;
  std::set<std::uint64_t> submitted;
  std::uint64_t next_id = 0;
  std::uint64_t t = 0;
  const int steps = *rc::gen::inRange(1, 120);
  for (int step = 0; step < steps; ++step) {
    t += *rc::gen::element(0ULL, 1'000'000ULL, 100'000'000ULL, 600'000'000ULL, 3'000'000'000ULL,
                           12'000'000'000ULL);
    const int kind = *rc::gen::inRange(0, 10);
    if (kind < 4) {
      msg::ModeCommand c;
      // Fresh ids (the intake drops repeats before the manager), now and then the reserved 0.
      c.command_id = *rc::gen::weightedElement<bool>({{1, true}, {9, false}}) ? 0 : ++next_id;
      c.requested_mode = *rc::gen::weightedElement<Mode>({{3, Mode::kLevitate}, {3, Mode::kIsolate},
                                                          {3, Mode::kCalibrate}, {2, Mode::kLocked},
                                                          {1, Mode::kLocking}, {1, static_cast<Mode>(7)}});
      c.timeout_s = *rc::gen::weightedElement<double>({{3, 0.0}, {3, 2.0}, {2, 15.0}, {1, -1.0}, {1, 1e9}});
      const msg::ModeState before = m.state();
      const auto acks = m.handle(c, t);
      RC_ASSERT(!acks.empty());
      if (acks.back().stage == AckStage::kRejected) {
        RC_ASSERT(acks.size() == 1u);
        RC_ASSERT(m.state() == before);
      }
      if (c.command_id == 0) {
        const bool rejected_alone = acks.size() == 1u && acks[0].stage == AckStage::kRejected;
        RC_ASSERT(rejected_alone);  // id 0: not in the ledger
        continue;
      }
      submitted.insert(c.command_id);
      ledger.record(acks);
      if (acks.back().command_id == c.command_id && acks.back().stage != AckStage::kRejected) {
        const double timeout = c.timeout_s > 0.0 ? c.timeout_s : default_timeout(c.requested_mode);
        ledger.deadline_ns[c.command_id] = t + static_cast<std::uint64_t>(timeout * 1e9);
      }
    } else if (kind < 9) {
      ledger.record(m.update(random_observation(), t));
      for (const auto& [id, deadline] : ledger.deadline_ns) {
        const bool final_by_deadline = deadline > t || is_final(ledger.stages[id].back());
        RC_ASSERT(final_by_deadline);
      }
    } else {
      ledger.record(m.order_emergency_lock("random fault", t));
      RC_ASSERT(m.mode() == Mode::kEmergencyLocked);
      RC_ASSERT(ledger.open().empty());
    }
    const auto open = ledger.open();
    RC_ASSERT(open.size() <= 1u);
    RC_ASSERT(m.state().active_command_id == (open.empty() ? 0u : open[0]));
  }
  // Let time pass every deadline: nothing stays open.
  ledger.record(m.update(random_observation(), t + 601'000'000'000ULL));
  RC_ASSERT(ledger.open().empty());
}
