#include "mvip/runtime/loop_report.hpp"

#include <spdlog/spdlog.h>

#include <cstring>

namespace mvip::runtime {

LoopReport::LoopReport(bus::Participant& participant, std::string name, std::uint64_t period_ns)
    : name_(name), stats_(period_ns), health_(participant, std::move(name)) {}

void LoopReport::count_error(const char* what) noexcept {
  ErrorNote note;
  std::strncpy(note.text.data(), what, note.text.size() - 1);
  last_error_.publish(note);
  errors_.fetch_add(1, std::memory_order_relaxed);
}

void LoopReport::publish(std::uint64_t now_ns) {
  const std::uint64_t errors = errors_.load(std::memory_order_relaxed);
  if (errors != errors_logged_) {
    spdlog::error("{}: loop thread: {} error(s) since the last report ({} in all), latest: {}", name_,
                  errors - errors_logged_, errors, last_error_.latest().text.data());
    errors_logged_ = errors;
  }
  loop_ = stats_.snapshot();
  health_.set_loop(loop_);
  health_.tick(now_ns);
}

void LoopReport::report_stopping(std::uint64_t now_ns) {
  health_.set_loop(stats_.snapshot());
  health_.report_stopping(now_ns);
}

}  // namespace mvip::runtime
