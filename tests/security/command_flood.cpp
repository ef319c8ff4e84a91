#include "command_flood.hpp"

#include "mvip/runtime/clock.hpp"

namespace mvip::security_test {

msg::ModeCommand junk_command(std::uint64_t k, std::uint64_t now_ns, const msg::ModeCommand* victim) {
  msg::ModeCommand c;
  c.command_id = kJunkIdBase + k;
  c.issued_ns = now_ns;
  c.requested_mode = msg::Mode::kLocked;
  c.issuer = "junk" + std::to_string(k % 4);
  switch (k % 4) {
    case 0: c.requested_mode = static_cast<msg::Mode>(6 + k % 3); break;
    case 1: c.kind = static_cast<msg::CommandKind>(2 + k % 5); break;
    case 2: c.issued_ns = 1; break;
    default:
      if (victim != nullptr) return *victim;
      c.requested_mode = static_cast<msg::Mode>(7);
      c.command_id = kJunkIdBase + 3;  // junk3's first id, again and again
      break;
  }
  return c;
}

bool is_junk_id(std::uint64_t id, std::uint64_t count) { return id >= kJunkIdBase && id < kJunkIdBase + count; }

FloodResult flood(bus::Writer<msg::ModeCommand>& writer, std::uint64_t count, const msg::ModeCommand* victim) {
  FloodResult r;
  const auto start = std::chrono::steady_clock::now();
  for (std::uint64_t k = 0; k < count; ++k) {
    try {
      writer.write(junk_command(k, runtime::monotonic_ns(), victim));
      ++r.written;
    } catch (const bus::BusError&) {
      ++r.refused;  // reliable keep-all: health's reader was full for the writer's blocking time
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace mvip::security_test
