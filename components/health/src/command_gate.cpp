#include "mvip/health/command_gate.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mvip::health {

namespace {

using Verdict = CommandGate::Verdict;
using Cause = CommandGate::Cause;

CommandGate::Decision reject(Cause cause, std::string reason) { return {Verdict::kReject, cause, std::move(reason)}; }

double seconds(std::uint64_t ns) { return static_cast<double>(ns) * 1e-9; }

}  // namespace

CommandGate::CommandGate(CommandGateConfig config) : config_(config) {
  if (!(config_.rate_per_s > 0.0) || !std::isfinite(config_.rate_per_s)) {
    throw std::invalid_argument("CommandGateConfig.rate_per_s must be a positive number");
  }
  if (!(config_.burst >= 1.0) || !std::isfinite(config_.burst)) {
    throw std::invalid_argument("CommandGateConfig.burst must be at least 1");
  }
  if (config_.max_issuers == 0) throw std::invalid_argument("CommandGateConfig.max_issuers must be at least 1");
  if (config_.past_ns == 0) throw std::invalid_argument("CommandGateConfig.past_ns must be positive");
}

CommandGate::Decision CommandGate::screen(const msg::ModeCommand& cmd, std::uint64_t now_ns) {
  if (cmd.command_id == 0) return reject(Cause::kReservedId, "command id 0 is reserved (it means no command)");
  if (cmd.issuer.empty()) return reject(Cause::kNoIssuer, "no issuer: a command names who sent it");
  auto it = issuers_.find(cmd.issuer);
  if (it != issuers_.end() && expired(it->second, now_ns)) {
    issuers_.erase(it);  // silent past the window: whatever it could repeat is stale
    it = issuers_.end();
  }
  // Before freshness: a replayed old command is a duplicate, not a REJECTED
  // ack that would stand beside the first command's acks.
  if (it != issuers_.end() && cmd.command_id <= it->second.last_id) {
    std::ostringstream why;
    if (cmd.command_id == it->second.last_id) {
      why << "duplicate command id " << cmd.command_id << " from '" << cmd.issuer << "' (a repeat)";
      return {Verdict::kDuplicate, Cause::kRepeat, why.str()};
    }
    why << "duplicate command id " << cmd.command_id << " from '" << cmd.issuer << "': not above its last id "
        << it->second.last_id << " (ids of one issuer increase)";
    return {Verdict::kDuplicate, Cause::kOlderId, why.str()};
  }
  if (auto bad = stale(cmd, now_ns)) return *bad;
  Issuer* issuer = it != issuers_.end() ? &it->second : entry_for(cmd.issuer, now_ns);
  if (issuer == nullptr) {
    std::ostringstream why;
    why << "too many issuers: " << config_.max_issuers << " commanded within the last "
        << seconds(config_.past_ns + config_.future_ns) << " s";
    return reject(Cause::kTooManyIssuers, why.str());
  }
  refill(*issuer, now_ns);
  issuer->last_id = cmd.command_id;
  issuer->last_heard_ns = now_ns;
  if (issuer->tokens < 1.0) {
    std::ostringstream why;
    why << "rate limit: issuer '" << cmd.issuer << "' may send " << config_.rate_per_s << " commands a second (bursts of "
        << config_.burst << "); send it again later with a new id";
    return reject(Cause::kRateLimited, why.str());
  }
  issuer->tokens -= 1.0;
  return {};
}

std::optional<CommandGate::Decision> CommandGate::stale(const msg::ModeCommand& cmd, std::uint64_t now_ns) const {
  const bool too_old = now_ns > config_.past_ns && cmd.issued_ns < now_ns - config_.past_ns;
  const bool too_new = cmd.issued_ns > now_ns && cmd.issued_ns - now_ns > config_.future_ns;
  if (!too_old && !too_new) return std::nullopt;
  std::ostringstream why;
  why.precision(3);
  why << std::fixed << "stale: issued_ns " << cmd.issued_ns << " is "
      << (too_old ? seconds(now_ns - cmd.issued_ns) : seconds(cmd.issued_ns - now_ns)) << " s "
      << (too_old ? "before" : "after") << " the mode manager's clock " << now_ns << " (fresh: "
      << seconds(config_.past_ns) << " s before to " << seconds(config_.future_ns) << " s after)";
  return reject(Cause::kStale, why.str());
}

// A new issuer's entry, in room made by forgetting expired issuers; nullptr
// when every entry is an issuer heard within the window.
CommandGate::Issuer* CommandGate::entry_for(const std::string& issuer, std::uint64_t now_ns) {
  if (issuers_.size() >= config_.max_issuers) {
    std::erase_if(issuers_, [&](const auto& kv) { return expired(kv.second, now_ns); });
  }
  if (issuers_.size() >= config_.max_issuers) return nullptr;
  Issuer& fresh = issuers_[issuer];
  fresh.tokens = config_.burst;
  fresh.last_heard_ns = now_ns;
  return &fresh;
}

bool CommandGate::expired(const Issuer& i, std::uint64_t now_ns) const {
  return now_ns > i.last_heard_ns && now_ns - i.last_heard_ns > config_.past_ns + config_.future_ns;
}

void CommandGate::refill(Issuer& i, std::uint64_t now_ns) const {
  const double elapsed_s = now_ns > i.last_heard_ns ? seconds(now_ns - i.last_heard_ns) : 0.0;
  i.tokens = std::min(config_.burst, i.tokens + elapsed_s * config_.rate_per_s);
}

}  // namespace mvip::health
