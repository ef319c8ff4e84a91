// What one WebSocket page of the web console has yet to be sent, and the
// policy that keeps a slow page live rather than seconds behind:
// - while a write to the page is under way, the pump's point batches wait
//   here and leave together as ONE message when it completes, so a page that
//   fell behind (a long layout, a starved renderer) catches up in one parse
//   instead of one message per 20 ms pump behind the rest;
// - at most kMaxPendingBatches wait (1 s of the pump): older ones are
//   dropped, counted, rather than shown seconds late (they stay in the
//   server's history, which a plot asks for on a time range);
// - the panel is newest-wins: only the latest state is worth sending.
// Each message says when the server wrote it ("sent", Unix ms), so a page
// (the benchmark) tells the server's share of a point's age from the rest.
// Beast-free and DDS-free: the policy is tested on its own.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

namespace mvip::ground::web {

// The points of one pump, encoded once for all pages: the elements of a JSON
// array without its brackets ("{..},{..}"), and how many there are.
struct PointBatch {
  std::shared_ptr<const std::string> elements;
  std::size_t count = 0;
  static PointBatch of(const nlohmann::json& points);  // a JSON array of points
};

class PageOutbox {
 public:
  static constexpr std::size_t kMaxPendingBatches = 50;  // 1 s of the 50 Hz pump

  void add_points(const PointBatch& batch);  // an empty batch is ignored
  void set_panel(std::shared_ptr<const std::string> panel_message);
  bool empty() const { return batches_.empty() && !panel_; }
  // The next message: the panel if one waits, else every waiting batch as
  // one {"type":"points","sent":sent_ms,"points":[..]}; it leaves the
  // outbox. Empty when nothing waits.
  std::string take(double sent_ms);
  std::uint64_t dropped_points() const { return dropped_points_; }

 private:
  std::deque<PointBatch> batches_;
  std::shared_ptr<const std::string> panel_;
  std::uint64_t dropped_points_ = 0;
};

}  // namespace mvip::ground::web
