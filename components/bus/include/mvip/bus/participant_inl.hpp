// Template members of participant.hpp that are the same for every stack.
#pragma once

#include <thread>

namespace mvip::bus {

namespace detail {
template <class Pred>
bool poll_until(Pred pred, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!pred()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}
}  // namespace detail

template <class T>
bool Writer<T>::wait_for_readers(int count, std::chrono::milliseconds timeout) const {
  return detail::poll_until([&] { return matched_readers() >= count; }, timeout);
}

template <class T>
bool Reader<T>::wait_for_writers(int count, std::chrono::milliseconds timeout) const {
  return detail::poll_until([&] { return status().matched_writers >= count; }, timeout);
}

template <class T>
std::size_t Reader<T>::take_data(std::vector<T>& out, std::size_t max) {
  scratch_.clear();
  take(scratch_, max);
  std::size_t n = 0;
  for (auto& s : scratch_) {
    if (!s.info.valid_data) continue;
    out.push_back(std::move(s.data));
    ++n;
  }
  return n;
}

}  // namespace mvip::bus
