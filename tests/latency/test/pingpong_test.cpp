#include "pingpong.hpp"

#include <gtest/gtest.h>

#include <deque>
#include <stdexcept>

namespace mvip::latency {
namespace {

using namespace std::chrono_literals;

// An in-memory link whose peer answers at once, except the pings `drop` says.
class ImmediateEchoLink : public PingLink {
 public:
  explicit ImmediateEchoLink(bool peer = true, std::function<bool(std::uint64_t)> drop = {})
      : peer_(peer), drop_(std::move(drop)) {}
  bool wait_for_peer(std::chrono::milliseconds) override { return peer_; }
  void send(const Ping& p) override {
    sent.push_back(p);
    if (!drop_ || !drop_(p.seq)) inbox.push_back(p);
  }
  std::optional<Ping> receive(std::chrono::nanoseconds) override {
    if (inbox.empty()) return std::nullopt;
    const Ping p = inbox.front();
    inbox.pop_front();
    return p;
  }
  std::deque<Ping> inbox;
  std::vector<Ping> sent;

 private:
  bool peer_;
  std::function<bool(std::uint64_t)> drop_;
};

PingerConfig quick() {
  PingerConfig c;
  c.duration = 50ms;
  c.period = 1ms;
  c.warmup_pings = 5;
  return c;
}

TEST(Pinger, RecordsOneRoundTripPerPingAfterTheWarmUp) {
  ImmediateEchoLink link;
  const PingResult r = run_pinger(link, quick());
  ASSERT_GT(link.sent.size(), 5u);
  EXPECT_EQ(r.sent, link.sent.size() - 5);
  EXPECT_EQ(r.lost, 0u);
  EXPECT_EQ(r.round_trips.size(), r.sent);
}

TEST(Pinger, CountsAPingWithoutPongAsLost) {
  ImmediateEchoLink link(true, [](std::uint64_t seq) { return seq % 2 == 0; });
  const PingResult r = run_pinger(link, quick());
  std::uint64_t even = 0;
  for (const auto& p : link.sent) even += (p.seq > 5 && p.seq % 2 == 0);
  EXPECT_EQ(r.lost, even);
  EXPECT_EQ(r.round_trips.size(), r.sent - even);
}

TEST(Pinger, SkipsAStalePong) {
  ImmediateEchoLink link;
  link.inbox.push_back(Ping{999, 1});  // a pong of some earlier ping
  const PingResult r = run_pinger(link, quick());
  EXPECT_EQ(r.stale, 1u);
  EXPECT_EQ(r.lost, 0u);
}

TEST(Pinger, FailsClearlyWithoutAnEcho) {
  ImmediateEchoLink link(false);
  EXPECT_THROW(run_pinger(link, quick()), std::runtime_error);
}

TEST(Echo, SendsBackEveryPingUnchangedUntilStopped) {
  ImmediateEchoLink link;
  link.inbox = {Ping{1, 10}, Ping{2, 20}, Ping{3, 30}};
  int calls = 0;
  // The link's inbox feeds back what it sends, so stop after three echoes.
  const auto echoed = run_echo(link, 1s, [&] { return ++calls > 3; });
  EXPECT_EQ(echoed, 3u);
  ASSERT_EQ(link.sent.size(), 3u);
  EXPECT_EQ(link.sent[1].seq, 2u);
  EXPECT_EQ(link.sent[1].stamp_ns, 20u);
}

}  // namespace
}  // namespace mvip::latency
