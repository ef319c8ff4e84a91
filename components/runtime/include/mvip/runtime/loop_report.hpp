// What every loop component reports, split by thread: the loop thread
// records cycle timings and counts its errors (it never logs: spdlog may
// block and allocate); the housekeeping thread takes the statistics
// snapshot, logs the errors counted since its last line (at most one line a
// second, with the count and the latest message: never silent, never a
// flood), puts the count in HealthStatus.loop_exceptions and publishes the
// HealthStatus (reliable, so it may block: never on the loop thread).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <string>

#include "mvip/runtime/health_reporter.hpp"
#include "mvip/runtime/latest_value.hpp"
#include "mvip/runtime/loop_statistics.hpp"

namespace mvip::runtime {

class LoopReport {
 public:
  LoopReport(bus::Participant& participant, std::string name, std::uint64_t period_ns);

  // ---- loop thread
  void record(std::uint64_t input_stamp_ns, std::uint64_t done_ns) { stats_.record(input_stamp_ns, done_ns); }
  // Copies (and truncates) `what` into a fixed buffer: no allocation.
  void count_error(const char* what) noexcept;

  // ---- housekeeping thread
  HealthReporter& health() { return health_; }
  // Logs new loop errors, sets the loop statistics and publishes if due.
  void publish(std::uint64_t now_ns);
  // The statistics of the last publish() (control's telemetry carries them).
  const msg::LoopStatistics& last_loop() const { return loop_; }
  std::uint64_t errors() const { return errors_.load(std::memory_order_relaxed); }
  void report_stopping(std::uint64_t now_ns);

 private:
  void log_errors(std::uint64_t now_ns, bool last);

  struct ErrorNote {
    std::array<char, 160> text{};
  };
  std::string name_;
  LoopStatisticsTracker stats_;
  std::atomic<std::uint64_t> errors_{0};
  LatestValue<ErrorNote> last_error_;
  std::uint64_t errors_logged_ = 0;
  std::uint64_t last_error_line_ns_ = 0;  // 0: none yet
  msg::LoopStatistics loop_;
  HealthReporter health_;
};

}  // namespace mvip::runtime
