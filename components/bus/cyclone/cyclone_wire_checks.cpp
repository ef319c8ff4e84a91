// Compile-time agreement between messages.hpp and the idlc output: enum
// values in the same order, string capacities equal to the msg::k*Max
// bounds plus the terminating NUL. Nothing here runs.
#include "cyclone_wire.hpp"

namespace mvip::bus::cyclone {
namespace {

#define MVIP_CYCLONE_ENUM_MATCHES(domain, idl) \
  static_assert(static_cast<std::uint32_t>(msg::domain) == static_cast<std::uint32_t>(mvip_##idl), #domain " != " #idl);
#define MVIP_CYCLONE_COUNT(domain, idl) +1
MVIP_MODE_VALUES(MVIP_CYCLONE_ENUM_MATCHES)
MVIP_COMPONENT_STATE_VALUES(MVIP_CYCLONE_ENUM_MATCHES)
MVIP_ACK_STAGE_VALUES(MVIP_CYCLONE_ENUM_MATCHES)
MVIP_SEVERITY_VALUES(MVIP_CYCLONE_ENUM_MATCHES)
MVIP_COMMAND_KIND_VALUES(MVIP_CYCLONE_ENUM_MATCHES)
static_assert(msg::enum_count<msg::Mode>() == 0 MVIP_MODE_VALUES(MVIP_CYCLONE_COUNT));
static_assert(msg::enum_count<msg::ComponentState>() == 0 MVIP_COMPONENT_STATE_VALUES(MVIP_CYCLONE_COUNT));
static_assert(msg::enum_count<msg::AckStage>() == 0 MVIP_ACK_STAGE_VALUES(MVIP_CYCLONE_COUNT));
static_assert(msg::enum_count<msg::Severity>() == 0 MVIP_SEVERITY_VALUES(MVIP_CYCLONE_COUNT));
static_assert(msg::enum_count<msg::CommandKind>() == 0 MVIP_COMMAND_KIND_VALUES(MVIP_CYCLONE_COUNT));
#undef MVIP_CYCLONE_ENUM_MATCHES
#undef MVIP_CYCLONE_COUNT

#define MVIP_CYCLONE_STRING_BOUND(T, field, bound) \
  static_assert(sizeof(mvip_##T::field) == msg::bound + 1, #T "." #field " capacity differs from msg::" #bound);
MVIP_CYCLONE_STRING_BOUND(HealthStatus, component_name, kComponentNameMax)
MVIP_CYCLONE_STRING_BOUND(HealthStatus, detail, kDetailMax)
MVIP_CYCLONE_STRING_BOUND(ModeCommand, issuer, kIssuerMax)
MVIP_CYCLONE_STRING_BOUND(CommandAck, issuer, kIssuerMax)
MVIP_CYCLONE_STRING_BOUND(CommandAck, reason, kReasonMax)
MVIP_CYCLONE_STRING_BOUND(Event, source, kEventSourceMax)
MVIP_CYCLONE_STRING_BOUND(Event, text, kEventTextMax)
#undef MVIP_CYCLONE_STRING_BOUND
// Sequence bounds live only in the descriptor's ops, not in the C type;
// check_bounds() enforces msg::kFaultCodesMax / kResidualHistoryMax before write.

}  // namespace
}  // namespace mvip::bus::cyclone
