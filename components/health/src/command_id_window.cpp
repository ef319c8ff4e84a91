#include "mvip/health/command_id_window.hpp"

#include <stdexcept>

namespace mvip::health {

CommandIdWindow::CommandIdWindow(std::size_t capacity) : capacity_(capacity) {
  if (capacity == 0) throw std::invalid_argument("CommandIdWindow: capacity must be > 0");
}

void CommandIdWindow::remember(std::uint64_t id) {
  if (contains(id)) return;
  if (order_.size() == capacity_) {
    ids_.erase(order_.front());
    order_.pop_front();
  }
  order_.push_back(id);
  ids_.insert(id);
}

}  // namespace mvip::health
