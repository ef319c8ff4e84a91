// What a ModeCommand must pass before the mode manager judges it
// (docs/operations.md, "Command intake"): a reserved id, its issuer's
// increasing ids, freshness against the manager's clock, its issuer's
// command rate. DDS-free, explicit times (the manager's clock), bounded
// memory whatever arrives: one entry per issuer, at most max_issuers.
//
// Why per issuer and not a window of recent ids: a window that every
// command fills (the 256 ids health remembered before) is flushed by 256
// junk commands, after which a replayed id is new again. An issuer's last
// id is one number no other issuer's commands touch, and an issuer's own
// junk only raises it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "mvip/bus/messages.hpp"

namespace mvip::health {

struct CommandGateConfig {
  // issued_ns is fresh from past_ns before the manager's clock to future_ns
  // after it. The past side covers a console's estimate of the manager's
  // clock (from a ModeState up to one 1 Hz period old) and a loaded bus; the
  // future side only clock error, since a console's estimate is never ahead.
  std::uint64_t past_ns = 10'000'000'000ULL;
  std::uint64_t future_ns = 1'000'000'000ULL;
  // Per issuer: a token bucket of `burst` commands refilled at rate_per_s.
  // An operator sends a few commands a minute; a procedure script a few a
  // second.
  double rate_per_s = 10.0;
  double burst = 20.0;
  // Issuers heard within the freshness window at once (entries of issuers
  // silent longer are forgotten: anything they could repeat is stale).
  std::size_t max_issuers = 32;
};

class CommandGate {
 public:
  enum class Verdict {
    kPass,         // to the mode manager
    kReject,       // answer REJECTED with `reason`
    kDuplicate,    // id not above its issuer's last: no ack (the first command's acks stand), event 700
  };
  enum class Cause { kNone, kReservedId, kNoIssuer, kStale, kTooManyIssuers, kRateLimited, kRepeat, kOlderId };
  struct Decision {
    Verdict verdict = Verdict::kPass;
    Cause cause = Cause::kNone;
    std::string reason;  // empty for kPass
  };

  // Throws std::invalid_argument naming a bad config field.
  explicit CommandGate(CommandGateConfig config = {});

  // Judges `cmd` arriving at `now_ns` (the manager's clock) and remembers
  // what the next judgements need: an id that passes or is rate-limited
  // becomes its issuer's last (so neither can be replayed into acceptance).
  Decision screen(const msg::ModeCommand& cmd, std::uint64_t now_ns);

  std::size_t issuers() const { return issuers_.size(); }
  const CommandGateConfig& config() const { return config_; }

 private:
  struct Issuer {
    std::uint64_t last_id = 0;
    std::uint64_t last_heard_ns = 0;  // of its last fresh command
    double tokens = 0.0;
  };

  std::optional<Decision> stale(const msg::ModeCommand& cmd, std::uint64_t now_ns) const;
  Issuer* entry_for(const std::string& issuer, std::uint64_t now_ns);
  bool expired(const Issuer& i, std::uint64_t now_ns) const;
  void refill(Issuer& i, std::uint64_t now_ns) const;

  CommandGateConfig config_;
  std::map<std::string, Issuer> issuers_;
};

}  // namespace mvip::health
