#include "page_outbox.hpp"

#include <cstdio>

namespace mvip::ground::web {

PointBatch PointBatch::of(const nlohmann::json& points) {
  std::string text = points.dump();  // "[...]": the brackets go, the elements stay
  text = text.size() > 2 ? text.substr(1, text.size() - 2) : std::string();
  return {std::make_shared<const std::string>(std::move(text)), points.size()};
}

void PageOutbox::add_points(const PointBatch& batch) {
  if (batch.count == 0) return;
  batches_.push_back(batch);
  while (batches_.size() > kMaxPendingBatches) {
    dropped_points_ += batches_.front().count;
    batches_.pop_front();
  }
}

void PageOutbox::set_panel(std::shared_ptr<const std::string> panel_message) { panel_ = std::move(panel_message); }

std::string PageOutbox::take(double sent_ms) {
  if (panel_) {  // first: points arrive every 20 ms and would keep a slow page's panel waiting
    std::string panel = *panel_;
    panel_.reset();
    return panel;
  }
  if (batches_.empty()) return {};
  char head[64];
  std::snprintf(head, sizeof head, "{\"type\":\"points\",\"sent\":%.3f,\"points\":[", sent_ms);
  std::size_t size = sizeof head + 2;
  for (const auto& b : batches_) size += b.elements->size() + 1;
  std::string out;
  out.reserve(size);
  out += head;
  for (const auto& b : batches_) {
    if (out.back() != '[') out += ',';
    out += *b.elements;
  }
  out += "]}";
  batches_.clear();
  return out;
}

}  // namespace mvip::ground::web
