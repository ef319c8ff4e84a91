// The last N command ids seen, for duplicate rejection. Bounded so that a
// long mission does not grow memory; N = 256 is far more commands than an
// operator sends while a duplicate could still be in flight.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <unordered_set>

namespace mvip::health {

class CommandIdWindow {
 public:
  explicit CommandIdWindow(std::size_t capacity);

  bool contains(std::uint64_t id) const { return ids_.count(id) != 0; }
  // Remembers `id`, forgetting the oldest one when full. No-op if present.
  void remember(std::uint64_t id);
  std::size_t size() const { return order_.size(); }

 private:
  std::size_t capacity_;
  std::deque<std::uint64_t> order_;
  std::unordered_set<std::uint64_t> ids_;
};

}  // namespace mvip::health
