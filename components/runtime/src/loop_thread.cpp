#include "mvip/runtime/loop_thread.hpp"

#include <pthread.h>
#include <spdlog/spdlog.h>

namespace mvip::runtime {
namespace {

std::atomic<void (*)()> g_start_hook{nullptr};

}  // namespace

void set_loop_thread_start_hook(void (*hook)()) { g_start_hook.store(hook); }

LoopThread::LoopThread(const std::string& name, const RealtimeSettings& settings, Body body) {
  thread_ = std::thread([this, name, settings, body = std::move(body)] {
    ::pthread_setname_np(::pthread_self(), name.substr(0, 15).c_str());
    {
      std::unique_lock lock(mutex_);
      problems_ = apply_thread_realtime(settings);
      applied_ = true;
      cv_.notify_all();
      cv_.wait(lock, [this] { return go_; });
    }
    if (stop_.load()) return;
    if (auto hook = g_start_hook.load()) hook();
    body(stop_);
  });
  std::unique_lock lock(mutex_);
  cv_.wait(lock, [this] { return applied_; });
  const bool refuse = !problems_.empty() && settings.required;
  if (refuse) stop_.store(true);
  go_ = true;
  cv_.notify_all();
  lock.unlock();
  if (refuse) {
    thread_.join();
    throw RealtimeError(name + ": " + problems_);
  }
  if (!problems_.empty()) spdlog::warn("{}: real-time settings optional, running without: {}", name, problems_);
}

LoopThread::~LoopThread() { stop(); }

void LoopThread::stop() {
  stop_.store(true);
  if (thread_.joinable() && thread_.get_id() != std::this_thread::get_id()) thread_.join();
}

}  // namespace mvip::runtime
