#include "mvip/bus/fault_counters.hpp"

#include <time.h>

#include <cinttypes>
#include <cstdio>

namespace mvip::bus {
namespace detail {
namespace {

std::uint64_t steady_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000ull + static_cast<std::uint64_t>(ts.tv_nsec);
}

}  // namespace

RateLimitedLog::~RateLimitedLog() {
  if (total() != logged_.load()) write_line({}, {});
}

// One thread wins the right to write a line per interval; the others only count.
bool RateLimitedLog::claim_line(std::uint64_t now_ns) noexcept {
  std::uint64_t last = last_line_ns_.load();
  if (last != 0 && now_ns - last < min_interval_ns_) return false;
  return last_line_ns_.compare_exchange_strong(last, now_ns);
}

void RateLimitedLog::write_line(std::string_view subject, std::string_view cause) noexcept {
  const std::uint64_t total = total_.load();
  const std::uint64_t before = logged_.exchange(total);
  if (before >= total) return;  // nothing new (or a racing line already said it)
  const std::uint64_t since = total - before;
  lines_.fetch_add(1, std::memory_order_relaxed);
  if (cause.empty()) {
    std::fprintf(stderr, "mvip bus: %s: %" PRIu64 " more since the last line (%" PRIu64 " in all)\n", what_, since,
                 total);
    return;
  }
  std::fprintf(stderr, "mvip bus: %s%s%.*s: %.*s (%" PRIu64 " since the last line, %" PRIu64 " in all)\n", what_,
               subject.empty() ? "" : " on ", static_cast<int>(subject.size()), subject.data(),
               static_cast<int>(cause.size()), cause.data(), since, total);
}

void RateLimitedLog::note(std::string_view subject, std::string_view cause) noexcept {
  total_.fetch_add(1);
  if (claim_line(steady_ns())) write_line(subject, cause.empty() ? std::string_view("(no message)") : cause);
}

void RateLimitedLog::flush() noexcept {
  if (total() != logged_.load() && claim_line(steady_ns())) write_line({}, {});
}

namespace {
// Function-local statics: usable from any static initialiser or middleware
// thread, destroyed (logging the remainder) at exit.
RateLimitedLog& callback_log() {
  static RateLimitedLog log("data callback threw");
  return log;
}
RateLimitedLog& rejected_log() {
  static RateLimitedLog log("sample rejected");
  return log;
}
}  // namespace

void note_callback_exception(std::string_view subject, std::string_view cause) noexcept {
  callback_log().note(subject, cause);
}
void note_rejected_sample(std::string_view subject, std::string_view cause) noexcept {
  rejected_log().note(subject, cause);
}

}  // namespace detail

FaultCounts process_fault_counts() {
  return {detail::callback_log().total(), detail::rejected_log().total()};
}

void flush_fault_log() {
  detail::callback_log().flush();
  detail::rejected_log().flush();
}

}  // namespace mvip::bus
