#include "mvip/runtime/loop_report.hpp"

#include <spdlog/spdlog.h>

#include <cstring>

namespace mvip::runtime {
namespace {
constexpr std::uint64_t kErrorLineEveryNs = 1'000'000'000ull;
}  // namespace

LoopReport::LoopReport(bus::Participant& participant, std::string name, std::uint64_t period_ns)
    : name_(name), stats_(period_ns), health_(participant, std::move(name)) {}

void LoopReport::count_error(const char* what) noexcept {
  ErrorNote note;
  std::strncpy(note.text.data(), what, note.text.size() - 1);
  last_error_.publish(note);
  errors_.fetch_add(1, std::memory_order_relaxed);
}

// One line a second at most, and a last one when stopping whatever the rate.
void LoopReport::log_errors(std::uint64_t now_ns, bool last) {
  const std::uint64_t errors = errors_.load(std::memory_order_relaxed);
  health_.set_loop_exceptions(errors);
  if (errors == errors_logged_) return;
  if (!last && last_error_line_ns_ != 0 && now_ns - last_error_line_ns_ < kErrorLineEveryNs) return;
  spdlog::error("{}: loop thread: {} exception(s) since the last line ({} in all), latest: {}", name_,
                errors - errors_logged_, errors, last_error_.latest().text.data());
  errors_logged_ = errors;
  last_error_line_ns_ = now_ns;
}

void LoopReport::publish(std::uint64_t now_ns) {
  log_errors(now_ns, false);
  loop_ = stats_.snapshot();
  health_.set_loop(loop_);
  health_.tick(now_ns);
}

void LoopReport::report_stopping(std::uint64_t now_ns) {
  log_errors(now_ns, true);
  health_.set_loop(stats_.snapshot());
  health_.report_stopping(now_ns);
}

}  // namespace mvip::runtime
