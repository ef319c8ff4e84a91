// At most `lines_per_s` log lines a second from one source; the rest are
// counted, and the next line allowed says how many were left out. For what
// an outsider can make happen at any rate (rejected commands: 20,000 junk
// commands once wrote 3 MB of health log). DDS-free, explicit times.
#pragma once

#include <cstdint>

namespace mvip::runtime {

class LogBudget {
 public:
  explicit LogBudget(std::uint32_t lines_per_s) : per_s_(lines_per_s) {}

  // True when a line may be written at `now_ns`; otherwise counts it.
  bool allow(std::uint64_t now_ns) {
    if (now_ns - window_start_ns_ >= 1'000'000'000ULL || !started_) {
      started_ = true;
      window_start_ns_ = now_ns;
      used_ = 0;
    }
    if (used_ < per_s_) {
      ++used_;
      return true;
    }
    ++suppressed_;
    return false;
  }
  // Lines left out since the last take_suppressed() (to append to the next line written).
  std::uint64_t take_suppressed() {
    const auto n = suppressed_;
    suppressed_ = 0;
    return n;
  }

 private:
  std::uint32_t per_s_;
  bool started_ = false;
  std::uint64_t window_start_ns_ = 0;
  std::uint32_t used_ = 0;
  std::uint64_t suppressed_ = 0;
};

}  // namespace mvip::runtime
