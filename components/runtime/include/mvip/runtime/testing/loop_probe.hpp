// Counting probes for the loop-thread tests: the test binary that links
// mvip_loop_probe gets a replaced global operator new / malloc family and an
// interposed pthread_mutex_lock (and trylock) that count calls made on
// threads whose probe flag is on, and otherwise behave as usual. LoopProbe
// switches the flag on in every loop thread started while it exists
// (runtime::set_loop_thread_start_hook) and can switch it on for the
// calling thread too (to prove the probes count at all).
#pragma once

#include <cstdint>

namespace mvip::runtime::testing {

struct ProbeCounts {
  std::uint64_t allocations = 0;
  std::uint64_t mutex_locks = 0;
  std::uint64_t probed_threads = 0;  // loop threads that switched the probe on
};

class LoopProbe {
 public:
  LoopProbe();   // counters to zero, hook installed
  ~LoopProbe();  // hook removed
  LoopProbe(const LoopProbe&) = delete;
  LoopProbe& operator=(const LoopProbe&) = delete;
  ProbeCounts counts() const;
  static void count_this_thread(bool on);
};

}  // namespace mvip::runtime::testing
