// The dedicated thread of a loop component. It applies the process's
// real-time settings to itself (SCHED_FIFO, affinity, pre-faulted stack)
// before running the loop body; the constructor returns only once it has,
// and throws RealtimeError when a required setting was refused (the body
// never runs then). Optional refusals are logged here, on the starting
// thread: the loop thread itself never logs.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "mvip/runtime/realtime.hpp"

namespace mvip::runtime {

class LoopThread {
 public:
  using Body = std::function<void(const std::atomic<bool>& stop)>;

  // `name`: the thread's name in ps/top (cut to 15 characters).
  LoopThread(const std::string& name, const RealtimeSettings& settings, Body body);
  ~LoopThread();
  LoopThread(const LoopThread&) = delete;
  LoopThread& operator=(const LoopThread&) = delete;

  // Asks the body to return (it polls the flag) and waits for it.
  void stop();

 private:
  // Start-up hand-shake (the only time a loop thread takes a lock): the
  // thread applies its settings, reports, and waits for the verdict.
  std::mutex mutex_;
  std::condition_variable cv_;
  bool applied_ = false;
  bool go_ = false;
  std::string problems_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// Tests only: called on every loop thread after its real-time set-up, just
// before its body (the allocation and lock probes switch on there).
void set_loop_thread_start_hook(void (*hook)());

}  // namespace mvip::runtime
