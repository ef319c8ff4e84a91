// Failures on the bus that must never pass silently: an exception thrown by
// a data callback (it runs on a middleware thread, where an escaping
// exception would terminate the process, so the bus catches it) and a
// sample a reader dropped on arrival because the domain type cannot hold it
// (an enumerator value the IDL does not define). Both are counted for the
// whole process, carried by every HealthStatus (runtime::HealthReporter)
// and logged on stderr at most once a second per kind, each line saying how
// many there were since the previous one: a storm neither floods the log
// nor goes unheard. What is still unlogged when the process ends is logged
// then.
#pragma once

#include <atomic>
#include <cstdint>
#include <string_view>

namespace mvip::bus {

struct FaultCounts {
  std::uint64_t callback_exceptions = 0;  // data callbacks that threw, since the process started
  std::uint64_t samples_rejected = 0;     // samples dropped on arrival as malformed, since the process started
};

FaultCounts process_fault_counts();

// Logs what has been counted but not yet logged, if the last line of its
// kind is at least a second old (the health reporter calls it each report).
void flush_fault_log();

namespace detail {

// One kind of failure: counted always, logged rate-limited. Thread-safe and
// callable from any thread; logging takes no lock the caller could hold.
class RateLimitedLog {
 public:
  explicit RateLimitedLog(const char* what, std::uint64_t min_interval_ns = 1'000'000'000ull)
      : what_(what), min_interval_ns_(min_interval_ns) {}
  ~RateLimitedLog();  // logs the remainder

  // Counts one failure of `subject` (e.g. a topic) with its cause.
  void note(std::string_view subject, std::string_view cause) noexcept;
  // Logs the remainder (count only) if the last line is old enough.
  void flush() noexcept;
  std::uint64_t total() const { return total_.load(std::memory_order_relaxed); }
  std::uint64_t lines() const { return lines_.load(std::memory_order_relaxed); }
  std::uint64_t unlogged() const { return total() - logged_.load(); }

 private:
  bool claim_line(std::uint64_t now_ns) noexcept;
  void write_line(std::string_view subject, std::string_view cause) noexcept;

  const char* what_;
  std::uint64_t min_interval_ns_;
  std::atomic<std::uint64_t> total_{0};
  std::atomic<std::uint64_t> logged_{0};  // total_ as of the last line
  std::atomic<std::uint64_t> last_line_ns_{0};
  std::atomic<std::uint64_t> lines_{0};
};

void note_callback_exception(std::string_view subject, std::string_view cause) noexcept;
void note_rejected_sample(std::string_view subject, std::string_view cause) noexcept;

}  // namespace detail
}  // namespace mvip::bus
