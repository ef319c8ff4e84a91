// Command validation of the mode manager (components/health): any sequence
// of commands (any ids, modes and kinds, in range or not, any timeout),
// observations, emergency orders and coil masks. Every command is answered,
// a refusal says why, and every ack, event and state it makes can be put on
// the wire. The fields come from the input in the order the code reads them.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <limits>

#include "fuzz_support.hpp"
#include "mvip/bus/cdr.hpp"
#include "mvip/bus/detail/wire_copy.hpp"
#include "mvip/health/mode_manager.hpp"

namespace {

using mvip::fuzz::require;
namespace msg = mvip::msg;

template <class T>
void require_on_wire(const T& sample) {
  const auto error =
      mvip::fuzz::error_of<mvip::bus::wire::UnrepresentableSample>([&] { mvip::bus::cdr::serialize(sample); });
  if (error) mvip::fuzz::fail(std::string("the mode manager made a ") + mvip::bus::cdr::kTypeName<T> + " the bus cannot send: " + *error);
}

// What the bus and FDIR can produce: text within a bound, without NUL
// (no CDR string carries one, so neither the bus nor an Event text can).
std::string text(FuzzedDataProvider& in, std::size_t bound) {
  std::string s = in.ConsumeRandomLengthString(bound);
  std::erase(s, '\0');
  return s;
}

double any_timeout(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange(0, 3)) {
    case 0: return 0.0;
    case 1: return std::numeric_limits<double>::quiet_NaN();
    case 2: return std::numeric_limits<double>::infinity();
    default: return in.ConsumeFloatingPoint<double>();
  }
}

msg::ModeCommand command(FuzzedDataProvider& in) {
  msg::ModeCommand cmd;
  cmd.command_id = in.ConsumeIntegralInRange<std::uint64_t>(0, 300);  // small ids repeat, as duplicates do
  cmd.requested_mode = static_cast<msg::Mode>(in.ConsumeIntegralInRange<std::uint32_t>(0, 7));
  cmd.kind = static_cast<msg::CommandKind>(in.ConsumeIntegralInRange<std::uint32_t>(0, 2));
  cmd.issuer = text(in, msg::kIssuerMax);
  cmd.issued_ns = in.ConsumeIntegral<std::uint64_t>();
  cmd.timeout_s = any_timeout(in);
  return cmd;
}

mvip::health::PlatformObservation observation(FuzzedDataProvider& in, std::uint64_t now_ns) {
  mvip::health::PlatformObservation obs;
  obs.estimate_valid = in.ConsumeBool();
  if (!in.ConsumeBool()) {  // else at rest at the centre, so that settling can happen
    for (int i = 0; i < 6; ++i) obs.pose[i] = in.ConsumeFloatingPoint<double>();
    for (int i = 0; i < 6; ++i) obs.velocity[i] = in.ConsumeFloatingPoint<double>();
  }
  obs.platform_s = static_cast<double>(now_ns) * 1e-9;
  obs.clamped = in.ConsumeBool();
  obs.lifted_off = in.ConsumeBool();
  obs.coils_off = in.ConsumeBool();
  obs.compensation_active = in.ConsumeBool();
  obs.calibration = static_cast<mvip::health::CalibrationProgress>(in.ConsumeIntegralInRange(0, 3));
  obs.calibration_detail = text(in, 300);
  obs.loop_running = in.ConsumeBool();
  obs.loop_idle_reason = text(in, 300);
  obs.controllable = in.ConsumeBool();
  obs.fault_active = in.ConsumeBool();
  obs.fault_reason = text(in, 300);
  return obs;
}

void check_answer(const msg::ModeCommand& cmd, const std::vector<msg::CommandAck>& acks) {
  bool answered = false;
  for (const auto& ack : acks) {
    require_on_wire(ack);
    if (ack.command_id == cmd.command_id) answered = true;
    if (ack.stage == msg::AckStage::kRejected || ack.stage == msg::AckStage::kFailed) {
      require(!ack.reason.empty(), "a refusal without a reason");
    }
  }
  if (!answered) mvip::fuzz::fail("command " + std::to_string(cmd.command_id) + " got no ack");
}

}  // namespace

MVIP_FUZZ_TARGET(bytes) {
  FuzzedDataProvider in(bytes.data(), bytes.size());
  mvip::health::ModeManager manager;
  std::uint64_t now_ns = 0;
  while (in.remaining_bytes() > 0) {
    now_ns += in.ConsumeIntegral<std::uint32_t>();
    switch (in.ConsumeIntegralInRange(0, 3)) {
      case 0: {
        const auto cmd = command(in);
        check_answer(cmd, manager.handle(cmd, now_ns));
        break;
      }
      case 1:
        for (const auto& ack : manager.update(observation(in, now_ns), now_ns)) require_on_wire(ack);
        break;
      case 2:
        for (const auto& ack : manager.order_emergency_lock(text(in, 300), now_ns)) {
          require_on_wire(ack);
        }
        break;
      default:
        manager.set_coil_health(in.ConsumeIntegral<std::uint8_t>(), now_ns);
    }
    for (const auto& event : manager.take_events()) require_on_wire(event);
    require_on_wire(manager.state());
  }
}
